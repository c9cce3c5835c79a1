#include "core/track/QcTable.h"

#include "core/track/QcFlags.h"

namespace sharksim {

void QcTable::setOverride(std::size_t row_index, UseOverride value) {
  QcRow& row = rows.at(row_index);
  row.override_use = value;
  const bool automatic = (row.fix.flags & kExcludingFlags) == 0;
  const bool used = value == UseOverride::Automatic ? automatic : value == UseOverride::ForceUse;
  if (used != row.used) {
    row.used = used;
    if (used) {
      ++summary.used;
    } else {
      --summary.used;
    }
  }
}

std::vector<std::size_t> QcTable::usedRows() const {
  std::vector<std::size_t> out;
  out.reserve(summary.used);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].used) out.push_back(i);
  }
  return out;
}

}  // namespace sharksim
