// SciPy's PchipInterpolator end-point rule, shared by the time and distance curves. Internal.
#pragma once

#include <cmath>

namespace sharksim::detail {

// scipy.interpolate.PchipInterpolator._edge_case: a one-sided three-point estimate of the end
// derivative, from the end interval h0 with secant m0 and its neighbour h1 with m1, kept
// shape-preserving (zero when its sign differs from m0's; at most 3 m0 when the secants differ
// in sign). np.sign(NaN) is NaN, unequal to any sign, so a NaN estimate is also zero.
inline double pchipEdgeSlope(double h0, double h1, double m0, double m1) {
  const auto sign = [](double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); };
  const double d = ((2 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (std::isnan(d) || sign(d) != sign(m0)) return 0.0;
  if (sign(m0) != sign(m1) && std::abs(d) > 3 * std::abs(m0)) return 3 * m0;
  return d;
}

}  // namespace sharksim::detail
