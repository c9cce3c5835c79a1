// Fins as thin closed slabs over a Coons patch of their outline (SharkAnatomy.h), so they light
// from both sides and the whole mesh stays closed.
#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "core/shark/MeshDraft.h"
#include "core/util/Angles.h"

namespace sharksim::detail {
namespace {

using anatomy::Fin;

// A side of the outline: a Catmull-Rom curve through the control points, parametrised by the
// fraction of its arc length so grid lines on opposite sides pair up evenly.
class Side {
 public:
  explicit Side(const std::vector<glm::dvec2>& control) {
    const int n = static_cast<int>(control.size());
    auto at = [&](int i) { return control[static_cast<std::size_t>(std::clamp(i, 0, n - 1))]; };
    constexpr int kSamples = 32;
    points_.push_back(control.front());
    for (int i = 0; i + 1 < n; ++i) {
      const glm::dvec2 p0 = at(i - 1), p1 = at(i), p2 = at(i + 1), p3 = at(i + 2);
      for (int k = 1; k <= kSamples; ++k) {
        const double u = static_cast<double>(k) / kSamples, u2 = u * u, u3 = u2 * u;
        points_.push_back(0.5 * ((2.0 * p1) + (-p0 + p2) * u +
                                 (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * u2 +
                                 (-p0 + 3.0 * p1 - 3.0 * p2 + p3) * u3));
      }
    }
    length_.push_back(0.0);
    for (std::size_t i = 1; i < points_.size(); ++i)
      length_.push_back(length_.back() + glm::distance(points_[i - 1], points_[i]));
  }

  glm::dvec2 operator()(double fraction) const {
    const double target = std::clamp(fraction, 0.0, 1.0) * length_.back();
    const auto it = std::lower_bound(length_.begin(), length_.end(), target);
    if (it == length_.begin()) return points_.front();
    if (it == length_.end()) return points_.back();
    const std::size_t i = static_cast<std::size_t>(it - length_.begin());
    const double span = length_[i] - length_[i - 1];
    const double w = span > 0 ? (target - length_[i - 1]) / span : 0.0;
    return points_[i - 1] + w * (points_[i] - points_[i - 1]);
  }

 private:
  std::vector<glm::dvec2> points_;
  std::vector<double> length_;
};

FinGrid baseGrid(Fin fin) {
  switch (fin) {
    case Fin::PectoralLeft:
    case Fin::PectoralRight:
      return {14, 12};
    case Fin::PelvicLeft:
    case Fin::PelvicRight:
      return {8, 7};
    case Fin::FirstDorsal:
      return {12, 10};
    case Fin::SecondDorsal:
      return {10, 9};
    case Fin::Anal:
      return {8, 6};
    case Fin::Caudal:
      return {28, 14};
  }
  return {4, 4};
}

// Slab thickness: thickest at the root, thinning to the free edges like a fin's cartilage;
// the caudal fin's upper lobe thins with the tail itself.
double thickness(const anatomy::FinOutline& outline, Fin fin, double u, double t, double s) {
  const double span = std::pow(1.0 - t, 1.5);
  double chord;
  if (fin == Fin::Caudal) {
    const double ratio = anatomy::bodySection(s).half_width / anatomy::bodySection(0.74).half_width;
    chord = std::clamp(ratio, 0.0, 1.0);
  } else {
    chord = std::sqrt(std::sin(kPi * u));
  }
  return outline.edge_thickness + (outline.root_thickness - outline.edge_thickness) * span * chord;
}

}  // namespace

FinGrid finGrid(Fin fin, double scale) {
  const FinGrid g = baseGrid(fin);
  return {std::max(3, static_cast<int>(std::lround(g.chord * scale))),
          std::max(3, static_cast<int>(std::lround(g.span * scale)))};
}

std::size_t finVertexCount(Fin fin, double scale) {
  const FinGrid g = finGrid(fin, scale);
  return 2u * static_cast<std::size_t>(g.chord + 1) * static_cast<std::size_t>(g.span + 1);
}

void addFin(MeshDraft& draft, Fin fin, double scale) {
  const anatomy::FinOutline outline = anatomy::finOutline(fin);
  const Side base(outline.base), outer(outline.outer), leading(outline.leading),
      inner(outline.inner);
  const FinGrid grid = finGrid(fin, scale);
  const int nu = grid.chord, nt = grid.span;
  const glm::dvec2 p00 = base(0), p10 = base(1), p01 = outer(0), p11 = outer(1);
  auto coons = [&](double u, double t) {
    if (fin == Fin::Caudal) {  // vertical strips between the axis and the ventral margin
      const double s = anatomy::kCaudalFromS + u * (anatomy::kCaudalToS - anatomy::kCaudalFromS);
      const double axis = anatomy::bodySection(s).centre_y;
      return glm::dvec2{s, axis + t * (anatomy::caudalVentralMargin(s) - axis)};
    }
    return (1 - t) * base(u) + t * outer(u) + (1 - u) * leading(t) + u * inner(t) -
           ((1 - u) * (1 - t) * p00 + u * (1 - t) * p10 + (1 - u) * t * p01 + u * t * p11);
  };
  const glm::dvec3 normal = glm::normalize(glm::cross(outline.plane_p, outline.plane_q));
  const MeshPart which = MeshPart::of(fin);

  // Mid-surface grid, then the two faces.
  std::vector<glm::dvec3> mid;
  std::vector<double> half;
  for (int j = 0; j <= nt; ++j) {
    for (int i = 0; i <= nu; ++i) {
      const double u = static_cast<double>(i) / nu, t = static_cast<double>(j) / nt;
      const glm::dvec3 p = anatomy::finPoint(outline, coons(u, t));
      mid.push_back(p);
      half.push_back(0.5 * thickness(outline, fin, u, t, p.x));
    }
  }
  const std::size_t per_face = mid.size();
  const std::uint32_t first = static_cast<std::uint32_t>(draft.position.size());
  for (int face = 0; face < 2; ++face) {
    const double sign = face == 0 ? 1.0 : -1.0;
    const bool upper = sign * normal.y > 0.0 || (normal.y == 0.0 && face == 0);
    for (std::size_t k = 0; k < per_face; ++k) {
      const std::size_t column = k % (nu + 1), row = k / (nu + 1);
      const double u = static_cast<double>(column) / nu, t = static_cast<double>(row) / nt;
      const glm::dvec3 p = mid[k] + sign * half[k] * normal;
      draft.add(p, which, u, t, finColour(fin, p, upper));
    }
  }
  auto index = [&](int face, int i, int j) {
    return first +
           static_cast<std::uint32_t>(face * per_face + static_cast<std::size_t>(j * (nu + 1) + i));
  };
  // Orientation: the face offset along +normal must face +normal. The grid's own handedness
  // (u along the chord, t outward) depends on the fin, so measure it at the middle cell.
  auto midAt = [&](int i, int j) -> const glm::dvec3& {
    return mid[static_cast<std::size_t>(j) * static_cast<std::size_t>(nu + 1) +
               static_cast<std::size_t>(i)];
  };
  const glm::dvec3 du = midAt(nu / 2 + 1, nt / 2) - midAt(nu / 2, nt / 2);
  const glm::dvec3 dt = midAt(nu / 2, nt / 2 + 1) - midAt(nu / 2, nt / 2);
  const bool grid_along_normal = glm::dot(glm::cross(du, dt), normal) > 0.0;
  std::vector<std::uint32_t> front;  // the + face's triangles, to find its outline
  for (int face = 0; face < 2; ++face) {
    const bool forward = grid_along_normal == (face == 0);
    for (int j = 0; j < nt; ++j) {
      for (int i = 0; i < nu; ++i) {
        const std::uint32_t a = index(face, i, j), b = index(face, i + 1, j),
                            c = index(face, i, j + 1), d = index(face, i + 1, j + 1);
        const std::uint32_t tri[2][3] = {{a, b, c}, {b, d, c}};
        for (const auto& v : tri) {
          if (forward) {
            draft.triangle(v[0], v[1], v[2]);
          } else {
            draft.triangle(v[0], v[2], v[1]);
          }
          if (face == 0)
            front.insert(front.end(), draft.triangles.end() - 3, draft.triangles.end());
        }
      }
    }
  }
  // Rim: every outline edge a -> b of the + face gets a quad to its twin a' -> b' on the other
  // face, wound opposite to both faces' use of the edge so the slab is consistently oriented.
  std::unordered_map<std::uint64_t, int> directed;
  auto key = [](std::uint32_t a, std::uint32_t b) { return (std::uint64_t{a} << 32) | b; };
  for (std::size_t k = 0; k < front.size(); k += 3)
    for (int e = 0; e < 3; ++e) directed[key(front[k + e], front[k + (e + 1) % 3])]++;
  const std::uint32_t twin = static_cast<std::uint32_t>(per_face);
  for (std::size_t k = 0; k < front.size(); k += 3) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = front[k + e], b = front[k + (e + 1) % 3];
      if (directed.count(key(b, a))) continue;  // interior edge
      draft.triangle(b, a, a + twin);
      draft.triangle(b, a + twin, b + twin);
    }
  }
}

}  // namespace sharksim::detail
