#include "core/path/SpaceCurve.h"
#include "core/util/Angles.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sharksim {
namespace {

// Below this, two directions count as parallel (|A x B| relative to |A||B|).
constexpr double kParallelSine = 1e-9;

// A Bezier handle (tangent / 3) longer than half its segment's chord lets the two handles of a
// segment cross, which is how cubic segments loop; uniform Catmull-Rom does that at uneven
// spacing. Limiting every kind the same way keeps their comparison fair.
glm::dvec3 limitedBy(glm::dvec3 tangent, double chord_m) {
  // Most tangents are well inside the limit: squared lengths say so without two square roots.
  // The margin covers every rounding of both sides, so the answer is the exact test's.
  const double squared = glm::dot(tangent, tangent);
  if (squared < 2.25 * chord_m * chord_m * (1.0 - 1e-12)) return tangent;
  const double limit = 1.5 * chord_m;
  const double length = glm::length(tangent);
  if (length > limit) tangent *= limit / length;
  return tangent;
}

// Centripetal Catmull-Rom (Barry-Goldman, knot spacing |chord|^0.5) at a knot, as a Hermite
// tangent per unit of a side's parameter span (multiply by that side's root to get the side's
// tangent): `in` and `out` are the chords arriving and leaving, with the square roots of their
// lengths, and `through` the chord across the knot. Zero at a resting knot.
glm::dvec3 centripetalKnotTangent(const glm::dvec3& in, double in_root, const glm::dvec3& out,
                                  double out_root, const glm::dvec3& through) {
  if (in_root == 0.0 || out_root == 0.0) return glm::dvec3(0.0);
  return in / in_root - through / (in_root + out_root) + out / out_root;
}

}  // namespace

SplineKind splineKindFromName(const std::string& name) {
  if (name == "thesis") return SplineKind::Thesis;
  if (name == "catmull-rom") return SplineKind::CatmullRom;
  if (name == "centripetal") return SplineKind::Centripetal;
  throw std::invalid_argument("unknown spline '" + name +
                              "'; expected thesis, catmull-rom or centripetal");
}

std::string splineKindName(SplineKind kind) {
  switch (kind) {
    case SplineKind::Thesis:
      return "thesis";
    case SplineKind::CatmullRom:
      return "catmull-rom";
    case SplineKind::Centripetal:
      return "centripetal";
  }
  return "unknown";
}

// Hermite basis M = [[2,-2,1,1],[-3,3,-2,-1],[0,0,1,0],[1,0,0,0]] (SPEC 6), expanded.
glm::dvec3 HermiteSegment::position(double u) const {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (-2 * u3 + 3 * u2) * p1 + (u3 - 2 * u2 + u) * t0 +
         (u3 - u2) * t1;
}

glm::dvec3 HermiteSegment::derivative(double u) const {
  const double u2 = u * u;
  return (6 * u2 - 6 * u) * (p0 - p1) + (3 * u2 - 4 * u + 1) * t0 + (3 * u2 - 2 * u) * t1;
}

glm::dvec3 HermiteSegment::secondDerivative(double u) const {
  return (12 * u - 6) * (p0 - p1) + (6 * u - 4) * t0 + (6 * u - 2) * t1;
}

SpaceCurve::SpaceCurve(BigVector<glm::dvec3> knots, const SpaceCurveOptions& options)
    : options_(options), knots_(std::move(knots)) {
  if (knots_.size() >= 2 && options_.kind == SplineKind::Thesis) thesisTangents();
}

void SpaceCurve::thesisTangents() {
  const std::size_t n = knots_.size();
  thesis_tangents_.assign(n, glm::dvec3(0.0));
  const double scale = options_.handle_scale;
  // End knots: along the one chord they have, at the straight-line (s_min) length.
  thesis_tangents_[0] = scale * options_.min_fraction * (knots_[1] - knots_[0]);
  thesis_tangents_[n - 1] = scale * options_.min_fraction * (knots_[n - 1] - knots_[n - 2]);
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const glm::dvec3& p = knots_[i];
    const glm::dvec3 a = p - knots_[i - 1];
    glm::dvec3 b = knots_[i + 1] - p;
    const double la = glm::length(a), lb = glm::length(b);
    if (la == 0.0 || lb == 0.0) continue;  // resting: zero tangent, no loop
    const double cos_phi = std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0);
    const double phi = std::acos(cos_phi);
    const double shorter = std::min(la, lb);
    const double s_max = 0.5 * shorter;
    const double s_min = std::min(options_.min_fraction * shorter, s_max);
    const double s = s_min + (s_max - s_min) * (phi / kPi) * (phi / kPi);
    glm::dvec3 direction;
    const glm::dvec3 through = knots_[i + 1] - knots_[i - 1];
    if (cos_phi >= options_.low_turn_cos && glm::length(through) > 0.0) {
      direction = glm::normalize(through);
    } else {
      glm::dvec3 c = glm::cross(a, b);
      // Exact reversal: look further ahead for a knot that is off the line of A.
      for (std::size_t j = i + 2; glm::length(c) <= kParallelSine * la * glm::length(b) && j < n;
           ++j) {
        b = knots_[j] - p;
        c = glm::cross(a, b);
      }
      if (glm::length(c) <= kParallelSine * la * glm::length(b)) {
        // The whole rest of the track lies on this line: turn about the vertical.
        c = glm::cross(a, glm::dvec3(0, 0, 1));
        if (glm::length(c) == 0.0) c = glm::cross(a, glm::dvec3(1, 0, 0));
      }
      glm::dvec3 d = glm::cross(a, c);
      if (glm::dot(d, b) < 0.0) d = -d;
      direction = glm::normalize(d);
    }
    thesis_tangents_[i] = scale * s * direction;
  }
}

