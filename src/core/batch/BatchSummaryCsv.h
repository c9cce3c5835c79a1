// summary.csv of a batch run: one row per individual, and one per file that could not be read
// (docs/batch.md lists the columns).
#pragma once

#include <ostream>
#include <vector>

#include "core/batch/BatchJob.h"

namespace sharksim {

void writeBatchSummaryCsv(std::ostream& out, const std::vector<IndividualSummary>& rows);

}  // namespace sharksim
