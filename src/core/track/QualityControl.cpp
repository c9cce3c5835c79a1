#include "core/track/QualityControl.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/track/FixMetric.h"
#include "core/track/QcFlags.h"
#include "core/track/SpeedFilter.h"
#include "core/track/SpikeFilter.h"

namespace sharksim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double elapsedMs(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double median(std::vector<double> values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return (*std::max_element(values.begin(), values.begin() + mid) + upper) / 2.0;
}

bool isValid(const Fix& f, CoordinateKind kind) {
  if (!std::isfinite(f.time_s) || !std::isfinite(f.z_m)) return false;
  if (kind == CoordinateKind::Geographic) return isValidLonLat(f.lon_deg, f.lat_deg);
  return std::isfinite(f.x_m) && std::isfinite(f.y_m);
}

bool samePosition(const Fix& a, const Fix& b, CoordinateKind kind) {
  if (kind == CoordinateKind::Geographic) {
    return a.lon_deg == b.lon_deg && a.lat_deg == b.lat_deg && a.z_m == b.z_m;
  }
  return a.x_m == b.x_m && a.y_m == b.y_m && a.z_m == b.z_m;
}

// Same-time fixes: the first in file order is kept (as Movebank keeps the first of its
// duplicates); the others are exact_duplicate or duplicate_time and never used.
void flagDuplicates(std::vector<Fix>& fixes, const std::vector<char>& valid, CoordinateKind kind) {
  std::size_t kept = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    if (!valid[i]) continue;
    if (kept != std::numeric_limits<std::size_t>::max() && fixes[i].time_s == fixes[kept].time_s) {
      fixes[i].flags |= samePosition(fixes[i], fixes[kept], kind) ? kExactDuplicate : kDuplicateTime;
    } else {
      kept = i;
    }
  }
}

}  // namespace

QcTable runQualityControl(const TrackFile& file, std::size_t individual_index,
                          const QcOptions& options, const GeoOptions& geo, StageTimings* timings) {
  if (individual_index >= file.individuals.size()) {
    throw std::out_of_range("no individual with index " + std::to_string(individual_index));
  }
  const Track& track = file.individuals[individual_index];
  const CoordinateKind kind = file.coordinates;
  QcTable table;
  table.individual = track.individual;
  table.coordinates = kind;
  table.time_kind = file.time_kind;
  table.options = options;

  auto qc_start = Clock::now();
  const std::size_t n = track.fixes.size();
  std::vector<Fix> fixes = track.fixes;
  for (std::size_t i = 1; i < n; ++i) {
    if (fixes[i].time_s < fixes[i - 1].time_s) fixes[i].flags |= kTimeReversal;
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  const bool sorted = std::is_sorted(fixes.begin(), fixes.end(),
                                     [](const Fix& a, const Fix& b) { return a.time_s < b.time_s; });
  if (!sorted) {
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return fixes[a].time_s < fixes[b].time_s;
    });
    std::vector<Fix> by_time(n);
    for (std::size_t i = 0; i < n; ++i) by_time[i] = fixes[order[i]];
    fixes.swap(by_time);
  }
  std::vector<char> valid(n);
  for (std::size_t i = 0; i < n; ++i) {
    valid[i] = isValid(fixes[i], kind);
    if (!valid[i]) fixes[i].flags |= kInvalid;
  }
  double qc_ms = elapsedMs(qc_start);

  const auto geo_start = Clock::now();
  if (kind == CoordinateKind::Geographic) geoReference(fixes, geo);
  const double georef_ms = elapsedMs(geo_start);

  qc_start = Clock::now();
  flagDuplicates(fixes, valid, kind);
  const detail::FixMetric metric(kind);

  std::vector<std::size_t> candidates;
  candidates.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (valid[i] && (fixes[i].flags & kExcludingFlags) == 0) candidates.push_back(i);
  }
  std::vector<double> intervals;
  intervals.reserve(candidates.size());
  for (std::size_t k = 1; k < candidates.size(); ++k) {
    intervals.push_back(fixes[candidates[k]].time_s - fixes[candidates[k - 1]].time_s);
  }
  const double median_interval_s = median(intervals);

  const std::vector<bool> too_fast =
      detail::mcConnellSpeedFilter(fixes, candidates, options.vmax_m_s, metric);
  std::vector<std::size_t> kept;
  kept.reserve(candidates.size());
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (too_fast[k]) {
      fixes[candidates[k]].flags |= kSpeed;
    } else {
      kept.push_back(candidates[k]);
    }
  }
  std::vector<double> steps;
  steps.reserve(kept.size());
  for (std::size_t k = 1; k < kept.size(); ++k) {
    steps.push_back(metric.distance_m(fixes[kept[k - 1]], fixes[kept[k]]));
  }
  const double median_step_m = median(steps);
  if (options.spike_filter) {
    detail::SpikeLimits limits;
    limits.angle1_deg = options.spike_angle1_deg;
    limits.angle2_deg = options.spike_angle2_deg;
    limits.distance1_m = options.spike_distance1_m.value_or(options.spike_distance1_steps * median_step_m);
    limits.distance2_m = options.spike_distance2_m.value_or(options.spike_distance2_steps * median_step_m);
    const std::vector<bool> spikes = detail::spikeFilter(fixes, kept, limits, metric);
    for (std::size_t k = 0; k < kept.size(); ++k) {
      if (spikes[k]) fixes[kept[k]].flags |= kSpike;
    }
  }

  const double gap_threshold_s =
      options.gap_threshold_s.value_or(options.gap_factor * median_interval_s);
  table.rows.resize(n);
  QcSummary& s = table.summary;
  s.fixes = n;
  s.start_time_s = n ? fixes.front().time_s : 0.0;
  s.end_time_s = n ? fixes.back().time_s : 0.0;
  s.duration_s = s.end_time_s - s.start_time_s;
  s.median_interval_s = median_interval_s;
  s.median_step_m = median_step_m;
  s.gap_threshold_s = gap_threshold_s;
  const Fix* previous_used = nullptr;
  const Fix* previous_valid = nullptr;
  for (std::size_t i = 0; i < n; ++i) {
    Fix& f = fixes[i];
    QcRow& row = table.rows[i];
    const bool used = (f.flags & kExcludingFlags) == 0;
    if (used && previous_used && gap_threshold_s > 0.0 &&
        f.time_s - previous_used->time_s > gap_threshold_s) {
      f.flags |= kGapBefore;
    }
    row.speed_m_s = kNaN;
    if (valid[i] && previous_used) {
      const double dt = f.time_s - previous_used->time_s;
      if (dt > 0.0) row.speed_m_s = metric.distance_m(*previous_used, f) / dt;
    }
    if (valid[i]) {
      if (previous_valid) s.raw_length_m += metric.distance_m(*previous_valid, f);
      previous_valid = &f;
    }
    if (used) {
      previous_used = &f;
      ++s.used;
    }
    row.fix = f;
    row.file_index = order[i];
    row.t_s = f.time_s - s.start_time_s;
    row.used = used;
  }
  for (QcFlag flag : allQcFlags()) s.flag_counts[std::string(qcFlagName(flag))] = 0;
  for (const QcRow& row : table.rows) {
    for (QcFlag flag : allQcFlags()) {
      if (row.fix.flags & flag) ++s.flag_counts[std::string(qcFlagName(flag))];
    }
  }
  qc_ms += elapsedMs(qc_start);
  if (timings) {
    timings->georef_ms = georef_ms;
    timings->qc_ms = qc_ms;
  }
  return table;
}

}  // namespace sharksim
