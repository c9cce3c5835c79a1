// Runs the real sharksim-cli binary and captures its exit status, stdout and stderr.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "TestFiles.h"

namespace sharksim::testing {

struct CliResult {
  int exit_status = -1;
  std::string out;
  std::string err;
  long peak_rss_kb = 0;  // the child's peak resident set (wait4's ru_maxrss)
};

// Arguments are passed without a shell, so paths with spaces need no quoting.
// address_space_bytes > 0 limits the child's address space (RLIMIT_AS), as `ulimit -v` does:
// a machine without the memory the input needs.
CliResult runCli(const std::vector<std::string>& args, std::size_t address_space_bytes = 0);

// A fresh empty directory under the system temp dir, removed at exit of the test program.
std::string makeTempDir();

// Lines split at every comma: the CLI's CSVs quote nothing but the individual's id.
std::vector<std::vector<std::string>> csvRows(const std::string& text);

}  // namespace sharksim::testing
