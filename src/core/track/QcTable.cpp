#include "core/track/QcTable.h"

#include "core/track/QcFlags.h"

namespace sharksim {

void QcTable::setOverride(std::size_t index, UseOverride value) {
  overrides.at(index) = value;
  const bool automatic = (fixes[index].flags & kExcludingFlags) == 0;
  const bool now_used =
      value == UseOverride::Automatic ? automatic : value == UseOverride::ForceUse;
  if (now_used != static_cast<bool>(used[index])) {
    used[index] = now_used;
    if (now_used) {
      ++summary.used;
    } else {
      --summary.used;
    }
  }
}

std::vector<std::size_t> QcTable::usedRows() const {
  std::vector<std::size_t> out;
  out.reserve(summary.used);
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    if (used[i]) out.push_back(i);
  }
  return out;
}

}  // namespace sharksim
