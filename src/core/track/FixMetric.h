// Distances and directions between fixes: geodesic for lon/lat, Euclidean for local metres.
// Internal to QC.
#pragma once

#include "core/track/Fix.h"
#include "core/track/Track.h"

namespace sharksim::detail {

class FixMetric {
 public:
  explicit FixMetric(CoordinateKind kind) : geographic_(kind == CoordinateKind::Geographic) {}

  // 3-D distance: horizontal (geodesic on WGS84 for lon/lat) combined with the z difference.
  double distance_m(const Fix& a, const Fix& b) const;

  // Angle at `at` between the directions to `p` and to `n`, degrees in [0, 180]
  // (0 = out and straight back). Horizontal only.
  double angleAt_deg(const Fix& at, const Fix& p, const Fix& n) const;

 private:
  bool geographic_;
};

}  // namespace sharksim::detail
