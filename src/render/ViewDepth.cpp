#include "render/ViewDepth.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace sharksim::render {
namespace {

struct DepthSpan {
  double lo = 0.0, hi = 0.0;
  bool valid = false;
};

// The depths of a box's eight corners: the box's extent along the view direction.
DepthSpan depthSpan(const glm::dvec3& eye, const glm::dvec3& direction, const TrackBounds& b) {
  DepthSpan span;
  if (!(b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5])) return span;
  span.lo = 1e300;
  span.hi = -1e300;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 p{b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)]};
    const double depth = glm::dot(p - eye, direction);
    span.lo = std::min(span.lo, depth);
    span.hi = std::max(span.hi, depth);
  }
  span.valid = std::isfinite(span.lo) && std::isfinite(span.hi);
  return span;
}

}  // namespace

DepthRange chooseDepthRange(const CameraPose& pose, const TrackBounds& scene,
                            const TrackBounds& subject, const DepthRangeOptions& options) {
  const glm::dvec3 offset = pose.focal - pose.position;
  const double focal_distance = glm::length(offset);
  DepthRange range;
  if (!(focal_distance > 0.0) || !std::isfinite(focal_distance)) return range;
  const glm::dvec3 direction = offset / focal_distance;
  const DepthSpan animal = depthSpan(pose.position, direction, subject);
  const DepthSpan rest = depthSpan(pose.position, direction, scene);
  const bool animal_ahead = animal.valid && animal.hi > 0.0;
  const bool rest_ahead = rest.valid && rest.hi > 0.0;
  if (!animal_ahead && !rest_ahead) {
    // Nothing in front of the eye: any range around the focal point will do.
    range.near_m = 0.01 * focal_distance;
    range.far_m = 100.0 * focal_distance;
    return range;
  }
  // A percent of room: glyphs are sprites reaching a little beyond their centres.
  double far_m = rest_ahead ? std::min(1.01 * rest.hi, options.max_far_m) : 0.0;
  if (animal_ahead) far_m = std::max(far_m, 1.01 * animal.hi);
  // The near plane: in front of the nearest thing that can be seen. A box that reaches behind
  // the eye may hold geometry arbitrarily close to it, so it gets what the depth buffer allows.
  const auto nearFor = [&](const DepthSpan& span) {
    return span.lo > 0.0 ? 0.9 * span.lo : far_m * options.near_ratio;
  };
  double near_m = far_m;
  if (animal.valid) near_m = std::min(near_m, nearFor(animal));
  if (rest.valid && rest.lo < far_m) near_m = std::min(near_m, nearFor(rest));
  range.near_m = std::max(near_m, 1e-7 * far_m);
  range.far_m = far_m;
  return range;
}

}  // namespace sharksim::render
