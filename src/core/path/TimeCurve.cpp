#include "core/path/TimeCurve.h"

#include "core/path/PchipSlopes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace sharksim {

namespace {

[[noreturn]] void reject(const std::string& what, std::size_t i, const BigVector<double>& t) {
  std::ostringstream message;
  message.precision(17);
  message << "TimeCurve: " << what << " at knot " << i << " (t = " << t[i];
  if (i > 0) message << " after " << t[i - 1];
  message << ")";
  throw std::invalid_argument(message.str());
}

constexpr double kSmallestStep_s = 1.0 / std::numeric_limits<double>::max();

}  // namespace

TimeCurve::TimeCurve(const std::vector<double>& knot_times_s)
    : TimeCurve(BigVector<double>(knot_times_s.begin(), knot_times_s.end())) {}

TimeCurve::TimeCurve(std::initializer_list<double> knot_times_s)
    : TimeCurve(BigVector<double>(knot_times_s)) {}

TimeCurve::TimeCurve(BigVector<double> knot_times_s) : times_s_(std::move(knot_times_s)) {
  const BigVector<double>& t = times_s_;
  const std::size_t n = t.size();
  if (n == 0) throw std::invalid_argument("TimeCurve: no knots");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(t[i])) reject("non-finite time", i, t);
    if (i == 0) continue;
    if (!(t[i] > t[i - 1])) reject("time not strictly increasing", i, t);
    // A step whose secant 1/h overflows (h up to 1 / DBL_MAX, about 5.6e-309 s) would make the
    // tangents inf or NaN; compared without dividing, which would be the slowest part of this loop.
    const double h = t[i] - t[i - 1];
    if (h <= kSmallestStep_s) reject("times too close together", i, t);
    if (!std::isfinite(h)) reject("step overflows", i, t);
  }
}

// The secant of index against time over [t_k, t_{k+1}] is (k + 1 - k) / h_k = 1 / h_k; the
// expressions below are SciPy's (scipy/interpolate/_cubic.py), in its order of operations, so
// that the tangents agree with it to the last bit rather than to a tolerance.
double TimeCurve::tangent_per_s(std::size_t k) const {
  const BigVector<double>& t = times_s_;
  const std::size_t n = t.size();
  if (n < 2) return 0.0;
  // SciPy: two points are joined by a straight line.
  if (n == 2) return 1.0 / (t[1] - t[0]);
  if (k == 0) {
    const double h0 = t[1] - t[0], h1 = t[2] - t[1];
    return detail::pchipEdgeSlope(h0, h1, 1.0 / h0, 1.0 / h1);
  }
  if (k + 1 >= n) {
    const double hl = t[n - 1] - t[n - 2], hl1 = t[n - 2] - t[n - 3];
    return detail::pchipEdgeSlope(hl, hl1, 1.0 / hl, 1.0 / hl1);
  }
  const double h_prev = t[k] - t[k - 1];
  const double m_prev = 1.0 / h_prev;
  const double h = t[k + 1] - t[k];
  const double m = 1.0 / h;
  // Weighted harmonic mean of the two secants (SPEC 5); both are positive, so SciPy's zero
  // case (secants of different sign or zero) cannot occur.
  const double w1 = 2 * h + h_prev;
  const double w2 = h + 2 * h_prev;
  const double whmean = (w1 / m_prev + w2 / m) / (w1 + w2);
  return 1.0 / whmean;
}

std::size_t TimeCurve::segmentAt(double t_s) const {
  const auto after = std::upper_bound(times_s_.begin(), times_s_.end(), t_s);
  return static_cast<std::size_t>(after - times_s_.begin()) - 1;
}

// Normalised Hermite form on u = (t - t_i) / h_i: marker = i + p(u) with p(0) = 0, p(1) = 1,
// p'(0) = a = h m_i, p'(1) = b = h m_{i+1}; the h00 term vanishes (it multiplies index 0 of the
// segment) and h01 contributes 3u^2 - 2u^3. Working in u keeps the numbers O(1) whatever the
// clock reads (epoch seconds) and makes the value at a knot exact: p(0) is exactly 0.
double TimeCurve::markerOn(std::size_t segment, double t_s) const {
  const double t0 = times_s_[segment];
  const double h = times_s_[segment + 1] - t0;
  const double u = (t_s - t0) / h;
  const double a = h * tangent_per_s(segment);
  const double b = h * tangent_per_s(segment + 1);
  const double p = u * (a + u * ((3 - 2 * a - b) + u * (a + b - 2)));
  // p is monotone on [0, 1], but rounding can take it a hair past 1 just before the next knot,
  // where the next segment restarts at exactly i + 1; clamping keeps the marker non-decreasing.
  return static_cast<double>(segment) + std::clamp(p, 0.0, 1.0);
}

