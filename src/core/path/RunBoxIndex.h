// Which items of a long sequence (a path's segments, a track's fixes) may lie near a point,
// without a pass over a million of them. Items in time order are spatially coherent, so the
// boxes of runs of consecutive items are small: one box per run of kRun items is the whole
// index (3 MB for a million items), and a query tests every run box, then only the items of
// the runs it meets.
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <functional>
#include <vector>

#include "core/util/Box3.h"

namespace sharksim {

class RunBoxIndex {
 public:
  static constexpr std::size_t kRun = 16;

  RunBoxIndex() = default;
  // `box_of(i)` is item i's box (empty for an item without a position).
  RunBoxIndex(std::size_t count, const std::function<Box3(std::size_t)>& box_of);

  std::size_t size() const { return count_; }
  // Indices, ascending, of the items of every run whose box comes within `radius` of
  // `centre`: a superset of the items that do; the caller tests each.
  void candidates(const glm::dvec3& centre, double radius, std::vector<std::size_t>& out) const;
  // How many items `candidates` would give, without listing them.
  std::size_t countCandidates(const glm::dvec3& centre, double radius) const;

 private:
  std::size_t count_ = 0;
  std::vector<Box3> runs_;
};

}  // namespace sharksim
