// The generated leopard shark (Triakis semifasciata): a skinned triangle mesh built in code at
// start-up (docs/shark-model.md). Arrays are structure-of-arrays floats so skinning streams them.
#pragma once

#include <glm/mat4x4.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/shark/Fin.h"
#include "core/util/BigVector.h"

namespace sharksim {

class Skeleton;

// Linear blend skinning data (SPEC 8), laid out as glTF's JOINTS_0 and WEIGHTS_0: 4 influences
// per vertex, weights in [0, 1] summing to 1, unused slots joint 0 with weight 0.
struct SkinBinding {
  BigVector<std::uint16_t> joints;
  BigVector<float> weights;
  std::vector<glm::dmat4> inverse_bind_matrices;  // B_b^-1, one per bone
};

struct SharkMesh {
  double body_length_m = 1.0;
  // Rest pose, model space (m): x from the nose (0) to the tail tip (L), y up, z to the left.
  BigVector<float> x_m, y_m, z_m;
  BigVector<float> normal_x, normal_y, normal_z;  // unit; smooth on the body
  BigVector<std::uint8_t> rgb;                    // 3 per vertex, sRGB
  // Which surface each vertex is on; (u, t) say where on it. Body: u = x / L of its ring, t = angle
  // around the body / 2 pi (0 left flank, 0.25 back). Fins: u along the chord (0 front), t from
  // the base (0, inside the body) outward.
  BigVector<MeshPart> part;
  BigVector<float> u, t;
  std::vector<std::uint32_t> triangles;  // 3 per triangle, counter-clockwise seen from outside
  // Every edge used once each way, so no back face is ever visible (a renderer may cull them).
  // True for the generated shark; a loaded model may have open, one-sided parts.
  bool closed = false;
  SkinBinding skin;

  std::size_t vertexCount() const { return x_m.size(); }
  std::size_t triangleCount() const { return triangles.size() / 3; }
};

struct SharkMeshOptions {
  double body_length_m = 1.0;
  std::size_t target_vertices = 12000;  // the result is within a few percent of this
};

constexpr std::size_t kMinSharkVertices = 2000, kMaxSharkVertices = 2000000;

// Geometry, normals and colours; no skin. Throws std::invalid_argument on a non-positive length
// or a vertex target outside [kMinSharkVertices, kMaxSharkVertices].
SharkMesh buildSharkMesh(const SharkMeshOptions& options);

// The mesh of the skeleton's body length with its skin bound to that skeleton (SkinWeights.h):
// what the application and `sharksim-cli model` use.
SharkMesh buildSkinnedSharkMesh(const Skeleton& skeleton, std::size_t target_vertices = 12000);

}  // namespace sharksim