double TimeCurve::marker(double t_s) const {
  if (times_s_.empty()) return 0.0;
  if (std::isnan(t_s)) return t_s;
  if (t_s <= times_s_.front()) return 0.0;
  if (t_s >= times_s_.back()) return static_cast<double>(times_s_.size() - 1);
  return markerOn(segmentAt(t_s), t_s);
}

double TimeCurve::marker(double t_s, Cursor& cursor) const {
  if (times_s_.empty()) return 0.0;
  if (std::isnan(t_s)) return t_s;
  const std::size_t last = times_s_.size() - 1;
  if (t_s <= times_s_.front()) {
    cursor.segment = 0;
    return 0.0;
  }
  if (t_s >= times_s_.back()) {
    cursor.segment = last - 1;
    return static_cast<double>(last);
  }
  // Here t_0 < t_s < t_{n-1}, so the walks below stay inside [0, n-2]. A frame at 60 fps
  // moves well under one knot; a few steps each way cover playback at speed, and anything
  // further is a seek, for which binary search is cheaper than walking.
  constexpr int kMaxWalk = 8;
  std::size_t s = std::min(cursor.segment, last - 1);
  int walked = 0;
  while (t_s < times_s_[s] && walked < kMaxWalk) --s, ++walked;
  while (t_s >= times_s_[s + 1] && walked < kMaxWalk) ++s, ++walked;
  if (t_s < times_s_[s] || t_s >= times_s_[s + 1]) s = segmentAt(t_s);
  cursor.segment = s;
  return markerOn(s, t_s);
}

double TimeCurve::markerRate_per_s(double t_s) const {
  if (times_s_.size() < 2) return 0.0;
  if (std::isnan(t_s)) return t_s;
  if (t_s < times_s_.front() || t_s > times_s_.back()) return 0.0;  // the marker is clamped
  if (t_s == times_s_.back()) return tangent_per_s(times_s_.size() - 1);
  const std::size_t s = segmentAt(t_s);
  const double t0 = times_s_[s];
  const double h = times_s_[s + 1] - t0;
  const double u = (t_s - t0) / h;
  const double m0 = tangent_per_s(s);
  const double a = h * m0;
  const double b = h * tangent_per_s(s + 1);
  // p'(u) / h written as m_i + u (...) / h, so that at a knot (u = 0) it is m_i exactly.
  const double rest = u * (2 * (3 - 2 * a - b) + 3 * u * (a + b - 2)) / h;
  return std::max(m0 + rest, 0.0);
}

double TimeCurve::timeAt_s(double marker) const {
  if (times_s_.empty()) return 0.0;
  if (std::isnan(marker)) return marker;
  const std::size_t last = times_s_.size() - 1;
  if (marker <= 0) return times_s_.front();
  if (marker >= static_cast<double>(last)) return times_s_.back();
  const double whole = std::floor(marker);
  const auto s = static_cast<std::size_t>(whole);
  const double f = marker - whole;  // exact: both have the same exponent or whole is 0
  if (f == 0) return times_s_[s];

  const double t0 = times_s_[s];
  const double h = times_s_[s + 1] - t0;
  const double a = h * tangent_per_s(s);
  const double b = h * tangent_per_s(s + 1);
  const double c2 = 3 - 2 * a - b, c3 = a + b - 2;
  // Solve p(u) = f on [0, 1]. Newton converges in a few steps; p' can come close to 0 inside
  // the segment (a long gap between short steps makes a, b -> 3 and p'(1/2) -> 0), where a
  // Newton step may leave the bracket, so those steps fall back to bisection.
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  double lo = 0, hi = 1, u = f;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double g = u * (a + u * (c2 + u * c3)) - f;
    if (g == 0) break;
    (g < 0 ? lo : hi) = u;
    const double slope = a + u * (2 * c2 + 3 * u * c3);
    double next = slope > 0 ? u - g / slope : lo + 0.5 * (hi - lo);
    if (!(next > lo && next < hi)) next = lo + 0.5 * (hi - lo);
    const bool converged = std::abs(next - u) <= 2 * kEps * next || hi - lo <= 2 * kEps * hi;
    u = next;
    if (converged) break;
  }
  return std::clamp(t0 + u * h, t0, times_s_[s + 1]);
}

std::size_t TimeCurve::memoryBytes() const {
  return sizeof(*this) + times_s_.capacity() * sizeof(double);
}

}  // namespace sharksim
