#include "core/path/ArcLengthTable.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include "core/util/ParallelHalves.h"

namespace sharksim {
namespace {

// 8-point Gauss-Legendre on [-1, 1]: exact for polynomials of degree 15; |P'(u)| of a cubic is
// the square root of a quartic, smooth unless the segment nearly stops.
constexpr std::array<double, 8> kNodes{
    -0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
    0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
constexpr std::array<double, 8> kWeights{0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                                         0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                                         0.2223810344533745, 0.1012285362903763};
// 4-point Gauss-Legendre: only to estimate the 8-point rule's error on a panel.
constexpr std::array<double, 4> kNodes4{-0.8611363115940526, -0.3399810435848563,
                                        0.3399810435848563, 0.8611363115940526};
constexpr std::array<double, 4> kWeights4{0.3478548451374538, 0.6521451548625461,
                                          0.6521451548625461, 0.3478548451374538};
constexpr int kMaxLevel = 12;

// A metric that changes by under 1e-6 across a segment changes its length by under 1e-6: it is
// taken as constant there (every segment under 600 m within 1,000 km of the centre).
bool nearlyEqual(const SegmentMetric& a, const SegmentMetric& b) {
  return std::fabs(a[0] - b[0]) < 1e-6f && std::fabs(a[1] - b[1]) < 1e-6f &&
         std::fabs(a[2] - b[2]) < 1e-6f;
}

// |P'(u)| of one segment. P' is a quadratic in u, c0 + u (c1 + u c2), expanded once: the
// quadrature evaluates it tens of times per solve, and the expanded form is 9 multiply-adds.
// With metrics (ArcLengthTable.h) the horizontal part of P' is measured in the metric, which
// varies along the segment as the quadratic through its values at u = 0, 1/2 and 1. On a short
// segment it is nearly constant and taken so; on a long one |P'|^2 is a polynomial of degree 6 in
// u, expanded once.
struct SegmentSpeed {
  enum class Metric { Plane, Constant, Varying };
  glm::dvec3 c0, c1, c2;
  Metric metric = Metric::Plane;
  double xx = 1.0, xy = 0.0, yy = 1.0;  // Constant
  std::array<double, 7> q{};            // Varying: |P'(u)|^2 = q0 + q1 u + ... + q6 u^6
  explicit SegmentSpeed(const HermiteSegment& h, const SegmentMetric* m = nullptr)
      : c0(h.t0),
        c1(6.0 * (h.p1 - h.p0) - 4.0 * h.t0 - 2.0 * h.t1),
        c2(-6.0 * (h.p1 - h.p0) + 3.0 * h.t0 + 3.0 * h.t1) {
    if (!m) return;
    if (nearlyEqual(m[0], m[1]) && nearlyEqual(m[1], m[2])) {
      metric = Metric::Constant;
      xx = m[1][0], xy = m[1][1], yy = m[1][2];
    } else {
      expandWithMetric(m);
    }
  }
  double operator()(double u) const {
    if (metric == Metric::Varying) {
      double v = q[6];
      for (int k = 5; k >= 0; --k) v = v * u + q[k];
      return std::sqrt(std::max(0.0, v));
    }
    const glm::dvec3 d = c0 + u * (c1 + u * c2);
    if (metric == Metric::Constant) {
      return std::sqrt(xx * d.x * d.x + 2.0 * xy * d.x * d.y + yy * d.y * d.y + d.z * d.z);
    }
    return std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  }

 private:
  void expandWithMetric(const SegmentMetric* m) {
    metric = Metric::Varying;
    const std::array<glm::dvec3, 3> c{c0, c1, c2};
    // Products of P' components: quartics, coefficient a + b from c_a and c_b.
    std::array<double, 5> pxx{}, pxy{}, pyy{}, pzz{};
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b) {
        pxx[a + b] += c[a].x * c[b].x;
        pxy[a + b] += c[a].x * c[b].y;
        pyy[a + b] += c[a].y * c[b].y;
        pzz[a + b] += c[a].z * c[b].z;
      }
    }
    // The metric's components as quadratics: Lagrange through m[0] (u = 0), m[1] (1/2), m[2] (1).
    std::array<std::array<double, 3>, 3> g{};  // g[component][power]
    for (int k = 0; k < 3; ++k) {
      const double a = m[0][k], b = m[1][k], e = m[2][k];
      g[k] = {a, -3.0 * a + 4.0 * b - e, 2.0 * a - 4.0 * b + 2.0 * e};
    }
    for (int i = 0; i < 5; ++i) {
      q[i] += pzz[i];
      for (int j = 0; j < 3; ++j) {
        q[i + j] += g[0][j] * pxx[i] + 2.0 * g[1][j] * pxy[i] + g[2][j] * pyy[i];
      }
    }
  }
};

double panel(const SegmentSpeed& s, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int k = 0; k < 8; ++k) sum += kWeights[k] * s(mid + half * kNodes[k]);
  return sum * half;
}

// 4-point Gauss-Legendre over a short stretch [a, b] of one segment.
double shortLength(const SegmentSpeed& s, double a, double b) {
  const double half = 0.5 * (b - a), mid = 0.5 * (a + b);
  double sum = 0.0;
  for (int k = 0; k < 4; ++k) sum += kWeights4[k] * s(mid + half * kNodes4[k]);
  return sum * half;
}

// |8-point - 4-point| over [a, b]: an upper bound, by orders of magnitude, on the 8-point error.
double panelErrorEstimate(const SegmentSpeed& s, double a, double b, double gl8) {
  return std::fabs(shortLength(s, a, b) - gl8);
}

