#include "core/track/QualityControl.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "core/track/FixMetric.h"
#include "core/track/QcFlags.h"
#include "core/track/RPackageSpeedFilters.h"
#include "core/track/SpeedFilter.h"
#include "core/track/SpikeFilter.h"
#include "core/util/ParallelHalves.h"

namespace sharksim {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Below this many fixes a second thread's start costs more than it saves.
constexpr std::size_t kConcurrentMinFixes = 100000;

double elapsedMs(Clock::time_point since) {
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

// Median of `values`; reorders them.
double median(BigVector<double>& values) {
  if (values.empty()) return 0.0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + mid, values.end());
  const double upper = values[mid];
  if (values.size() % 2 == 1) return upper;
  return (*std::max_element(values.begin(), values.begin() + mid) + upper) / 2.0;
}

// Beyond these a value parses but cannot be a fix: 1e12 s is 31,700 years either side of 1970
// (date-times stop at year 9999, 2.5e11 s), 1e8 m is 2.5 times round the Earth (UTM northings
// reach 1e7). Larger values made spans overflow and integrals run for ever (issue 14).
constexpr double kMaxAbsTime_s = 1e12;
constexpr double kMaxAbsLocal_m = 1e8;

bool within(double v, double limit) {
  return std::fabs(v) <= limit;
}  // false for NaN

bool isValid(const Fix& f, CoordinateKind kind) {
  if (!within(f.time_s, kMaxAbsTime_s) || !within(f.z_m, kMaxAbsLocal_m)) return false;
  if (kind == CoordinateKind::Geographic) return isValidLonLat(f.lon_deg, f.lat_deg);
  return within(f.x_m, kMaxAbsLocal_m) && within(f.y_m, kMaxAbsLocal_m);
}

bool samePosition(const Fix& a, const Fix& b, CoordinateKind kind) {
  if (kind == CoordinateKind::Geographic) {
    return a.lon_deg == b.lon_deg && a.lat_deg == b.lat_deg && a.z_m == b.z_m;
  }
  return a.x_m == b.x_m && a.y_m == b.y_m && a.z_m == b.z_m;
}

// Same-time fixes: the first in file order is kept (as Movebank keeps the first of its
// duplicates); the others are exact_duplicate or duplicate_time and never used.
void flagDuplicates(FixVector& fixes, const BigVector<char>& valid, CoordinateKind kind) {
  std::size_t kept = std::numeric_limits<std::size_t>::max();
  for (std::size_t i = 0; i < fixes.size(); ++i) {
    if (!valid[i]) continue;
    Fix& f = fixes[i];
    if (kept != std::numeric_limits<std::size_t>::max() && f.time_s == fixes[kept].time_s) {
      f.flags |= samePosition(f, fixes[kept], kind) ? kExactDuplicate : kDuplicateTime;
    } else {
      kept = i;
    }
  }
}

// The receiver of each fix after the sort, from the track's file-order stations: an
// individual's rows have increasing line numbers, so its file-order rows are sorted.
BigVector<std::uint32_t> stationsInTimeOrder(const FixVector& sorted,
                                             const BigVector<std::uint32_t>& file_rows,
                                             const BigVector<std::uint32_t>& file_stations) {
  BigVector<std::uint32_t> out(sorted.size());
  for (std::size_t i = 0; i < sorted.size(); ++i) {
    const auto it = std::lower_bound(file_rows.begin(), file_rows.end(), sorted[i].row);
    out[i] = file_stations[static_cast<std::size_t>(it - file_rows.begin())];
  }
  return out;
}

// Pincock's (2012) short-interval rule as glatos::false_detections applies it: a detection
// passes when another detection of the tag on the same receiver lies within the window before
// or after it (same-time repeats count); a receiver's only detection never passes.
void flagIsolatedDetections(FixVector& fixes, const BigVector<char>& valid,
                            const BigVector<std::uint32_t>& station, std::size_t stations,
                            double window_s) {
  const std::size_t n = fixes.size();
  std::vector<double> last(stations, kNaN);
  BigVector<double> lag(n, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i) {  // time order: the lag to the previous on the receiver
    if (!valid[i]) continue;
    double& previous = last[station[i]];
    if (!std::isnan(previous)) lag[i] = fixes[i].time_s - previous;
    previous = fixes[i].time_s;
  }
  std::fill(last.begin(), last.end(), kNaN);
  for (std::size_t i = n; i-- > 0;) {  // and to the next
    if (!valid[i]) continue;
    double& next = last[station[i]];
    if (!std::isnan(next)) lag[i] = std::min(lag[i], next - fixes[i].time_s);
    next = fixes[i].time_s;
    if (!(lag[i] <= window_s)) fixes[i].flags |= kIsolatedDetection;
  }
}

}  // namespace

