#include "core/track/SpeedFilter.h"

#include <cmath>
#include <cstdint>
#include <array>
#include <queue>

namespace sharksim::detail {
namespace {

constexpr std::int64_t kNone = -1;

class Filter {
 public:
  Filter(const std::vector<Fix>& fixes, const std::vector<std::size_t>& candidates,
         const FixMetric& metric)
      : fixes_(fixes), c_(candidates), metric_(metric) {
    const auto n = static_cast<std::int64_t>(c_.size());
    prev_.resize(n);
    next_.resize(n);
    d1_.assign(n, 0.0);
    d2_.assign(n, 0.0);
    version_.assign(n, 0);
    for (std::int64_t i = 0; i < n; ++i) {
      prev_[i] = i - 1;
      next_[i] = i + 1 < n ? i + 1 : kNone;
    }
    for (std::int64_t i = 0; i < n; ++i) refreshDistances(i);
  }

  std::vector<bool> run(double vmax_m_s) {
    const auto n = static_cast<std::int64_t>(c_.size());
    std::vector<bool> removed(n, false);
    if (n < 3 || !(vmax_m_s < INFINITY)) return removed;
    std::vector<Entry> initial;
    initial.reserve(n);
    for (std::int64_t i = 0; i < n; ++i) initial.push_back({rms(i), i, 0});
    std::priority_queue<Entry> heap(std::less<Entry>(), std::move(initial));
    std::int64_t remaining = n;
    while (!heap.empty() && remaining > 2) {
      const Entry top = heap.top();
      heap.pop();
      if (removed[top.index] || top.version != version_[top.index]) continue;  // stale
      if (!(top.rms > vmax_m_s)) break;
      removed[top.index] = true;
      --remaining;
      for (std::int64_t j : unlink(top.index)) {
        if (j == kNone) continue;
        ++version_[j];
        heap.push({rms(j), j, version_[j]});
      }
    }
    return removed;
  }

 private:
  struct Entry {
    double rms;
    std::int64_t index;
    std::uint32_t version;
    bool operator<(const Entry& o) const {
      // Highest RMS first; on ties the earlier fix, so the result does not depend on heap order.
      return rms < o.rms || (rms == o.rms && index > o.index);
    }
  };

  double speed(std::int64_t a, std::int64_t b, double d) const {
    const double dt = std::fabs(fixes_[c_[b]].time_s - fixes_[c_[a]].time_s);
    return d / dt;
  }

  // Cached distances to the next and second next remaining fix.
  void refreshDistances(std::int64_t i) {
    const std::int64_t n1 = next_[i];
    d1_[i] = n1 == kNone ? 0.0 : metric_.distance_m(fixes_[c_[i]], fixes_[c_[n1]]);
    const std::int64_t n2 = n1 == kNone ? kNone : next_[n1];
    d2_[i] = n2 == kNone ? 0.0 : metric_.distance_m(fixes_[c_[i]], fixes_[c_[n2]]);
  }

  double rms(std::int64_t i) const {
    double sum = 0.0;
    int count = 0;
    auto add = [&](double v) {
      sum += v * v;
      ++count;
    };
    const std::int64_t p1 = prev_[i];
    const std::int64_t p2 = p1 == kNone ? kNone : prev_[p1];
    const std::int64_t n1 = next_[i];
    const std::int64_t n2 = n1 == kNone ? kNone : next_[n1];
    if (p1 != kNone) add(speed(p1, i, d1_[p1]));
    if (p2 != kNone) add(speed(p2, i, d2_[p2]));
    if (n1 != kNone) add(speed(i, n1, d1_[i]));
    if (n2 != kNone) add(speed(i, n2, d2_[i]));
    return count == 0 ? 0.0 : std::sqrt(sum / count);
  }

  // Removes r from the list; returns the fixes whose RMS changed (kNone where there is none).
  std::array<std::int64_t, 4> unlink(std::int64_t r) {
    const std::int64_t p = prev_[r], n = next_[r];
    if (p != kNone) next_[p] = n;
    if (n != kNone) prev_[n] = p;
    // Only the two fixes before r have cached distances that pointed at or past r.
    if (p != kNone) {
      refreshDistances(p);
      if (prev_[p] != kNone) refreshDistances(prev_[p]);
    }
    return {p == kNone ? kNone : prev_[p], p, n, n == kNone ? kNone : next_[n]};
  }

  const std::vector<Fix>& fixes_;
  const std::vector<std::size_t>& c_;
  const FixMetric& metric_;
  std::vector<std::int64_t> prev_, next_;
  std::vector<double> d1_, d2_;
  std::vector<std::uint32_t> version_;
};

}  // namespace

std::vector<bool> mcConnellSpeedFilter(const std::vector<Fix>& fixes,
                                       const std::vector<std::size_t>& candidates, double vmax_m_s,
                                       const FixMetric& metric) {
  Filter filter(fixes, candidates, metric);
  return filter.run(vmax_m_s);
}

}  // namespace sharksim::detail
