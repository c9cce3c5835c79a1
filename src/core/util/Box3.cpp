#include "core/util/Box3.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <limits>

namespace sharksim {

void Box3::add(const glm::dvec3& p) {
  lo = glm::min(lo, p);
  hi = glm::max(hi, p);
}

void Box3::add(const Box3& b) {
  if (b.empty()) return;
  add(b.lo);
  add(b.hi);
}

double Box3::distanceTo(const glm::dvec3& p) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  const glm::dvec3 nearest = glm::clamp(p, lo, hi);
  return glm::length(p - nearest);
}

void Box3::toBounds(double bounds[6]) const {
  const bool none = empty();
  for (int c = 0; c < 3; ++c) {
    bounds[2 * c] = none ? 0.0 : lo[c];
    bounds[2 * c + 1] = none ? 0.0 : hi[c];
  }
}

}  // namespace sharksim
