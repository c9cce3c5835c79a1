// Kinematics series for the plots: grid step, fix speeds, illegal intervals against
// PathState::illegal, interval merging and min/max decimation by hand-computed cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "PathFixtures.h"
#include "core/sim/KinematicsSeries.h"

namespace sharksim {
namespace {

// 0.5 m/s, then 3 m/s from 20 to 30 s, then 0.5 m/s again.
const char* kFastSegmentTrack =
    "t,x,y\n0,0,0\n10,5,0\n20,10,0\n30,40,0\n40,45,0\n50,50,0\n60,55,0\n";

SimulationOptions smallMesh() {
  SimulationOptions options;
  options.mesh_vertices = 3000;
  return options;
}

bool inside(const std::vector<TimeInterval>& intervals, double t_s) {
  for (const TimeInterval& interval : intervals) {
    if (t_s >= interval.t0_s && t_s <= interval.t1_s) return true;
  }
  return false;
}

double distanceToEdge(const std::vector<TimeInterval>& intervals, double t_s) {
  double d = std::numeric_limits<double>::infinity();
  for (const TimeInterval& interval : intervals) {
    d = std::min({d, std::fabs(t_s - interval.t0_s), std::fabs(t_s - interval.t1_s)});
  }
  return d;
}

TEST(KinematicsSeries, GridStepIsATenthOfASecondUntilTheTrackIsLong) {
  EXPECT_DOUBLE_EQ(kinematicsGridStep_s(60.0), 0.1);
  EXPECT_DOUBLE_EQ(kinematicsGridStep_s(0.0), 0.1);
  const double long_s = 3.0e6;  // 833 h
  const double step_s = kinematicsGridStep_s(long_s);
  EXPECT_GT(step_s, 0.1);
  EXPECT_LE(long_s / step_s + 1.0, 200000.0 + 1e-6);
}

TEST(KinematicsSeries, SamplesTheSimulationOnARegularGrid) {
  QcTable table = testing::tableFrom(kFastSegmentTrack);
  Simulation sim(table, smallMesh());
  const KinematicsSeries series = computeKinematicsSeries(sim, table);
  EXPECT_DOUBLE_EQ(series.step_s, 0.1);
  ASSERT_EQ(series.grid_t_s.size(), 601u);
  EXPECT_DOUBLE_EQ(series.grid_t_s.front(), 0.0);
  EXPECT_DOUBLE_EQ(series.grid_t_s.back(), 60.0);
  ASSERT_EQ(series.path_speed_m_s.size(), series.grid_t_s.size());
  ASSERT_EQ(series.tail_beat_hz.size(), series.grid_t_s.size());
  for (std::size_t i = 0; i < series.grid_t_s.size(); i += 37) {
    const double t_s = series.grid_t_s[i];
    EXPECT_DOUBLE_EQ(series.path_speed_m_s[i], sim.stateAt(t_s).speed_m_s) << t_s;
    EXPECT_DOUBLE_EQ(series.tail_beat_hz[i], sim.phases().frequency_hz(t_s)) << t_s;
  }
  // The first used fix has no speed (nothing before it); the others keep their table speed.
  ASSERT_EQ(series.fix_t_s.size(), 6u);
  EXPECT_DOUBLE_EQ(series.fix_t_s.front(), 10.0);
  EXPECT_DOUBLE_EQ(series.fix_speed_m_s.front(), 0.5);
  EXPECT_DOUBLE_EQ(series.fix_speed_m_s[2], 3.0);
}

TEST(KinematicsSeries, IllegalIntervalsAreWherePathStateSaysIllegal) {
  QcTable table = testing::tableFrom(kFastSegmentTrack);
  table.options.vmax_m_s = 1.5;  // the simulation's analysis takes vmax from the table
  Simulation sim(table, smallMesh());
  ASSERT_DOUBLE_EQ(sim.analysisOptions().vmax_m_s, 1.5);
  const KinematicsSeries series = computeKinematicsSeries(sim, table);
  ASSERT_EQ(series.illegal.size(), 1u);
  // The path speed is measured half a second ahead of the clock, so the stretch starts early.
  EXPECT_GT(series.illegal[0].t0_s, 15.0);
  EXPECT_LT(series.illegal[0].t0_s, 21.0);
  EXPECT_GT(series.illegal[0].t1_s, 27.0);
  EXPECT_LT(series.illegal[0].t1_s, 31.0);
  // Off the grid too: every 7 ms, away from the refined edges' millisecond tolerance.
  for (double t_s = 0.0; t_s <= 60.0; t_s += 0.007) {
    if (distanceToEdge(series.illegal, t_s) < 2e-3) continue;
    EXPECT_EQ(inside(series.illegal, t_s), sim.stateAt(t_s).illegal) << t_s;
  }
}

TEST(KinematicsSeries, NoIllegalIntervalsBelowVmax) {
  QcTable table = testing::tableFrom(kFastSegmentTrack);
  table.options.vmax_m_s = 10.0;
  Simulation sim(table, smallMesh());
  EXPECT_TRUE(computeKinematicsSeries(sim, table).illegal.empty());
}

TEST(KinematicsSeries, MergesOverlappingAndTouchingIntervals) {
  const std::vector<TimeInterval> merged =
      mergeIntervals({{5.0, 6.0}, {0.0, 2.0}, {1.0, 3.0}, {3.0, 4.0}, {6.5, 7.0}});
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_DOUBLE_EQ(merged[0].t0_s, 0.0);
  EXPECT_DOUBLE_EQ(merged[0].t1_s, 4.0);
  EXPECT_DOUBLE_EQ(merged[1].t0_s, 5.0);
  EXPECT_DOUBLE_EQ(merged[2].t0_s, 6.5);
  EXPECT_EQ(mergeIntervals({{5.0, 6.0}, {6.5, 7.0}}, 0.5).size(), 1u);
}

TEST(DecimateMinMax, KeepsEachBucketsMinimumAndMaximumInTimeOrder) {
  const std::vector<double> t = {0, 1, 2, 3, 4, 5, 6, 7};
  const std::vector<double> v = {1, 5, 2, 0, 3, 3, 9, 4};
  // Buckets [0, 3.5) and [3.5, 7]: (t 1 max 5, t 3 min 0), (t 4 min 3, t 6 max 9).
  const DecimatedSeries d = decimateMinMax(t, v, 0.0, 7.0, 2);
  EXPECT_EQ(d.t_s, (std::vector<double>{1, 3, 4, 6}));
  EXPECT_EQ(d.values, (std::vector<double>{5, 0, 3, 9}));
}

TEST(DecimateMinMax, ASpikeSurvives) {
  std::vector<double> t(100000), v(100000, 1.0);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = 0.01 * static_cast<double>(i);
  v[53711] = 40.0;
  v[80002] = -7.0;
  const DecimatedSeries d = decimateMinMax(t, v, 0.0, t.back(), 300);
  EXPECT_LE(d.t_s.size(), 2u * 300u + 2u);
  EXPECT_EQ(*std::max_element(d.values.begin(), d.values.end()), 40.0);
  EXPECT_EQ(*std::min_element(d.values.begin(), d.values.end()), -7.0);
  const auto spike = std::find(d.values.begin(), d.values.end(), 40.0) - d.values.begin();
  EXPECT_DOUBLE_EQ(d.t_s[static_cast<std::size_t>(spike)], t[53711]);
}

TEST(DecimateMinMax, AConstantSeriesStaysConstant) {
  std::vector<double> t(1000000), v(1000000, 2.5);
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i);
  const DecimatedSeries d = decimateMinMax(t, v, 0.0, t.back(), 800);
  EXPECT_LE(d.t_s.size(), 2u * 800u + 2u);
  EXPECT_GE(d.t_s.size(), 800u);  // every bucket holds points
  for (double value : d.values) EXPECT_EQ(value, 2.5);
}

TEST(DecimateMinMax, RespectsTheVisibleRangePlusOneNeighbourEachSide) {
  std::vector<double> t(10000), v(10000);
  for (std::size_t i = 0; i < t.size(); ++i) {
    t[i] = static_cast<double>(i);
    v[i] = std::sin(0.37 * static_cast<double>(i));
  }
  const DecimatedSeries d = decimateMinMax(t, v, 2000.5, 3000.5, 100);
  ASSERT_GE(d.t_s.size(), 4u);
  EXPECT_LE(d.t_s.size(), 2u * 100u + 2u);
  EXPECT_DOUBLE_EQ(d.t_s.front(), 2000.0);
  EXPECT_DOUBLE_EQ(d.t_s.back(), 3001.0);
  for (std::size_t i = 1; i + 1 < d.t_s.size(); ++i) {
    EXPECT_GE(d.t_s[i], 2000.5);
    EXPECT_LE(d.t_s[i], 3000.5);
    EXPECT_LT(d.t_s[i - 1], d.t_s[i]);
  }
}

TEST(DecimateMinMax, FewPointsComeBackWholeAndNonFiniteOnesAreSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> t = {0, 1, 2, 3, 4};
  const std::vector<double> v = {1, nan, 3, 4, 5};
  const DecimatedSeries d = decimateMinMax(t, v, 0.0, 4.0, 100);
  EXPECT_EQ(d.t_s, (std::vector<double>{0, 2, 3, 4}));
  EXPECT_TRUE(decimateMinMax({}, {}, 0.0, 1.0, 10).t_s.empty());
}

}  // namespace
}  // namespace sharksim