// Knot i's tangent on one side, before the handle limit. Called only where that side has a
// segment: out for i < n - 1, in for i > 0, with n >= 2.
glm::dvec3 SpaceCurve::rawTangent(std::size_t i, Side side) const {
  const std::size_t n = knots_.size();
  if (options_.kind == SplineKind::Thesis) return thesis_tangents_[i];
  // Both Catmull-Rom kinds: an end knot's tangent is its one chord.
  if (i == 0) return knots_[1] - knots_[0];
  if (i + 1 == n) return knots_[n - 1] - knots_[n - 2];
  if (options_.kind == SplineKind::CatmullRom) return 0.5 * (knots_[i + 1] - knots_[i - 1]);
  const glm::dvec3 a = knots_[i] - knots_[i - 1];
  const glm::dvec3 b = knots_[i + 1] - knots_[i];
  const double d0 = std::sqrt(glm::length(a)), d1 = std::sqrt(glm::length(b));
  const glm::dvec3 m = centripetalKnotTangent(a, d0, b, d1, knots_[i + 1] - knots_[i - 1]);
  return side == Side::Out ? m * d1 : m * d0;
}

glm::dvec3 SpaceCurve::tangentOut(std::size_t i) const {
  if (i + 1 >= knots_.size()) return glm::dvec3(0.0);
  return limitedBy(rawTangent(i, Side::Out), glm::length(knots_[i + 1] - knots_[i]));
}

glm::dvec3 SpaceCurve::tangentIn(std::size_t i) const {
  if (i == 0 || i >= knots_.size()) return glm::dvec3(0.0);
  return limitedBy(rawTangent(i, Side::In), glm::length(knots_[i] - knots_[i - 1]));
}

HermiteSegment SpaceCurve::segment(std::size_t i) const {
  const glm::dvec3& p0 = knots_[i];
  const glm::dvec3& p1 = knots_[i + 1];
  const glm::dvec3 chord = p1 - p0;
  const double chord_m = glm::length(chord);
  if (options_.kind != SplineKind::Centripetal) {
    return {p0, p1, limitedBy(rawTangent(i, Side::Out), chord_m),
            limitedBy(rawTangent(i + 1, Side::In), chord_m)};
  }
  // rawTangent's tangents at both ends, with the chord's length and its square root computed
  // once: playback asks for several segments a frame. (Carrying the chord and the knot tangent
  // from one segment to the next in a pass over all of them was tried: a third of the square
  // roots, but the arc-length pass took 64 ms instead of 58, its segments no longer independent.)
  const double chord_root = std::sqrt(chord_m);
  glm::dvec3 t0 = chord, t1 = chord;  // an end knot's tangent is its one chord
  if (i > 0) {
    const glm::dvec3 a = p0 - knots_[i - 1];
    t0 = centripetalKnotTangent(a, std::sqrt(glm::length(a)), chord, chord_root,
                                p1 - knots_[i - 1]) *
         chord_root;
  }
  if (i + 2 < knots_.size()) {
    const glm::dvec3 b = knots_[i + 2] - p1;
    t1 = centripetalKnotTangent(chord, chord_root, b, std::sqrt(glm::length(b)),
                                knots_[i + 2] - p0) *
         chord_root;
  }
  return {p0, p1, limitedBy(t0, chord_m), limitedBy(t1, chord_m)};
}

std::size_t SpaceCurve::memoryBytes() const {
  return (knots_.capacity() + thesis_tangents_.capacity()) * sizeof(glm::dvec3);
}

}  // namespace sharksim
