// Distance along the path against clock time: PCHIP through (t_i, S_i), S_i the arc length at
// knot i. Monotone like the time curve, but its slope is the swimming speed itself, so a shark
// that swims steadily between irregular fixes swims steadily on screen (docs/algorithms.md).
// The knots are the time curve's times and the arc-length table's cumulative lengths, read
// where they are, and the PCHIP slopes are computed from a knot's neighbours when asked: the
// curve keeps nothing per knot (a million-fix path held three 8 MB arrays for it once).
#pragma once

#include <cstddef>

#include "core/util/BigVector.h"

namespace sharksim {

// The curve's knots, owned elsewhere: times strictly increasing (as for TimeCurve), distances
// non-decreasing, same length >= 1. Every call takes the knots the curve was built from.
struct DistanceKnots {
  const BigVector<double>& times_s;
  const BigVector<double>& distances_m;
};

class DistanceCurve {
 public:
  DistanceCurve() = default;
  explicit DistanceCurve(const DistanceKnots& knots);

  // s(t), clamped to the ends; ds/dt (0 outside the knots). `segment` is a cursor hint: the
  // segment of the previous call (amortised O(1) while playing); pass nullptr to search.
  double distance_m(const DistanceKnots& knots, double t_s, std::size_t* segment = nullptr) const;
  double speed_m_s(const DistanceKnots& knots, double t_s, std::size_t* segment = nullptr) const;

  // ds/dt at knot k in m/s: SciPy's PCHIP derivative of distance against time.
  double slope_m_s(const DistanceKnots& knots, std::size_t k) const;

  std::size_t memoryBytes() const;

 private:
  std::size_t knot_count_ = 0;  // 0: not built, and every call answers 0
};

}  // namespace sharksim
