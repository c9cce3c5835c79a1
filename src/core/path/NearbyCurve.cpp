#include "core/path/NearbyCurve.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace sharksim {
namespace {

// A segment (or a piece of one) in Bezier form: b0 and b3 on the curve, b1 and b2 its handles.
struct Bezier {
  glm::dvec3 b[4];
};

Bezier bezierOf(const HermiteSegment& s) {
  return {{s.p0, s.p0 + s.t0 / 3.0, s.p1 - s.t1 / 3.0, s.p1}};
}

Box3 hullOf(const Bezier& c) {
  Box3 box;
  for (const auto& p : c.b) box.add(p);
  return box;
}

// de Casteljau at the middle: both halves in Bezier form, exactly.
void split(const Bezier& c, Bezier& left, Bezier& right) {
  const glm::dvec3 m01 = 0.5 * (c.b[0] + c.b[1]), m12 = 0.5 * (c.b[1] + c.b[2]),
                   m23 = 0.5 * (c.b[2] + c.b[3]);
  const glm::dvec3 m012 = 0.5 * (m01 + m12), m123 = 0.5 * (m12 + m23);
  const glm::dvec3 mid = 0.5 * (m012 + m123);
  left = {{c.b[0], m01, m012, mid}};
  right = {{mid, m123, m23, c.b[3]}};
}

double distanceToSegment(const glm::dvec3& p, const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 ab = b - a;
  const double len2 = glm::dot(ab, ab);
  const double f = len2 > 0.0 ? std::clamp(glm::dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return glm::length(p - (a + f * ab));
}

// The curve lies in the hull of its control points, so no point of it is farther from the
// chord b0-b3 than the farthest handle.
double chordDeviationBound(const Bezier& c) {
  return std::max(distanceToSegment(c.b[1], c.b[0], c.b[3]),
                  distanceToSegment(c.b[2], c.b[0], c.b[3]));
}

double farthestCornerDistance(const Box3& box, const glm::dvec3& p) {
  const glm::dvec3 d = glm::max(glm::abs(p - box.lo), glm::abs(p - box.hi));
  return glm::length(d);
}

class Sampler {
 public:
  Sampler(const NearbyCurveRequest& request, NearbyCurve& out) : r_(request), out_(out) {}

  bool ok() const { return ok_; }
  void closeRun() {
    if (open_) out_.run_ends.push_back(out_.points.size());
    open_ = false;
  }

  void visit(std::size_t segment, const Bezier& c, double u0, double u1, int depth, bool inside) {
    if (!ok_) return;
    const Box3 hull = hullOf(c);
    if (!inside) {
      if (hull.distanceTo(r_.centre) > r_.radius_m) {
        closeRun();
        return;
      }
      inside = farthestCornerDistance(hull, r_.centre) <= r_.radius_m;
    }
    const double tolerance_m =
        std::max(r_.min_tolerance_m, r_.tolerance_per_m * hull.distanceTo(r_.eye));
    // 40 halvings take a 40,000 km segment below 40 nm: deeper is only rounding.
    if (depth >= 40 || chordDeviationBound(c) <= tolerance_m) {
      accept(segment, u0, u1, c);
      return;
    }
    Bezier left, right;
    split(c, left, right);
    const double um = 0.5 * (u0 + u1);
    visit(segment, left, u0, um, depth + 1, inside);
    visit(segment, right, um, u1, depth + 1, inside);
  }

 private:
  void accept(std::size_t segment, double u0, double u1, const Bezier& c) {
    // Within a run each chord starts where the last one ended, so only its end is new.
    if (!open_) out_.points.push_back({segment, u0, c.b[0]});
    open_ = true;
    out_.points.push_back({segment, u1, c.b[3]});
    ok_ = out_.points.size() <= r_.max_points;
  }

  const NearbyCurveRequest& r_;
  NearbyCurve& out_;
  bool open_ = false;
  bool ok_ = true;
};

}  // namespace

Box3 segmentHull(const HermiteSegment& segment) {
  return hullOf(bezierOf(segment));
}

RunBoxIndex indexSegments(const SpaceCurve& curve) {
  return RunBoxIndex(curve.segmentCount(),
                     [&](std::size_t k) { return segmentHull(curve.segment(k)); });
}

bool sampleNearbyCurve(const SpaceCurve& curve, const RunBoxIndex& segments,
                       const NearbyCurveRequest& request, NearbyCurve& out,
                       const std::function<bool(std::size_t)>& include) {
  out.clear();
  std::vector<std::size_t> candidates;
  segments.candidates(request.centre, request.radius_m, candidates);
  Sampler sampler(request, out);
  std::size_t previous = static_cast<std::size_t>(-1);
  for (std::size_t k : candidates) {
    if (k >= curve.segmentCount()) break;
    if (k != previous + 1) sampler.closeRun();  // a run continues only into the next segment
    previous = k;
    if (include && !include(k)) {
      sampler.closeRun();
      continue;
    }
    sampler.visit(k, bezierOf(curve.segment(k)), 0.0, 1.0, 0, false);
    if (!sampler.ok()) return false;
  }
  sampler.closeRun();
  return true;
}

}  // namespace sharksim
