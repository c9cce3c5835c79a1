#include "core/track/QcTable.h"

#include "core/track/FixMetric.h"
#include "core/track/QcFlags.h"

#include <algorithm>

namespace sharksim {
namespace {

// A fix with a position QC measured (lon/lat ones need valid coordinates).
bool isPlaced(const Fix& f) {
  return (f.flags & kInvalid) == 0;
}

}  // namespace

void QcTable::setOverride(std::size_t index, UseOverride value) {
  overrides.at(index) = value;
  const bool automatic = (fixes[index].flags & kExcludingFlags) == 0;
  const bool now_used =
      value == UseOverride::Automatic ? automatic : value == UseOverride::ForceUse;
  if (now_used != static_cast<bool>(used[index])) {
    // The used track gains or loses this fix between its used neighbours: the path length
    // changes by the detour through it, without a pass over the whole track.
    const detail::FixMetric metric(coordinates);
    const Fix* before = nullptr;
    const Fix* after = nullptr;
    for (std::size_t k = index; k-- > 0;) {
      if (used[k] && isPlaced(fixes[k])) {
        before = &fixes[k];
        break;
      }
    }
    for (std::size_t k = index + 1; k < fixes.size(); ++k) {
      if (used[k] && isPlaced(fixes[k])) {
        after = &fixes[k];
        break;
      }
    }
    double detour_m = 0.0;
    if (isPlaced(fixes[index])) {
      const Fix& f = fixes[index];
      if (before) detour_m += metric.distance_m(*before, f);
      if (after) detour_m += metric.distance_m(f, *after);
      if (before && after) detour_m -= metric.distance_m(*before, *after);
    }
    used[index] = now_used;
    if (now_used) {
      ++summary.used;
      summary.path_length_m += detour_m;
    } else {
      --summary.used;
      summary.path_length_m = std::max(0.0, summary.path_length_m - detour_m);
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

std::size_t QcTable::memoryBytes() const {
  return fixes.size() * sizeof(Fix) + speed_m_s.size() * sizeof(double) +
         overrides.size() * sizeof(UseOverride) + used.size() * sizeof(char) +
         station_of_fix.size() * sizeof(std::uint32_t);
}

}  // namespace sharksim
