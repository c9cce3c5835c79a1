#include "core/sim/KinematicsSeries.h"

#include <algorithm>
#include <cmath>

namespace sharksim {
namespace {

// Below a millisecond the end of an illegal stretch means nothing on a plot or in a report.
constexpr double kEdgeTolerance_s = 1e-3;

// The change from legal to illegal (or back) lies in (legal_t, illegal_t] (or the mirror); this
// narrows it to the tolerance and returns the illegal side, so the interval holds only illegal
// times as far as the bisection can tell.
double refineEdge(const Simulation& simulation, double legal_t_s, double illegal_t_s) {
  for (int i = 0; i < 60 && std::fabs(illegal_t_s - legal_t_s) > kEdgeTolerance_s; ++i) {
    const double mid_t_s = 0.5 * (legal_t_s + illegal_t_s);
    if (simulation.stateAt(mid_t_s).illegal) {
      illegal_t_s = mid_t_s;
    } else {
      legal_t_s = mid_t_s;
    }
  }
  return illegal_t_s;
}

void appendFinite(const std::vector<double>& times, const std::vector<double>& values,
                  std::size_t i, DecimatedSeries& out) {
  if (!std::isfinite(values[i])) return;
  out.t_s.push_back(times[i]);
  out.values.push_back(values[i]);
}

}  // namespace

double kinematicsGridStep_s(double duration_s, std::size_t max_samples, double min_step_s) {
  if (!(duration_s > 0.0) || max_samples < 2) return min_step_s;
  return std::max(min_step_s, duration_s / static_cast<double>(max_samples - 1));
}

KinematicsSeries computeKinematicsSeries(const Simulation& simulation, const QcTable& table,
                                         std::size_t max_samples) {
  KinematicsSeries series;
  series.start_s = simulation.startTime_s();
  series.end_s = simulation.endTime_s();
  series.vmax_m_s = simulation.analysisOptions().vmax_m_s;
  const double duration_s = series.end_s - series.start_s;
  series.step_s = kinematicsGridStep_s(duration_s, max_samples);

  for (std::size_t row = 0; row < table.size(); ++row) {
    if (!table.used[row] || !std::isfinite(table.speed_m_s[row])) continue;
    series.fix_t_s.push_back(table.t_s(row));
    series.fix_speed_m_s.push_back(table.speed_m_s[row]);
  }

  const auto steps = duration_s > 0.0
                         ? static_cast<std::size_t>(std::ceil(duration_s / series.step_s - 1e-9))
                         : std::size_t{0};
  series.grid_t_s.reserve(steps + 1);
  series.path_speed_m_s.reserve(steps + 1);
  series.tail_beat_hz.reserve(steps + 1);

  // One cursor carried along the grid: consecutive times make each state O(1) (PathAnalysis.h).
  TimeCurve::Cursor cursor;
  bool previous_illegal = false;
  double open_t_s = 0.0;
  for (std::size_t i = 0; i <= steps; ++i) {
    const double t_s =
        i == steps ? series.end_s : series.start_s + static_cast<double>(i) * series.step_s;
    const PathState state =
        analysePath(simulation.path(), t_s, simulation.analysisOptions(), &cursor);
    if (i > 0 && state.illegal != previous_illegal) {
      const double previous_t_s = series.grid_t_s.back();
      if (state.illegal) {
        open_t_s = refineEdge(simulation, previous_t_s, t_s);
      } else {
        series.illegal.push_back({open_t_s, refineEdge(simulation, t_s, previous_t_s)});
      }
    } else if (i == 0 && state.illegal) {
      open_t_s = t_s;
    }
    previous_illegal = state.illegal;
    series.grid_t_s.push_back(t_s);
    series.path_speed_m_s.push_back(state.speed_m_s);
    series.tail_beat_hz.push_back(simulation.phases().frequency_hz(t_s));
  }
  if (previous_illegal) series.illegal.push_back({open_t_s, series.grid_t_s.back()});
  series.illegal = mergeIntervals(std::move(series.illegal));
  return series;
}

std::vector<TimeInterval> mergeIntervals(std::vector<TimeInterval> intervals, double max_gap_s) {
  std::sort(intervals.begin(), intervals.end(),
            [](const TimeInterval& a, const TimeInterval& b) { return a.t0_s < b.t0_s; });
  std::vector<TimeInterval> merged;
  for (const TimeInterval& interval : intervals) {
    if (!merged.empty() && interval.t0_s - merged.back().t1_s <= max_gap_s) {
      merged.back().t1_s = std::max(merged.back().t1_s, interval.t1_s);
    } else {
      merged.push_back(interval);
    }
  }
  return merged;
}

DecimatedSeries decimateMinMax(const std::vector<double>& times, const std::vector<double>& values,
                               double t_from, double t_to, std::size_t buckets) {
  DecimatedSeries out;
  const std::size_t n = std::min(times.size(), values.size());
  const auto begin = times.begin();
  const auto end = begin + static_cast<std::ptrdiff_t>(n);
  const auto lo = static_cast<std::size_t>(std::lower_bound(begin, end, t_from) - begin);
  const auto hi = static_cast<std::size_t>(std::upper_bound(begin, end, t_to) - begin);
  if (lo > 0) appendFinite(times, values, lo - 1, out);

  const std::size_t count = hi > lo ? hi - lo : 0;
  if (buckets == 0 || !(t_to > t_from) || count <= 2 * buckets) {
    for (std::size_t i = lo; i < hi; ++i) appendFinite(times, values, i, out);
  } else {
    const double bucket_s = (t_to - t_from) / static_cast<double>(buckets);
    std::size_t bucket = buckets;  // none yet
    std::size_t min_i = 0, max_i = 0;
    const auto flush = [&] {
      if (bucket == buckets) return;
      appendFinite(times, values, std::min(min_i, max_i), out);
      if (min_i != max_i) appendFinite(times, values, std::max(min_i, max_i), out);
    };
    for (std::size_t i = lo; i < hi; ++i) {
      if (!std::isfinite(values[i])) continue;
      const auto b =
          std::min(buckets - 1, static_cast<std::size_t>((times[i] - t_from) / bucket_s));
      if (b != bucket) {
        flush();
        bucket = b;
        min_i = max_i = i;
      } else if (values[i] < values[min_i]) {
        min_i = i;
      } else if (values[i] > values[max_i]) {
        max_i = i;
      }
    }
    flush();
  }
  if (hi < n) appendFinite(times, values, hi, out);
  return out;
}

}  // namespace sharksim
