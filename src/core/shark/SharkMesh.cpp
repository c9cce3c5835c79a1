#include "core/shark/SharkMesh.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/shark/MeshDraft.h"
#include "core/shark/Skeleton.h"
#include "core/shark/SkinWeights.h"
#include "core/util/Angles.h"

namespace sharksim {
namespace {

using detail::MeshDraft;

constexpr anatomy::Fin kFins[anatomy::kFinCount] = {
    anatomy::Fin::PectoralLeft, anatomy::Fin::PectoralRight, anatomy::Fin::PelvicLeft,
    anatomy::Fin::PelvicRight,  anatomy::Fin::FirstDorsal,   anatomy::Fin::SecondDorsal,
    anatomy::Fin::Anal,         anatomy::Fin::Caudal};

// Ring positions along the body: evenly spaced (so the saddles are drawn evenly), four times
// denser at the snout, whose sections grow like sqrt(s).
std::vector<double> ringPositions(int rings) {
  constexpr int kSamples = 4000;
  std::vector<double> cumulative(kSamples + 1, 0.0);
  auto density = [](double s) { return 1.0 + 3.0 * std::exp(-s / 0.025); };
  for (int k = 1; k <= kSamples; ++k) {
    const double s0 = static_cast<double>(k - 1) / kSamples, s1 = static_cast<double>(k) / kSamples;
    cumulative[k] = cumulative[k - 1] + 0.5 * (density(s0) + density(s1)) * (s1 - s0);
  }
  std::vector<double> out;
  for (int i = 0; i < rings; ++i) {
    const double target = cumulative.back() * (i + 1) / (rings + 1);
    const auto it = std::lower_bound(cumulative.begin(), cumulative.end(), target);
    const std::size_t k = static_cast<std::size_t>(it - cumulative.begin());
    const double w = (target - cumulative[k - 1]) / (cumulative[k] - cumulative[k - 1]);
    out.push_back((static_cast<double>(k - 1) + w) / kSamples);
  }
  return out;
}

// The fusiform body: elliptical rings around the vertebral axis, closed by one vertex at the
// snout tip and one at the tip of the upper caudal lobe.
void addBody(MeshDraft& draft, int rings, int around) {
  const std::uint32_t nose =
      draft.add({0.0, anatomy::bodySection(0.0).centre_y, 0.0}, MeshPart::body(), 0.0, 0.25,
                detail::bodyColour(0.0, kPi / 2));
  const std::uint32_t first = nose + 1;
  for (double s : ringPositions(rings)) {
    const anatomy::BodySection b = anatomy::bodySection(s);
    for (int j = 0; j < around; ++j) {
      const double theta = 2 * kPi * j / around;
      const double sin_t = std::sin(theta);
      const double half_height = sin_t >= 0 ? b.half_height_top : b.half_height_bottom;
      const glm::dvec3 p{s, b.centre_y + half_height * sin_t, b.half_width * std::cos(theta)};
      draft.add(p, MeshPart::body(), s, static_cast<double>(j) / around,
                detail::bodyColour(s, theta));
    }
  }
  const std::uint32_t tail =
      draft.add({1.0, anatomy::bodySection(1.0).centre_y, 0.0}, MeshPart::body(), 1.0, 0.25,
                detail::bodyColour(1.0, kPi / 2));
  auto at = [&](int ring, int j) {
    return first + static_cast<std::uint32_t>(ring * around + (j % around));
  };
  // Outward winding: s grows toward the tail and theta turns from +z toward +y.
  for (int j = 0; j < around; ++j) draft.triangle(nose, at(0, j), at(0, j + 1));
  for (int i = 0; i + 1 < rings; ++i) {
    for (int j = 0; j < around; ++j) {
      draft.triangle(at(i, j), at(i + 1, j), at(i, j + 1));
      draft.triangle(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  for (int j = 0; j < around; ++j) draft.triangle(tail, at(rings - 1, j + 1), at(rings - 1, j));
}

// Smooth vertex normals: the area-weighted sum of the faces around each vertex. The body's rings
// share vertices, so it shades smoothly; each fin face has its own vertices, so a fin's two
// sides keep opposite normals and light from either side.
std::vector<glm::dvec3> vertexNormals(const MeshDraft& draft) {
  std::vector<glm::dvec3> n(draft.position.size(), glm::dvec3(0.0));
  for (std::size_t k = 0; k < draft.triangles.size(); k += 3) {
    const std::uint32_t a = draft.triangles[k], b = draft.triangles[k + 1],
                        c = draft.triangles[k + 2];
    const glm::dvec3 face =
        glm::cross(draft.position[b] - draft.position[a], draft.position[c] - draft.position[a]);
    n[a] += face;
    n[b] += face;
    n[c] += face;
  }
  for (auto& v : n) {
    const double length = glm::length(v);
    v = length > 0 ? v / length : glm::dvec3(1.0, 0.0, 0.0);
  }
  return n;
}

}  // namespace

SharkMesh buildSharkMesh(const SharkMeshOptions& options) {
  if (!(options.body_length_m > 0.0) || !std::isfinite(options.body_length_m))
    throw std::invalid_argument("body length must be a positive number of metres");
  if (options.target_vertices < kMinSharkVertices || options.target_vertices > kMaxSharkVertices)
    throw std::invalid_argument("vertex count must be between " +
                                std::to_string(kMinSharkVertices) + " and " +
                                std::to_string(kMaxSharkVertices));
  // One resolution scale for the whole shark, then as many body rings as the target allows.
  const double scale = std::sqrt(static_cast<double>(options.target_vertices) / 10000.0);
  const int around = 4 * std::max(4, static_cast<int>(std::lround(14 * scale)));
  std::size_t fin_vertices = 0;
  for (anatomy::Fin fin : kFins) fin_vertices += detail::finVertexCount(fin, scale);
  const std::size_t body_budget =
      options.target_vertices > fin_vertices + 2 ? options.target_vertices - fin_vertices - 2 : 0;
  const int rings = std::max(40, static_cast<int>(body_budget / static_cast<std::size_t>(around)));

  MeshDraft draft;
  const std::size_t expected = 2 + static_cast<std::size_t>(rings * around) + fin_vertices;
  draft.position.reserve(expected);
  draft.part.reserve(expected);
  draft.u.reserve(expected);
  draft.t.reserve(expected);
  draft.colour.reserve(expected);
  addBody(draft, rings, around);
  for (anatomy::Fin fin : kFins) detail::addFin(draft, fin, scale);
  const std::vector<glm::dvec3> normals = vertexNormals(draft);

  SharkMesh mesh;
  const double L = options.body_length_m;
  const std::size_t n = draft.position.size();
  mesh.body_length_m = L;
  mesh.x_m.resize(n);
  mesh.y_m.resize(n);
  mesh.z_m.resize(n);
  mesh.normal_x.resize(n);
  mesh.normal_y.resize(n);
  mesh.normal_z.resize(n);
  mesh.rgb.resize(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    mesh.x_m[i] = static_cast<float>(draft.position[i].x * L);
    mesh.y_m[i] = static_cast<float>(draft.position[i].y * L);
    mesh.z_m[i] = static_cast<float>(draft.position[i].z * L);
    mesh.normal_x[i] = static_cast<float>(normals[i].x);
    mesh.normal_y[i] = static_cast<float>(normals[i].y);
    mesh.normal_z[i] = static_cast<float>(normals[i].z);
    mesh.rgb[3 * i] = draft.colour[i].r;
    mesh.rgb[3 * i + 1] = draft.colour[i].g;
    mesh.rgb[3 * i + 2] = draft.colour[i].b;
  }
  mesh.part.assign(draft.part.begin(), draft.part.end());
  mesh.u.assign(draft.u.begin(), draft.u.end());
  mesh.t.assign(draft.t.begin(), draft.t.end());
  mesh.triangles = std::move(draft.triangles);
  mesh.closed = true;  // the body's rings end in single vertices, the fins are slabs with rims
  return mesh;
}

SharkMesh buildSkinnedSharkMesh(const Skeleton& skeleton, std::size_t target_vertices) {
  SharkMesh mesh = buildSharkMesh({skeleton.bodyLength_m(), target_vertices});
  bindSkin(mesh, skeleton);
  return mesh;
}

}  // namespace sharksim
