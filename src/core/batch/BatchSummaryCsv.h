// summary.csv of a batch run: one row per individual, and one per file that could not be read
// (docs/batch.md lists the columns).
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "core/batch/BatchJob.h"

namespace sharksim {

// The header line, with its '\n'.
std::string batchSummaryCsvHeader();
// One line per row, without the header: what a cluster's tasks send back to be joined.
void writeBatchSummaryRows(std::ostream& out, const std::vector<IndividualSummary>& rows);
// Header and rows.
void writeBatchSummaryCsv(std::ostream& out, const std::vector<IndividualSummary>& rows);

}  // namespace sharksim
