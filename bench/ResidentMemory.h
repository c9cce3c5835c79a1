// The process's resident memory now (not its peak: the soaks watch it over time). Linux only.
#pragma once

#include <unistd.h>

#include <fstream>

namespace sharksim::bench {

inline double residentMb() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) /
         (1024.0 * 1024.0);
}

}  // namespace sharksim::bench
