// Internal to the shark mesh builder: the mesh while it is built, in fractions of L and double
// precision, before normals and the scale to metres.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

#include "core/shark/SharkAnatomy.h"
#include "core/shark/SharkMesh.h"

namespace sharksim::detail {

struct Rgb {
  std::uint8_t r, g, b;
};

struct MeshDraft {
  std::vector<glm::dvec3> position;
  std::vector<MeshPart> part;
  std::vector<float> u, t;
  std::vector<Rgb> colour;
  std::vector<std::uint32_t> triangles;

  std::uint32_t add(const glm::dvec3& p, MeshPart which, double u_value, double t_value, Rgb c) {
    position.push_back(p);
    part.push_back(which);
    u.push_back(static_cast<float>(u_value));
    t.push_back(static_cast<float>(t_value));
    colour.push_back(c);
    return static_cast<std::uint32_t>(position.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    triangles.insert(triangles.end(), {a, b, c});
  }
};

// Grid size of one face of a fin at resolution scale 1 (about 10,000 vertices in all).
struct FinGrid {
  int chord = 0, span = 0;
};
FinGrid finGrid(anatomy::Fin fin, double scale);
std::size_t finVertexCount(anatomy::Fin fin, double scale);

// A fin as a closed slab: two faces offset along the fin plane's normal by the local
// half-thickness, joined by a rim along the whole outline.
void addFin(MeshDraft& draft, anatomy::Fin fin, double scale);

// The leopard shark's colours (SharkColours.cpp): grey-bronze back, pale belly, dark saddles
// across the back and dark spots on the flanks. theta: angle around the body, 0 = left flank,
// pi/2 = dorsal midline.
Rgb bodyColour(double s, double theta);
// A fin's colour at model point p (fractions of L); `upper` for the face that looks up.
Rgb finColour(anatomy::Fin fin, const glm::dvec3& p, bool upper);

}  // namespace sharksim::detail
