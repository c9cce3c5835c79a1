// The kinematics table's times: the default step rule (a tenth of the median fix interval on the
// 1-2-5 ladder, raised to at most a million rows), row counts, and the explicit step's limit.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <tuple>

#include "core/sim/KinematicsTimes.h"

namespace sharksim {
namespace {

TEST(KinematicsStep, ATenthOfTheMedianIntervalRoundedDownTo125) {
  // Exact doubles: the same as the literals a user would type.
  EXPECT_EQ(defaultKinematicsStep_s(1.23, 0.0, 100.0), 0.1);
  EXPECT_EQ(defaultKinematicsStep_s(1.0, 0.0, 100.0), 0.1);
  EXPECT_EQ(defaultKinematicsStep_s(3.7, 0.0, 100.0), 0.2);
  EXPECT_EQ(defaultKinematicsStep_s(0.5, 0.0, 100.0), 0.05);
  EXPECT_EQ(defaultKinematicsStep_s(19.99, 0.0, 1000.0), 1.0);
  EXPECT_EQ(defaultKinematicsStep_s(20.0, 0.0, 1000.0), 2.0);
  EXPECT_EQ(defaultKinematicsStep_s(3.0, 0.0, 100.0), 0.2);       // 0.30000000000000004 is not 0.5
  EXPECT_EQ(defaultKinematicsStep_s(3600.0, 0.0, 1e6), 200.0);    // an Argos hour
  EXPECT_EQ(defaultKinematicsStep_s(21600.0, 0.0, 1e6), 2000.0);  // 6-hourly storm fixes
  EXPECT_EQ(defaultKinematicsStep_s(0.012, 0.0, 10.0), 0.001);    // 80 Hz logger
  EXPECT_EQ(defaultKinematicsStep_s(5e-5, 0.0, 1e-2), 5e-6);
}

TEST(KinematicsStep, RaisedAlongTheLadderToAtMostAMillionRows) {
  // A 376-day track with fixes a second apart: 0.1 s would be 3.2e8 rows; 20 s 1.6e6; 50 s fits.
  const double span_s = 376.0 * 86400.0;
  EXPECT_EQ(defaultKinematicsStep_s(1.0, 0.0, span_s), 50.0);
  EXPECT_EQ(regularRowCount(0.0, span_s, 50.0), 649'729u);
  // At the edge: 1 s over 1e6 s is 1,000,001 rows, one too many.
  EXPECT_EQ(regularRowCount(0.0, 1e6, 1.0), 1'000'001u);
  EXPECT_EQ(defaultKinematicsStep_s(1.0, 0.0, 1e6), 2.0);
  EXPECT_EQ(defaultKinematicsStep_s(1.0, 0.0, 999'999.0), 1.0);
  // Another bound, and a range not starting at 0.
  EXPECT_EQ(defaultKinematicsStep_s(1.0, 1000.0, 2000.0, 101), 10.0);
  EXPECT_EQ(defaultKinematicsStep_s(1.0, 1000.0, 2000.0, 100), 20.0);
}

TEST(KinematicsStep, NeverOverTheBoundAndNeverRaisedWithoutNeed) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> log_interval(-3.0, 5.0), log_span(0.0, 8.5);
  for (int k = 0; k < 2000; ++k) {
    const double interval_s = std::pow(10.0, log_interval(random));
    const double span_s = std::pow(10.0, log_span(random));
    const double dt_s = defaultKinematicsStep_s(interval_s, 0.0, span_s);
    const std::size_t rows = regularRowCount(0.0, span_s, dt_s);
    ASSERT_LE(rows, kDefaultKinematicsMaxRows) << interval_s << " " << span_s;
    ASSERT_LE(dt_s, std::max(interval_s / 10.0, span_s / 1e5)) << interval_s << " " << span_s;
    // On the ladder: 1, 2 or 5 times a power of ten.
    const double mantissa = dt_s / std::pow(10.0, std::floor(std::log10(dt_s) + 1e-12));
    ASSERT_TRUE(std::fabs(mantissa - 1) < 1e-9 || std::fabs(mantissa - 2) < 1e-9 ||
                std::fabs(mantissa - 5) < 1e-9)
        << dt_s;
    if (dt_s > interval_s / 10.0) {
      // Raised: the rung below would have been too many rows (that rung is dt / 2 or dt / 2.5).
      const double below_s = std::fabs(mantissa - 5) < 1e-9 ? dt_s / 2.5 : dt_s / 2.0;
      ASSERT_GT(regularRowCount(0.0, span_s, below_s), kDefaultKinematicsMaxRows)
          << interval_s << " " << span_s;
    } else {
      ASSERT_GT(dt_s * 2.5, interval_s / 10.0 * (1 - 1e-9));  // the highest rung below
    }
  }
}

TEST(KinematicsStep, WithoutAMedianIntervalTheRangeIsTheInterval) {
  EXPECT_EQ(defaultKinematicsStep_s(0.0, 0.0, 100.0), 10.0);
  EXPECT_EQ(defaultKinematicsStep_s(std::nan(""), 0.0, 30.0), 2.0);
  EXPECT_EQ(defaultKinematicsStep_s(5.0, 10.0, 10.0), 1.0);  // one row whatever the step
  EXPECT_EQ(regularRowCount(10.0, 10.0, 1.0), 1u);
}

TEST(KinematicsTimes, RowCountIsWhatRegularTimesBuilds) {
  for (const auto& [from, to, dt] :
       {std::tuple{0.0, 6.254, 0.1}, std::tuple{10.0, 20.0, 0.5}, std::tuple{0.0, 1.0, 0.1},
        std::tuple{-5.0, 7.0, 0.3}, std::tuple{0.0, 1e5, 7.0}}) {
    const std::vector<double> times = regularTimes(from, to, dt);
    EXPECT_EQ(times.size(), regularRowCount(from, to, dt)) << from << " " << to << " " << dt;
    EXPECT_DOUBLE_EQ(times.front(), from);
    EXPECT_LE(times.back(), to + 1e-9);
    EXPECT_GT(times.back() + dt, to);
  }
  EXPECT_EQ(regularRowCount(0.0, 1.0, 0.1), 11u);  // 0.1 * 10 lands on 1 within rounding
  EXPECT_EQ(regularRowCount(0.0, 1.0, 0.0), 0u);
  EXPECT_EQ(regularRowCount(1.0, 0.0, 0.1), 0u);
  EXPECT_EQ(regularRowCount(0.0, 1e30, 1e-30), std::numeric_limits<std::size_t>::max());
}

TEST(KinematicsTimes, AnExplicitStepKeepsItsLimitAndMessage) {
  EXPECT_EQ(regularTimes(0.0, 10.0, 0.1).size(), 101u);
  try {
    regularTimes(0.0, 376.0 * 86400.0, 0.1);  // the 376-day track at the old default
    FAIL() << "no error for 3.2e8 rows";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--dt is too small for this time range (over 5e7 rows)");
  }
  EXPECT_THROW(regularTimes(0.0, 10.0, 0.0), std::invalid_argument);
  EXPECT_THROW(regularTimes(10.0, 0.0, 1.0), std::invalid_argument);
  EXPECT_EQ(kMaxKinematicsRows, 50'000'001u);  // 5e7 steps after the first row, as always
}

}  // namespace
}  // namespace sharksim
