#include "core/path/SplineMetrics.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace sharksim {
namespace {

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double l2 = glm::dot(ab, ab);
  const double t = l2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / l2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + t * ab));
}

// Proper crossing of two plan-view segments (shared end points do not count).
bool crosses(const glm::dvec3& p1, const glm::dvec3& p2, const glm::dvec3& q1,
             const glm::dvec3& q2) {
  auto orient = [](const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  const double d1 = orient(q1, q2, p1), d2 = orient(q1, q2, p2);
  const double d3 = orient(p1, p2, q1), d4 = orient(p1, p2, q2);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool polylineCrosses(const std::vector<glm::dvec3>& a, const std::vector<glm::dvec3>& b,
                     bool same) {
  for (std::size_t i = 0; i + 1 < a.size(); ++i) {
    for (std::size_t j = same ? i + 2 : 0; j + 1 < b.size(); ++j) {
      if (crosses(a[i], a[i + 1], b[j], b[j + 1])) return true;
    }
  }
  return false;
}

}  // namespace

SplineMetrics measureSpline(const SpaceCurve& curve, int samples_per_segment) {
  std::vector<HermiteSegment> segments;
  segments.reserve(curve.segmentCount());
  for (std::size_t i = 0; i < curve.segmentCount(); ++i) segments.push_back(curve.segment(i));
  return measureSegments(segments, samples_per_segment);
}

SplineMetrics measureSegments(const std::vector<HermiteSegment>& segments,
                              int samples_per_segment) {
  SplineMetrics m;
  std::vector<double> curvatures;
  std::vector<glm::dvec3> previous_samples;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    const HermiteSegment& s = segments[i];
    const double chord = glm::length(s.p1 - s.p0);
    std::vector<glm::dvec3> samples;
    samples.reserve(samples_per_segment + 1);
    glm::dvec3 previous_derivative(0.0);
    bool reversed = false;
    double overshoot = 0.0;
    for (int k = 0; k <= samples_per_segment; ++k) {
      const double u = static_cast<double>(k) / samples_per_segment;
      const glm::dvec3 p = s.position(u);
      samples.push_back(p);
      if (chord == 0.0) continue;  // a resting knot pair: the curve stands still
      const glm::dvec3 d1 = s.derivative(u);
      const double speed = glm::length(d1);
      if (speed > 1e-12 * chord) {
        curvatures.push_back(glm::length(glm::cross(d1, s.secondDerivative(u))) /
                             (speed * speed * speed));
        if (glm::length(previous_derivative) > 0.0 && glm::dot(previous_derivative, d1) < 0.0 &&
            k > 0 && k < samples_per_segment) {
          reversed = true;
        }
        previous_derivative = d1;
      }
      double nearest = distanceToSegment(p, s.p0, s.p1);
      if (i > 0) nearest = std::min(nearest, distanceToSegment(p, segments[i - 1].p0, s.p0));
      if (i + 1 < segments.size())
        nearest = std::min(nearest, distanceToSegment(p, s.p1, segments[i + 1].p1));
      overshoot = std::max(overshoot, nearest);
    }
    if (chord > 0.0) m.max_overshoot_ratio = std::max(m.max_overshoot_ratio, overshoot / chord);
    if (reversed) ++m.cusps;
    // Loops: the segment crossing itself, or crossing the previous segment away from the knot
    // they share, where the fixes' own polyline (two chords meeting at a knot) cannot cross.
    bool loop = polylineCrosses(samples, samples, true);
    if (!loop && !previous_samples.empty()) {
      std::vector<glm::dvec3> before(previous_samples.begin(), previous_samples.end() - 1);
      std::vector<glm::dvec3> after(samples.begin() + 1, samples.end());
      loop = polylineCrosses(before, after, false);
    }
    if (loop) ++m.loops;
    previous_samples = std::move(samples);
  }
  if (!curvatures.empty()) {
    std::sort(curvatures.begin(), curvatures.end());
    m.max_curvature_1_m = curvatures.back();
    m.p99_curvature_1_m = curvatures[static_cast<std::size_t>(0.99 * (curvatures.size() - 1))];
  }
  return m;
}

}  // namespace sharksim
