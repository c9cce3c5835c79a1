// Measures of how a space curve looks, to choose the spline by numbers (SPEC 6): curvature,
// overshoot beyond the polyline of the fixes, and loops and cusps that the fixes do not make.
#pragma once

#include <cstddef>
#include <vector>

#include "core/path/SpaceCurve.h"

namespace sharksim {

struct SplineMetrics {
  double max_curvature_1_m = 0.0;
  double p99_curvature_1_m = 0.0;
  // Largest distance of the curve from the polyline of the fixes near it (its own chord and the
  // two beside it), divided by that segment's chord.
  double max_overshoot_ratio = 0.0;
  std::size_t loops = 0;  // a segment crossing itself or its neighbour, in plan view
  std::size_t cusps = 0;  // the direction of travel reversing inside a segment
};

SplineMetrics measureSpline(const SpaceCurve& curve, int samples_per_segment = 64);

// The same on bare segments in order (consecutive segments share end points): lets tests hand
// the metric curves that no SpaceCurve would make.
SplineMetrics measureSegments(const std::vector<HermiteSegment>& segments,
                              int samples_per_segment = 64);

}  // namespace sharksim
