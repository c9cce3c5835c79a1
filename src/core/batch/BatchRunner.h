// A batch run on one machine: every file read and every individual analysed in parallel on a
// pool of threads, a file that cannot be read reported and skipped.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "core/batch/BatchJob.h"

namespace sharksim {

struct BatchProgress {
  std::size_t files_done = 0, files_total = 0, files_failed = 0;
  std::size_t individuals_done = 0;
};
// Called from the pool's threads, one call at a time, after each file and each individual.
using BatchProgressCallback = std::function<void(const BatchProgress&)>;

// Rows in the inputs' order, then each file's individuals in the file's order. `threads` 0
// means one per core.
std::vector<IndividualSummary> runBatch(const std::vector<std::string>& inputs,
                                        const BatchOptions& options, unsigned threads,
                                        const BatchProgressCallback& progress = {});
// The same with each input's output name given (outputBases of the whole run): what one task
// of a cluster runs on its share of the inputs.
std::vector<IndividualSummary> runBatch(const std::vector<std::string>& inputs,
                                        const std::vector<std::string>& bases,
                                        const BatchOptions& options, unsigned threads,
                                        const BatchProgressCallback& progress = {});

}  // namespace sharksim
