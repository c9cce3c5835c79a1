// The space curve near a point, sampled finely enough to draw at any zoom.
//
// The whole path is drawn as chords of a few samples per segment: on an Argos track a segment
// is kilometres long, and its chords stand metres off the spline the animal swims, which a close
// view magnifies into a path beside the animal. Close views draw instead the parts of the curve
// within a radius of the view, subdivided adaptively (de Casteljau on each segment's Bezier
// form) until every chord is within a tolerance that grows with the distance from the eye, so
// a perspective view gets pixel-fine samples near the camera and few at the horizon.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <functional>
#include <vector>

#include "core/path/RunBoxIndex.h"
#include "core/path/SpaceCurve.h"

namespace sharksim {

// The convex hull of a segment's Bezier control points, which holds the whole segment.
Box3 segmentHull(const HermiteSegment& segment);
// An index of a curve's segments by their hulls.
RunBoxIndex indexSegments(const SpaceCurve& curve);

struct CurvePoint {
  std::size_t segment = 0;
  double u = 0.0;  // segment parameter
  glm::dvec3 position{0.0};
};

struct NearbyCurveRequest {
  glm::dvec3 centre{0.0};
  double radius_m = 1.0;
  // Chords deviate from the curve by at most max(min_tolerance_m, per_metre x distance from
  // `eye`) (the distance from the eye to the chord's hull).
  glm::dvec3 eye{0.0};
  double min_tolerance_m = 1e-3;
  double tolerance_per_m = 0.0;
  std::size_t max_points = 200000;  // beyond this the sampling gives up (returns false)
};

struct NearbyCurve {
  std::vector<CurvePoint> points;     // in path order
  std::vector<std::size_t> run_ends;  // one past the last point of each polyline
  void clear() {
    points.clear();
    run_ends.clear();
  }
};

// The parts of `curve` whose hulls come within the request's radius of its centre, in path
// order, cut into polylines where the curve leaves the neighbourhood. Only segments for which
// `include(segment)` holds are sampled (all without it); the others cut the polyline. False
// when it would take more than max_points (out is then incomplete).
bool sampleNearbyCurve(const SpaceCurve& curve, const RunBoxIndex& segments,
                       const NearbyCurveRequest& request, NearbyCurve& out,
                       const std::function<bool(std::size_t)>& include = {});

}  // namespace sharksim
