#include "core/track/PositionBox.h"

#include <cmath>

#include "core/track/QcFlags.h"

namespace sharksim {

bool hasPosition(const Fix& fix) {
  return (fix.flags & kInvalid) == 0 && std::isfinite(fix.x_m) && std::isfinite(fix.y_m) &&
         std::isfinite(fix.z_m);
}

Box3 positionBox(const QcTable& table, bool used_only) {
  Box3 box;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const Fix& fix = table.fixes[i];
    if ((used_only && !table.used[i]) || !hasPosition(fix)) continue;
    box.add({fix.x_m, fix.y_m, fix.z_m});
  }
  return box;
}

}  // namespace sharksim
