// The ground metric along a lon/lat track's display plane, for ArcLengthTable: what makes the
// path's lengths, and so its speeds, lengths on the WGS84 ellipsoid (docs/algorithms.md,
// "Geodesic kinematics").
#pragma once

#include "core/path/ArcLengthTable.h"
#include "core/track/GeoReference.h"

namespace sharksim {

// The metric at every knot and every segment's middle (2 n + 1 values for n segments), or none
// when the plane is the ground to 1e-5 (the tangent plane, used within 20 km of the origin).
BigVector<SegmentMetric> groundMetrics(const SpaceCurve& space, const GeoFrame& frame);

}  // namespace sharksim