double lengthWithPanels(const SegmentSpeed& s, int level, double u) {
  const int panels = 1 << level;
  const double width = 1.0 / panels;
  double total = 0.0;
  for (int p = 0; p < panels; ++p) {
    const double a = p * width;
    if (a >= u) break;
    total += panel(s, a, std::min(a + width, u));
  }
  return total;
}

// Length of one segment, and the panel level it needed: the fewest 2^k panels whose 8-point rule
// agrees with the 4-point one to 0.1 mm (or 1e-9 of a long gap segment); the 4-point rule is the
// far worse of the two, so the 8-point length is good to micrometres, far inside the
// 1 mm the path needs; ordinary segments take one panel, 12 evaluations of |P'|.
double measureSegment(const SegmentSpeed& s, std::uint8_t& level_out) {
  {
    int level = 0;
    double length = 0.0;
    for (;; ++level) {
      const int panels = 1 << level;
      const double width = 1.0 / panels;
      double error = 0.0;
      length = 0.0;
      for (int p = 0; p < panels; ++p) {
        const double gl8 = panel(s, p * width, (p + 1) * width);
        length += gl8;
        error += panelErrorEstimate(s, p * width, (p + 1) * width, gl8);
      }
      if (level == kMaxLevel || error <= std::max(1e-4, 1e-9 * length)) break;
    }
    level_out = static_cast<std::uint8_t>(level);
    return length;
  }
}

}  // namespace

ArcLengthTable::ArcLengthTable(const SpaceCurve& curve)
    : ArcLengthTable(curve, BigVector<SegmentMetric>()) {}

ArcLengthTable::ArcLengthTable(const SpaceCurve& curve, BigVector<SegmentMetric> metrics)
    : metrics_(std::move(metrics)) {
  const std::size_t segments = curve.segmentCount();
  if (!metrics_.empty() && metrics_.size() != 2 * segments + 1) metrics_.clear();
  cumulative_m_.assign(curve.knotCount() == 0 ? 0 : curve.knotCount(), 0.0);
  levels_.assign(segments, 0);
  // Segment lengths are independent: two threads on long tracks, then one prefix sum.
  auto measureRange = [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      cumulative_m_[i + 1] =
          measureSegment(SegmentSpeed(curve.segment(i), metricOf(i)), levels_[i]);
    }
  };
  forRangeInTwoHalves(segments, 100000, measureRange);
  for (std::size_t i = 1; i < cumulative_m_.size(); ++i) cumulative_m_[i] += cumulative_m_[i - 1];
}

std::size_t ArcLengthTable::segmentAt(double s_m) const {
  if (cumulative_m_.size() < 2) return 0;
  const auto it = std::upper_bound(cumulative_m_.begin(), cumulative_m_.end(), s_m);
  const std::size_t index =
      it == cumulative_m_.begin() ? 0 : static_cast<std::size_t>(it - cumulative_m_.begin()) - 1;
  return std::min(index, cumulative_m_.size() - 2);
}

std::size_t ArcLengthTable::segmentAt(double s_m, std::size_t hint) const {
  if (cumulative_m_.size() < 2) return 0;
  const std::size_t last = cumulative_m_.size() - 2;
  std::size_t s = std::min(hint, last);
  for (int walk = 0; walk < 8; ++walk) {
    if (s > 0 && s_m < cumulative_m_[s]) {
      --s;
    } else if (s < last && s_m >= cumulative_m_[s + 1]) {
      ++s;
    } else {
      return s;
    }
  }
  return segmentAt(s_m);
}

double ArcLengthTable::lengthTo_m(const SpaceCurve& curve, std::size_t segment, double u) const {
  return lengthWithPanels(SegmentSpeed(curve.segment(segment), metricOf(segment)), levels_[segment],
                          std::clamp(u, 0.0, 1.0));
}

double ArcLengthTable::parameterAt(const SpaceCurve& curve, std::size_t segment,
                                   double s_in_segment_m) const {
  if (!(segmentLength_m(segment) > 0.0)) return std::clamp(s_in_segment_m, 0.0, 1.0);
  return parameterAt(curve.segment(segment), segment, s_in_segment_m);
}

double ArcLengthTable::parameterAt(const HermiteSegment& hermite, std::size_t segment,
                                   double s_in_segment_m) const {
  const double length = segmentLength_m(segment);
  if (!(length > 0.0)) return std::clamp(s_in_segment_m, 0.0, 1.0);  // zero-length: any u
  const double target = std::clamp(s_in_segment_m, 0.0, length);
  const SegmentSpeed s(hermite, metricOf(segment));
  const double tolerance = 1e-7 * std::max(1.0, length);  // 0.1 um on metre segments
  // Newton on L(u) - target. L is integrated once, at the first guess; every later step adds
  // the 4-point integral over the short step just taken (exact to far below the tolerance for
  // steps of a few percent of the segment), so a solve costs about 20 evaluations of |P'|.
  // The bisection bracket guards the steps where |P'| nearly vanishes (a resting knot).
  double lo = 0.0, hi = 1.0, u = target / length;
  double reached = lengthWithPanels(s, levels_[segment], u);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double f = reached - target;
    if (std::fabs(f) <= tolerance) break;
    if (f > 0) {
      hi = u;
    } else {
      lo = u;
    }
    if (hi - lo < 1e-15) break;
    const double speed = s(u);
    double next = speed > 0.0 ? u - f / speed : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::fabs(next - u) < 0.05) {
      reached += next > u ? shortLength(s, u, next) : -shortLength(s, next, u);
    } else {
      reached = lengthWithPanels(s, levels_[segment], next);  // a bisection jump: start afresh
    }
    u = next;
  }
  return u;
}

std::size_t ArcLengthTable::memoryBytes() const {
  return cumulative_m_.capacity() * sizeof(double) + levels_.capacity() +
         metrics_.capacity() * sizeof(SegmentMetric);
}

}  // namespace sharksim
