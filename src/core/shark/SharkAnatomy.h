// Proportions of the generated leopard shark (Triakis semifasciata), shared by the mesh and the
// rig so a fin's bones sit where its geometry is. Every length here is a fraction of the total
// length L; s = x / L runs from the snout tip (0) to the tip of the caudal fin's upper lobe (1).
// Model frame (thesis 4.3): spine along +x, y up, z toward the shark's left. Sources and the
// choice of every number: docs/shark-model.md.
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <vector>

#include "core/shark/Fin.h"

namespace sharksim::anatomy {

// Cross-section of the body at s: an ellipse around (x, centre_y), with different upper and
// lower half-heights (the belly is flatter than the back, the head depressed).
struct BodySection {
  double centre_y = 0;  // the vertebral axis; rises in the caudal fin (heterocercal tail)
  double half_width = 0;
  double half_height_top = 0;
  double half_height_bottom = 0;
};

BodySection bodySection(double s);

// How far (x, y, z) lies outside the body's surface at its x: 1 on the surface, < 1 inside.
double bodyRadiusRatio(const glm::dvec3& p);

// The root bone (thesis 4.3.1): between the pectoral fins and the first dorsal fin, so the
// head swings freely and the motion is subcarangiform rather than eel-like.
constexpr double kRootS = 0.30;

using sharksim::Fin;
constexpr int kFinCount = 8;

// A fin as a Coons patch over (u, t) in [0,1]^2 in the fin's plane: point = plane_origin +
// p * plane_p + q * plane_q for the 2D point (p, q) of the patch. Sides: `base` (t = 0, inside
// the body) from the origin (u = 0) to the insertion (u = 1); `leading` (u = 0) from the origin
// to the apex; `inner` (u = 1) from the insertion to the free rear tip; `outer` (t = 1) from the
// apex to the free rear tip. Each side is a list of control points, smoothed by the mesh.
struct FinOutline {
  std::vector<glm::dvec2> base, leading, inner, outer;
  glm::dvec3 plane_origin{0.0}, plane_p{1, 0, 0}, plane_q{0, 1, 0};
  double root_thickness = 0.006;   // slab thickness at the base, fraction of L
  double edge_thickness = 0.0008;  // at the free edges: thin, but never a zero-area rim
  // Bone pivot (where the fin leaves the body) and the bone's tip, model space, fraction of L.
  // For a pectoral fin this is the connecting bone's tip, and the leaves (alpha at the leading
  // edge, centre, beta at the rear) pivot on the base and point at apex, outer middle, rear tip.
  glm::dvec3 pivot{0.0}, tip{0.0};
  glm::dvec3 leaf_pivot[3]{}, leaf_tip[3]{};
};

FinOutline finOutline(Fin fin);

// The caudal fin spans s in [kCaudalFromS, kCaudalToS] between the vertebral axis and this
// ventral margin (model y, fraction of L); the lower lobe's tip is the margin's lowest point.
constexpr double kCaudalFromS = 0.735, kCaudalToS = 0.994;
constexpr glm::dvec2 kCaudalLowerTip{0.835, -0.070};
double caudalVentralMargin(double s);

glm::dvec3 finPoint(const FinOutline& fin, const glm::dvec2& pq);

}  // namespace sharksim::anatomy
