#include "core/track/QcWarnings.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/track/FixMetric.h"
#include "core/track/QcFlags.h"
#include "core/util/NiceStep.h"

namespace sharksim {

double sustainedSpeedP95_m_s(const QcTable& table, double min_interval_s) {
  std::vector<std::size_t> valid;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if ((table.fixes[i].flags & kInvalid) == 0) valid.push_back(i);
  }
  if (valid.size() < 2) return NAN;
  const double span_s = table.fixes[valid.back()].time_s - table.fixes[valid.front()].time_s;
  const double interval_s = std::min(min_interval_s, span_s / 10.0);
  if (!(interval_s > 0.0)) return NAN;
  const detail::FixMetric metric(table.coordinates);
  std::vector<double> speeds;
  std::size_t j = 0;
  for (std::size_t a = 0; a < valid.size(); ++a) {
    const Fix& from = table.fixes[valid[a]];
    j = std::max(j, a + 1);
    while (j < valid.size() && table.fixes[valid[j]].time_s - from.time_s < interval_s) ++j;
    if (j == valid.size()) break;
    const Fix& to = table.fixes[valid[j]];
    speeds.push_back(metric.distance_m(from, to) / (to.time_s - from.time_s));
  }
  if (speeds.size() < 10) return NAN;
  const auto k = static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(speeds.size())) - 1);
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(k), speeds.end());
  return speeds[k];
}

std::vector<QcWarning> qcWarnings(const QcTable& table) {
  std::vector<QcWarning> warnings;
  const std::size_t valid = table.summary.valid, too_fast = table.summary.valid_too_fast;
  if (valid == 0 || static_cast<double>(too_fast) <= kImplausibleSpeedShare * valid)
    return warnings;
  const double p95 = sustainedSpeedP95_m_s(table);
  char text[512];
  const int share = static_cast<int>(std::lround(100.0 * too_fast / valid));
  int n =
      std::snprintf(text, sizeof text,
                    "the %s preset flags %zu of %zu fixes (%d %%) as faster than its vmax of "
                    "%g m/s: it does not fit this animal or instrument.",
                    table.options.preset.c_str(), too_fast, valid, share, table.options.vmax_m_s);
  if (std::isfinite(p95) && n > 0 && n < static_cast<int>(sizeof text)) {
    // A vmax half as much again as what the track sustains over an hour, rounded up to 1-2-5.
    const double suggested = niceStep(1.5 * p95, 1.0);
    std::snprintf(
        text + n, sizeof text - static_cast<std::size_t>(n),
        " Over intervals of an hour or more it moves at up to %.3g m/s (95th "
        "percentile); try --vmax %g%s.",
        p95, suggested,
        suggested <= 30.0 && table.options.preset != "gps" ? " or --preset gps (vmax 30 m/s)" : "");
  }
  warnings.push_back({"speed_flags_implausible", text});
  return warnings;
}

}  // namespace sharksim
