// Distance along the path against clock time: PCHIP through (t_i, S_i), S_i the arc length at
// knot i. Monotone like the time curve, but its slope is the swimming speed itself, so a shark
// that swims steadily between irregular fixes swims steadily on screen (docs/algorithms.md).
// The knots are the time curve's times and the arc-length table's cumulative lengths, read
// where they are: the curve keeps only its slopes, 8 bytes a knot instead of 24. Unlike the
// space curve's tangents, the slopes are stored: the tail-beat phase integrates s(t) at about
// eight points a knot, and computing two slopes (ten divisions) at each made loading a
// million-fix track 50 % slower (BM_PhaseTableBuild 448 -> 688 ms).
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

  std::size_t memoryBytes() const;

 private:
  BigVector<double> slopes_m_s_;  // SciPy's PCHIP derivative of distance against time
};

}  // namespace sharksim
