// The space curve (thesis 4.2.2, SPEC 6): cubic Hermite segments through every used fix.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <string>
#include <vector>

#include "core/util/BigVector.h"

namespace sharksim {

enum class SplineKind {
  Thesis,       // the thesis's tangent rule, with its scale exposed
  CatmullRom,   // uniform Catmull-Rom, the thesis's comparison (its Fig. 5.2)
  Centripetal,  // centripetal Catmull-Rom (alpha = 0.5): no cusps or self-intersections
};

// "thesis", "catmull-rom", "centripetal"; throws std::invalid_argument for anything else.
SplineKind splineKindFromName(const std::string& name);
std::string splineKindName(SplineKind kind);

struct SpaceCurveOptions {
  SplineKind kind = SplineKind::Centripetal;
  // Thesis rule: tangent length = handle_scale x s, s = s_min + (s_max - s_min) (phi / pi)^2,
  // s_max = half the shorter adjacent chord, s_min = min_fraction x the shorter chord. The
  // thesis does not fix the scale; handle_scale 3 reads s as a Bezier handle length (SPEC 6),
  // and both values were chosen by measurement (docs/algorithms.md).
  double handle_scale = 3.0;
  double min_fraction = 0.4;
  double low_turn_cos = 0.7;  // cos(phi) at or above this: the low-turn rule
};

// One segment's Hermite data: P(u) for u in [0, 1] from p0 to p1 with P'(0) = t0, P'(1) = t1.
struct HermiteSegment {
  glm::dvec3 p0, p1, t0, t1;
  glm::dvec3 position(double u) const;
  glm::dvec3 derivative(double u) const;
  glm::dvec3 secondDerivative(double u) const;
};

class SpaceCurve {
 public:
  SpaceCurve() = default;
  // `knots` in time order; consecutive equal positions are allowed (a resting animal): the
  // segment between them has zero length and zero tangents, so it never loops.
  SpaceCurve(BigVector<glm::dvec3> knots, const SpaceCurveOptions& options);

  std::size_t knotCount() const { return knots_.size(); }
  std::size_t segmentCount() const { return knots_.size() < 2 ? 0 : knots_.size() - 1; }
  const SpaceCurveOptions& options() const { return options_; }
  const glm::dvec3& knot(std::size_t i) const { return knots_[i]; }

  // Segment i's knots and tangents: tangentOut(i) and tangentIn(i + 1), computed together so
  // that they share their chord (bit for bit the values the two calls give).
  HermiteSegment segment(std::size_t i) const;
  // Tangent leaving knot i (into segment i) and arriving at knot i (from segment i - 1), in
  // units of the segment parameter u; zero where there is no such segment. Equal for the thesis
  // rule and uniform Catmull-Rom. Both Catmull-Rom kinds compute them from the knot's neighbours
  // when asked, and the thesis rule stores one per knot: a tangent depends on at most four
  // knots, and two stored tangents a knot were 48 of a million-fix path's 109 bytes per fix.
  glm::dvec3 tangentOut(std::size_t i) const;
  glm::dvec3 tangentIn(std::size_t i) const;

  std::size_t memoryBytes() const;

 private:
  enum class Side { In, Out };
  glm::dvec3 rawTangent(std::size_t i, Side side) const;  // before limiting (limitedBy)
  void thesisTangents();

  SpaceCurveOptions options_;
  BigVector<glm::dvec3> knots_;
  BigVector<glm::dvec3> thesis_tangents_;  // the thesis rule only: one per knot, unlimited
};

}  // namespace sharksim
