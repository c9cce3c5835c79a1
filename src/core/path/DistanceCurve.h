// Distance along the path against clock time: PCHIP through (t_i, S_i), S_i the arc length at
// knot i. Monotone like the time curve, but its slope is the swimming speed itself, so a shark
// that swims steadily between irregular fixes swims steadily on screen (docs/algorithms.md).
#pragma once

#include <cstddef>

#include "core/util/BigVector.h"

namespace sharksim {

class DistanceCurve {
 public:
  DistanceCurve() = default;
  // Times strictly increasing (as for TimeCurve), distances non-decreasing, same length >= 1.
  DistanceCurve(BigVector<double> times_s, BigVector<double> distances_m);

  // s(t), clamped to the ends; ds/dt (0 outside the knots). `segment` is a cursor hint: the
  // segment of the previous call (amortised O(1) while playing); pass nullptr to search.
  double distance_m(double t_s, std::size_t* segment = nullptr) const;
  double speed_m_s(double t_s, std::size_t* segment = nullptr) const;

  std::size_t memoryBytes() const;

 private:
  std::size_t findSegment(double t_s, std::size_t* hint) const;

  BigVector<double> times_s_;
  BigVector<double> distances_m_;
  BigVector<double> slopes_m_s_;
};

}  // namespace sharksim