QcTable runQualityControl(const TrackFile& file, std::size_t individual_index,
                          const QcOptions& options, const GeoOptions& geo, StageTimings* timings) {
  if (individual_index >= file.individuals.size()) {
    throw std::out_of_range("no individual with index " + std::to_string(individual_index));
  }
  QcTable table = runQualityControl(file.individuals[individual_index], file.coordinates,
                                    file.time_kind, options, geo, timings);
  table.time_decimals = file.time_decimals;
  return table;
}

QcTable runQualityControl(Track track, CoordinateKind kind, TimeKind time_kind,
                          const QcOptions& options, const GeoOptions& geo, StageTimings* timings) {
  QcTable table;
  table.individual = std::move(track.individual);
  table.coordinates = kind;
  table.time_kind = time_kind;
  table.options = options;

  auto qc_start = Clock::now();
  FixVector& fixes = table.fixes;
  fixes = std::move(track.fixes);
  const std::size_t n = fixes.size();
  BigVector<std::uint32_t> file_rows;
  if (track.hasStations()) {
    if (track.station_of_fix.size() != n) {
      throw std::invalid_argument("runQualityControl: a station for every fix expected");
    }
    file_rows.reserve(n);
    for (const Fix& f : fixes) file_rows.push_back(f.row);
    table.station_names = std::move(track.station_names);
  }
  for (std::size_t i = 1; i < n; ++i) {
    if (fixes[i].time_s < fixes[i - 1].time_s) fixes[i].flags |= kTimeReversal;
  }
  // Rows of one individual have increasing line numbers, so sorting by (time, row) is the stable
  // sort by time, without stable_sort's buffer.
  auto by_time = [](const Fix& a, const Fix& b) {
    return a.time_s < b.time_s || (a.time_s == b.time_s && a.row < b.row);
  };
  if (!std::is_sorted(fixes.begin(), fixes.end(), by_time)) {
    std::sort(fixes.begin(), fixes.end(), by_time);
  }
  if (!file_rows.empty()) {
    table.station_of_fix = stationsInTimeOrder(fixes, file_rows, track.station_of_fix);
  }
  BigVector<char> valid(n);
  for (std::size_t i = 0; i < n; ++i) {
    valid[i] = isValid(fixes[i], kind);
    if (!valid[i]) fixes[i].flags |= kInvalid;
  }
  double qc_ms = elapsedMs(qc_start);

  const auto geo_start = Clock::now();
  if (kind == CoordinateKind::Geographic) table.geo_frame = geoReference(fixes, geo);
  const double georef_ms = elapsedMs(geo_start);

  qc_start = Clock::now();
  flagDuplicates(fixes, valid, kind);
  if (table.hasStations() && options.false_detection_window_s) {
    flagIsolatedDetections(fixes, valid, table.station_of_fix, table.station_names.size(),
                           *options.false_detection_window_s);
  }
  const detail::FixMetric metric(kind);

  BigVector<std::size_t> candidates;
  candidates.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (valid[i] && (fixes[i].flags & kExcludingFlags) == 0) candidates.push_back(i);
  }
  BigVector<double> scratch;  // intervals, then step lengths
  double median_interval_s = 0.0;
  const auto take_median_interval = [&] {
    scratch.reserve(candidates.size());
    for (std::size_t k = 1; k < candidates.size(); ++k) {
      scratch.push_back(fixes[candidates[k]].time_s - fixes[candidates[k - 1]].time_s);
    }
    median_interval_s = median(scratch);
  };

  const bool geographic = kind == CoordinateKind::Geographic;
  const double tolerance_m = 2.0 * options.detection_range_m;
  std::vector<bool> too_fast;
  const auto filter_speeds = [&] {
    switch (options.speed_filter) {
      case SpeedFilterKind::Vmask:
        too_fast =
            detail::vmaskSpeedFilter(fixes, candidates, options.vmax_m_s, geographic, tolerance_m);
        break;
      case SpeedFilterKind::Trip:
        too_fast =
            detail::tripSpeedFilter(fixes, candidates, options.vmax_m_s, geographic, tolerance_m);
        break;
      case SpeedFilterKind::McConnell:
        too_fast =
            detail::mcConnellSpeedFilter(fixes, candidates, options.vmax_m_s, metric, tolerance_m);
        break;
    }
  };
  // Both only read the fixes: the median's selection (10-15 ms at a million fixes) runs beside
  // the speed filter (about 28 ms) rather than before it.
  if (candidates.size() >= kConcurrentMinFixes) {
    runConcurrently(filter_speeds, take_median_interval);
  } else {
    take_median_interval();
    filter_speeds();
  }
  BigVector<std::size_t>& kept = candidates;  // filtered in place: the candidates are done
  std::size_t kept_count = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (too_fast[k]) {
      fixes[candidates[k]].flags |= kSpeed;
    } else {
      kept[kept_count++] = candidates[k];
    }
  }
  kept.resize(kept_count);
  BigVector<double> steps;  // kept[k] -> kept[k + 1]
  steps.reserve(kept.size());
  for (std::size_t k = 1; k < kept.size(); ++k) {
    steps.push_back(metric.distance_m(fixes[kept[k - 1]], fixes[kept[k]]));
  }
  scratch.assign(steps.begin(), steps.end());
  const double median_step_m = median(scratch);
  if (options.spike.enabled) {
    detail::SpikeLimits limits;
    limits.angle1_deg = options.spike.angle1_deg;
    limits.angle2_deg = options.spike.angle2_deg;
    limits.distance1_m =
        options.spike.distance1_m.value_or(options.spike.distance1_steps * median_step_m);
    limits.distance2_m =
        options.spike.distance2_m.value_or(options.spike.distance2_steps * median_step_m);
    limits.min_speed_m_s = options.spike.min_speed_m_s;
    const std::vector<bool> spikes = detail::spikeFilter(fixes, kept, steps, limits, metric);
    for (std::size_t k = 0; k < kept.size(); ++k) {
      if (spikes[k]) fixes[kept[k]].flags |= kSpike;
    }
  }

  const double gap_threshold_s =
      options.gap_threshold_s.value_or(options.gap_factor * median_interval_s);
  QcSummary& s = table.summary;
  s.fixes = n;
  // The span of the valid fixes: an invalid time of -1e308 must not become every t_s's origin.
  std::size_t first_valid = 0, last_valid = n;
  while (first_valid < n && !valid[first_valid]) ++first_valid;
  while (last_valid > first_valid && !valid[last_valid - 1]) --last_valid;
  const bool any_valid = first_valid < last_valid;
  s.start_time_s = n ? fixes[any_valid ? first_valid : 0].time_s : 0.0;
  s.end_time_s = n ? fixes[any_valid ? last_valid - 1 : n - 1].time_s : 0.0;
  s.duration_s = s.end_time_s - s.start_time_s;
  s.median_interval_s = median_interval_s;
  s.median_step_m = median_step_m;
  s.gap_threshold_s = gap_threshold_s;
  table.speed_m_s.assign(n, kNaN);
  table.overrides.assign(n, UseOverride::Automatic);
  table.used.assign(n, 0);
  const Fix* previous_used = nullptr;
  const Fix* previous_valid = nullptr;
  std::array<std::size_t, kQcFlagCount> counts{};
  for (std::size_t i = 0; i < n; ++i) {
    Fix& f = fixes[i];
    const bool used = (f.flags & kExcludingFlags) == 0;
    if (used && previous_used && gap_threshold_s > 0.0 &&
        f.time_s - previous_used->time_s > gap_threshold_s) {
      f.flags |= kGapBefore;
    }
    double step_m = 0.0;
    if (valid[i] && previous_used) {
      step_m = metric.distance_m(*previous_used, f);
      const double dt = f.time_s - previous_used->time_s;
      if (dt > 0.0) table.speed_m_s[i] = step_m / dt;
      if (used) s.path_length_m += step_m;
    }
    if (valid[i]) {
      if (previous_valid) {  // usually the previous used fix too: its step is already known
        s.raw_length_m +=
            previous_valid == previous_used ? step_m : metric.distance_m(*previous_valid, f);
      }
      previous_valid = &f;
    }
    if (used) {
      previous_used = &f;
      ++s.used;
    }
    table.used[i] = used;
    // The set bits only (most fixes have none); a bit past the known flags is not counted.
    constexpr std::uint32_t kKnownFlags = (1u << kQcFlagCount) - 1u;
    for (auto bits = f.flags & kKnownFlags; bits != 0; bits &= bits - 1)
      ++counts[static_cast<std::size_t>(__builtin_ctz(bits))];
    s.flagged += f.flags != 0;
    if ((f.flags & kInvalid) == 0) {
      ++s.valid;
      s.valid_too_fast += (f.flags & kSpeed) != 0;
    }
  }
  for (int b = 0; b < kQcFlagCount; ++b) {
    s.flag_counts[std::string(qcFlagName(static_cast<QcFlag>(1u << b)))] = counts[b];
  }
  qc_ms += elapsedMs(qc_start);
  if (timings) {
    timings->georef_ms = georef_ms;
    timings->qc_ms = qc_ms;
  }
  return table;
}

}  // namespace sharksim
