#include "core/path/RunBoxIndex.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace sharksim {

RunBoxIndex::RunBoxIndex(std::size_t count, const std::function<Box3(std::size_t)>& box_of)
    : count_(count) {
  runs_.resize((count + kRun - 1) / kRun);
  for (std::size_t i = 0; i < count; ++i) runs_[i / kRun].add(box_of(i));
}

void RunBoxIndex::candidates(const glm::dvec3& centre, double radius,
                             std::vector<std::size_t>& out) const {
  out.clear();
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    if (!(runs_[r].distanceTo(centre) <= radius)) continue;
    const std::size_t end = std::min(count_, (r + 1) * kRun);
    for (std::size_t i = r * kRun; i < end; ++i) out.push_back(i);
  }
}

std::size_t RunBoxIndex::countCandidates(const glm::dvec3& centre, double radius) const {
  std::size_t n = 0;
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    if (runs_[r].distanceTo(centre) <= radius) n += std::min(count_, (r + 1) * kRun) - r * kRun;
  }
  return n;
}

}  // namespace sharksim
