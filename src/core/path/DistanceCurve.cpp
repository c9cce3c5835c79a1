#include "core/path/DistanceCurve.h"

#include "core/path/PchipSlopes.h"
#include "core/util/ParallelHalves.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sharksim {
namespace {

std::size_t findSegment(const BigVector<double>& t, double t_s, std::size_t* hint) {
  const std::size_t last = t.size() - 2;
  if (hint) {
    std::size_t s = std::min(*hint, last);
    for (int walk = 0; walk < 8; ++walk) {
      if (t_s < t[s] && s > 0) {
        --s;
      } else if (t_s >= t[s + 1] && s < last) {
        ++s;
      } else {
        break;
      }
    }
    if (t_s >= t[s] && (t_s < t[s + 1] || s == last)) {
      *hint = s;
      return s;
    }
  }
  const auto after = std::upper_bound(t.begin(), t.end(), t_s);
  const std::size_t s =
      std::min(static_cast<std::size_t>(std::max<std::ptrdiff_t>(after - t.begin() - 1, 0)), last);
  if (hint) *hint = s;
  return s;
}

// ds/dt at knot k: SciPy's PCHIP derivative, in its order of operations.
double pchipSlope(const DistanceKnots& knots, std::size_t k) {
  const BigVector<double>& t = knots.times_s;
  const BigVector<double>& s = knots.distances_m;
  const std::size_t n = t.size();
  if (n < 2) return 0.0;
  auto secant = [&](std::size_t j) { return (s[j + 1] - s[j]) / (t[j + 1] - t[j]); };
  if (n == 2) return secant(0);
  if (k == 0) return detail::pchipEdgeSlope(t[1] - t[0], t[2] - t[1], secant(0), secant(1));
  if (k + 1 >= n)
    return detail::pchipEdgeSlope(t[n - 1] - t[n - 2], t[n - 2] - t[n - 3], secant(n - 2),
                                  secant(n - 3));
  const double h0 = t[k] - t[k - 1], h1 = t[k + 1] - t[k];
  const double m0 = secant(k - 1), m1 = secant(k);
  // Fritsch-Carlson: zero where the shark rests on either side, else the weighted harmonic
  // mean (SPEC 5), so s(t) never runs backwards.
  if (m0 <= 0.0 || m1 <= 0.0) return 0.0;
  const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
  return (w1 + w2) / (w1 / m0 + w2 / m1);
}

}  // namespace

DistanceCurve::DistanceCurve(const DistanceKnots& knots) {
  const std::size_t n = knots.times_s.size();
  if (n == 0 || knots.distances_m.size() != n)
    throw std::invalid_argument("DistanceCurve: times and distances differ in length");
  slopes_m_s_.resize(n);
  // Each slope reads only its knot's neighbours: two threads on long tracks.
  forRangeInTwoHalves(n, 100000, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) slopes_m_s_[k] = pchipSlope(knots, k);
  });
}

double DistanceCurve::distance_m(const DistanceKnots& knots, double t_s,
                                 std::size_t* segment) const {
  const BigVector<double>& t = knots.times_s;
  const BigVector<double>& distances_m = knots.distances_m;
  if (distances_m.empty() || slopes_m_s_.size() != distances_m.size()) return 0.0;
  if (t.size() == 1 || t_s <= t.front()) return distances_m.front();
  if (t_s >= t.back()) return distances_m.back();
  const std::size_t k = findSegment(t, t_s, segment);
  const double h = t[k + 1] - t[k];
  const double u = (t_s - t[k]) / h;
  const double s0 = distances_m[k], s1 = distances_m[k + 1];
  const double a = h * slopes_m_s_[k], b = h * slopes_m_s_[k + 1];
  const double u2 = u * u, u3 = u2 * u;
  const double value =
      (2 * u3 - 3 * u2 + 1) * s0 + (-2 * u3 + 3 * u2) * s1 + (u3 - 2 * u2 + u) * a + (u3 - u2) * b;
  return std::clamp(value, s0, s1);
}

double DistanceCurve::speed_m_s(const DistanceKnots& knots, double t_s,
                                std::size_t* segment) const {
  const BigVector<double>& t = knots.times_s;
  const BigVector<double>& distances_m = knots.distances_m;
  if (distances_m.size() < 2 || slopes_m_s_.size() != distances_m.size()) return 0.0;
  if (t_s < t.front() || t_s > t.back()) return 0.0;
  const std::size_t k = findSegment(t, t_s, segment);
  const double h = t[k + 1] - t[k];
  const double u = (t_s - t[k]) / h;
  const double a = h * slopes_m_s_[k], b = h * slopes_m_s_[k + 1];
  const double ds = distances_m[k + 1] - distances_m[k];
  const double derivative =
      (6 * u * u - 6 * u) * -ds + (3 * u * u - 4 * u + 1) * a + (3 * u * u - 2 * u) * b;
  return std::max(derivative / h, 0.0);
}

std::size_t DistanceCurve::memoryBytes() const {
  return sizeof(*this) + slopes_m_s_.capacity() * sizeof(double);
}

}  // namespace sharksim
