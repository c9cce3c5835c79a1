// An axis-aligned box that grows to hold points: the extent of a track, a run of a path, a
// curve's hull. Empty until the first point.
#pragma once

#include <glm/vec3.hpp>

namespace sharksim {

struct Box3 {
  glm::dvec3 lo{1e300};
  glm::dvec3 hi{-1e300};
  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void add(const glm::dvec3& p);
  void add(const Box3& b);
  // Distance from `p` to the nearest point of the box (0 inside); infinity when empty.
  double distanceTo(const glm::dvec3& p) const;
  glm::dvec3 centre() const { return 0.5 * (lo + hi); }
  // VTK's order: x_lo, x_hi, y_lo, y_hi, z_lo, z_hi; all 0 when empty.
  void toBounds(double bounds[6]) const;
};

}  // namespace sharksim
