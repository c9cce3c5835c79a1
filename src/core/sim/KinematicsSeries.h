// What the kinematics plots show against clock time t_s (seconds since the first fix): the
// speed between fixes, the path's speed and tail-beat frequency on a regular grid, and where the
// path is faster than vmax. Computed once per simulation; display decimation is per view.
#pragma once

#include <cstddef>
#include <vector>

#include "core/sim/Simulation.h"
#include "core/track/QcTable.h"

namespace sharksim {

struct TimeInterval {
  double t0_s = 0.0;
  double t1_s = 0.0;
};

struct KinematicsSeries {
  double start_s = 0.0;  // the path's time range
  double end_s = 0.0;
  double step_s = 0.0;  // of the regular grid
  double vmax_m_s = 0.0;
  // One point per used fix with a finite speed (from the previous used fix).
  std::vector<double> fix_t_s;
  std::vector<double> fix_speed_m_s;
  // The regular grid, from start_s to end_s (both included).
  std::vector<double> grid_t_s;
  std::vector<double> path_speed_m_s;  // PathState::speed_m_s
  std::vector<double> tail_beat_hz;    // PhaseTable::frequency_hz
  // Where PathState::illegal holds, merged, in time order.
  std::vector<TimeInterval> illegal;
};

// The grid step: no finer than min_step_s, and coarse enough that the grid has at most about
// max_samples points (a 833 h track still fits a few megabytes).
double kinematicsGridStep_s(double duration_s, std::size_t max_samples = 200000,
                            double min_step_s = 0.1);

// Samples `simulation` (built from `table`) on the grid. Illegal interval ends are refined by
// bisection between the grid samples on either side of a change, so they do not depend on the
// grid step; an excursion above vmax shorter than one step between two legal samples is missed.
KinematicsSeries computeKinematicsSeries(const Simulation& simulation, const QcTable& table,
                                         std::size_t max_samples = 200000);

// Overlapping or touching intervals (gap <= max_gap_s) become one; input in any order.
std::vector<TimeInterval> mergeIntervals(std::vector<TimeInterval> intervals,
                                         double max_gap_s = 0.0);

struct DecimatedSeries {
  std::vector<double> t_s;
  std::vector<double> values;
};

// For display: the points of (times, values) (times sorted ascending) in [t_from, t_to], cut
// into `buckets` equal time buckets, each represented by its minimum and maximum in time order,
// so a one-sample spike survives and a line through the result looks like the full series at
// one bucket per pixel column. The nearest point outside the range on either side is kept too,
// so a line reaches the plot's edges. At most 2 * buckets + 2 points; when the range holds no
// more than 2 * buckets points they are all returned. Non-finite values are skipped.
DecimatedSeries decimateMinMax(const std::vector<double>& times, const std::vector<double>& values,
                               double t_from, double t_to, std::size_t buckets);

}  // namespace sharksim
