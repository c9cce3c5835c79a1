// The time curve against SciPy's PchipInterpolator (fixtures from tools/make_pchip_fixtures.py)
// and its own promises: a never-decreasing marker, exact knots, an inverse, and cursor
// evaluation identical to binary search.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/path/TimeCurve.h"

namespace sharksim {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct PchipFixture {
  std::string name;
  std::vector<double> knot_t_s, knot_rate_per_s;
  std::vector<double> query_t_s, query_marker, query_rate_per_s;
};

PchipFixture readFixture(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + path.string());
  PchipFixture f;
  f.name = path.stem().string();
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "kind,t_s,marker,rate_per_s") << path;
  while (std::getline(in, line)) {
    std::istringstream row(line);
    std::string kind, t, marker, rate;
    std::getline(row, kind, ',');
    std::getline(row, t, ',');
    std::getline(row, marker, ',');
    std::getline(row, rate, ',');
    if (kind == "knot") {
      EXPECT_EQ(std::stod(marker), static_cast<double>(f.knot_t_s.size())) << line;
      f.knot_t_s.push_back(std::stod(t));
      f.knot_rate_per_s.push_back(std::stod(rate));
    } else {
      EXPECT_EQ(kind, "query") << line;
      f.query_t_s.push_back(std::stod(t));
      f.query_marker.push_back(std::stod(marker));
      f.query_rate_per_s.push_back(std::stod(rate));
    }
  }
  return f;
}

std::vector<PchipFixture> allFixtures() {
  std::vector<std::filesystem::path> paths;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(SHARKSIM_TEST_DATA_DIR) + "/pchip")) {
    if (entry.path().extension() == ".csv") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  std::vector<PchipFixture> fixtures;
  for (const auto& p : paths) fixtures.push_back(readFixture(p));
  return fixtures;
}

TEST(TimeCurveScipy, AllKnotSetsPresent) {
  std::vector<std::string> names;
  for (const PchipFixture& f : allFixtures()) names.push_back(f.name);
  for (const char* expected : {"regular_1s", "irregular_auv", "long_gap", "three_knots",
                               "two_knots", "uneven_ratios", "epoch_seconds"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
}

TEST(TimeCurveScipy, ValuesAndDerivatives) {
  for (const PchipFixture& f : allFixtures()) {
    SCOPED_TRACE(f.name);
    const TimeCurve curve(f.knot_t_s);
    ASSERT_GE(f.query_t_s.size(), 150u);
    TimeCurve::Cursor cursor;
    for (std::size_t q = 0; q < f.query_t_s.size(); ++q) {
      const double t = f.query_t_s[q];
      EXPECT_NEAR(curve.marker(t), f.query_marker[q], 1e-9) << "t = " << t;
      EXPECT_NEAR(curve.markerRate_per_s(t), f.query_rate_per_s[q], 1e-9) << "t = " << t;
      EXPECT_EQ(curve.marker(t, cursor), curve.marker(t)) << "t = " << t;
    }
  }
}

TEST(TimeCurveScipy, TangentsAtKnots) {
  for (const PchipFixture& f : allFixtures()) {
    SCOPED_TRACE(f.name);
    const TimeCurve curve(f.knot_t_s);
    ASSERT_EQ(curve.size(), f.knot_t_s.size());
    for (std::size_t i = 0; i < curve.size(); ++i) {
      const double m = curve.tangent_per_s(i);
      // SciPy's derivative at a knot is its stored tangent (its polynomial's linear term),
      // except at the last knot, which it evaluates at the far end of the last interval.
      if (i + 1 < curve.size()) {
        EXPECT_DOUBLE_EQ(m, f.knot_rate_per_s[i]) << "knot " << i;
      } else {
        EXPECT_NEAR(m, f.knot_rate_per_s[i], 1e-12 * std::max(1.0, std::abs(m)));
      }
      EXPECT_EQ(curve.marker(f.knot_t_s[i]), static_cast<double>(i));
    }
  }
}

TEST(TimeCurveScipy, ZeroEndTangentWhereTheEstimateChangesSign) {
  // uneven_ratios starts with h = 100 then 0.01 and ends with 0.01 then 100: the three-point
  // estimate 2 + h1/h0 - h0/h1 (times 1/h0) is negative at both ends, so PCHIP sets it to 0.
  const TimeCurve curve({0.0, 100.0, 100.01, 100.02, 200.02});
  EXPECT_EQ(curve.tangent_per_s(0), 0.0);
  EXPECT_EQ(curve.tangent_per_s(curve.size() - 1), 0.0);
  // A regular grid: the estimate is the secant itself.
  const TimeCurve regular({0.0, 2.0, 4.0, 6.0});
  EXPECT_DOUBLE_EQ(regular.tangent_per_s(0), 0.5);
  EXPECT_DOUBLE_EQ(regular.tangent_per_s(regular.size() - 1), 0.5);
}

// Random irregular time stamps: 2..500 knots, steps log-uniform from 1e-3 s to 1e4 s, so that
// neighbouring steps differ by up to seven orders of magnitude.
std::vector<double> randomKnots(unsigned seed) {
  std::mt19937_64 rng(seed);
  const auto n = std::uniform_int_distribution<std::size_t>(2, 500)(rng);
  std::uniform_real_distribution<double> log_h(-3.0, 4.0), start(-1e6, 1e6);
  std::vector<double> t{start(rng)};
  while (t.size() < n) t.push_back(t.back() + std::pow(10.0, log_h(rng)));
  return t;
}

TEST(TimeCurveProperty, MarkerNeverDecreasesAndIsExactAtKnots) {
  for (unsigned seed = 0; seed < 200; ++seed) {
    const std::vector<double> t = randomKnots(seed);
    const TimeCurve curve(t);
    const std::size_t n = t.size();
    double previous = -1;
    std::size_t failures = 0;
    const auto check = [&](double time) {
      const double m = curve.marker(time);
      if (!(m >= previous) && failures++ < 5) {
        ADD_FAILURE() << "seed " << seed << ": marker falls from " << previous << " to " << m
                      << " at t = " << time;
      }
      previous = m;
    };
    check(t.front() - 1.0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      EXPECT_EQ(curve.marker(t[i]), static_cast<double>(i)) << "seed " << seed;
      // Dense samples, and the few doubles on either side of each knot, where one segment's
      // rounding meets the next segment's exact start.
      double time = t[i];
      for (int k = 0; k < 4; ++k) check(time = std::nextafter(time, t[i + 1]));
      for (int k = 1; k < 64; ++k) check(t[i] + (t[i + 1] - t[i]) * (k / 64.0));
      time = t[i + 1];
      for (int k = 0; k < 4; ++k) time = std::nextafter(time, t[i]);
      for (int k = 0; k < 4; ++k) check(time = std::nextafter(time, t[i + 1]));
    }
    EXPECT_EQ(curve.marker(t.back()), static_cast<double>(n - 1)) << "seed " << seed;
    check(t.back());
    check(t.back() + 1.0);
    EXPECT_EQ(previous, static_cast<double>(n - 1));
    for (std::size_t k = 0; k < curve.size(); ++k)
      EXPECT_GE(curve.tangent_per_s(k), 0.0) << "seed " << seed;
  }
}

TEST(TimeCurveProperty, InverseRoundTrip) {
  for (unsigned seed = 0; seed < 200; ++seed) {
    const std::vector<double> t = randomKnots(seed);
    const TimeCurve curve(t);
    const double scale_s = std::max(std::abs(t.front()), std::abs(t.back()));
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
      ASSERT_EQ(curve.timeAt_s(static_cast<double>(i)), t[i]);
      for (int k = 1; k < 16; ++k) {
        const double time = t[i] + (t[i + 1] - t[i]) * (k / 16.0);
        ASSERT_NEAR(curve.timeAt_s(curve.marker(time)), time, 1e-9 * scale_s)
            << "seed " << seed << " segment " << i;
        // The solver itself: the solution is within 1e-12 (relative to the segment's times) of
        // where the marker crosses m. Checked by bracketing, because the marker's own rounding
        // can be large against its rate (a nearly flat stretch) or small (a 1 ms step at t ~ 1e6).
        const double m = i + k / 16.0;
        const double solved = curve.timeAt_s(m);
        const double delta = 1e-12 * std::max(std::abs(t[i]), std::abs(t[i + 1]));
        const double slack = 4 * std::numeric_limits<double>::epsilon() * m;
        ASSERT_LE(curve.marker(solved - delta), m + slack) << "seed " << seed << " m " << m;
        ASSERT_GE(curve.marker(solved + delta), m - slack) << "seed " << seed << " m " << m;
      }
    }
    EXPECT_EQ(curve.timeAt_s(static_cast<double>(t.size() - 1)), t.back());
  }
}

std::vector<double> auvKnots(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> step(1.0, 5.0);
  std::vector<double> t{1000.0};
  while (t.size() < n) t.push_back(t.back() + step(rng));
  return t;
}

TEST(TimeCurveCursor, SameAsBinarySearchPlayingForwardBackwardAndJumping) {
  const TimeCurve curve(auvKnots(2000, 7));
  const double frame_s = 1.0 / 60.0;
  const auto frames = static_cast<int>((curve.endTime_s() - curve.startTime_s()) / frame_s) + 120;
  TimeCurve::Cursor cursor;
  for (int f = 0; f < frames; ++f) {
    const double t = curve.startTime_s() - 1.0 + f * frame_s;
    ASSERT_EQ(curve.marker(t, cursor), curve.marker(t)) << "forward, t = " << t;
  }
  for (int f = 0; f < frames; ++f) {
    const double t = curve.endTime_s() + 1.0 - f * frame_s;
    ASSERT_EQ(curve.marker(t, cursor), curve.marker(t)) << "backward, t = " << t;
  }
  // Fast-forward (about 3 knots a frame) and jumps anywhere, in and outside the knots.
  for (int f = 0; f < 2000; ++f) {
    const double t = curve.startTime_s() + f * 10.0;
    ASSERT_EQ(curve.marker(t, cursor), curve.marker(t)) << "fast, t = " << t;
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> anywhere(curve.startTime_s() - 50, curve.endTime_s() + 50);
  for (int j = 0; j < 5000; ++j) {
    const double t = anywhere(rng);
    ASSERT_EQ(curve.marker(t, cursor), curve.marker(t)) << "jump, t = " << t;
  }
  // A cursor from another, longer curve.
  TimeCurve::Cursor stale{1000000};
  EXPECT_EQ(curve.marker(1500.0, stale), curve.marker(1500.0));
  EXPECT_LT(stale.segment, curve.size() - 1);
}

TEST(TimeCurve, RejectsUnsortedDuplicateAndNonFiniteTimes) {
  using V = std::vector<double>;
  EXPECT_THROW(TimeCurve(V{0.0, 2.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(TimeCurve(V{0.0, 1.0, 1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(TimeCurve(V{0.0, kNaN, 2.0}), std::invalid_argument);
  EXPECT_THROW(TimeCurve(V{kNaN}), std::invalid_argument);
  EXPECT_THROW(TimeCurve(V{0.0, std::numeric_limits<double>::infinity()}), std::invalid_argument);
  // The step overflows to infinity.
  EXPECT_THROW(
      TimeCurve(V{-std::numeric_limits<double>::max(), std::numeric_limits<double>::max()}),
      std::invalid_argument);
  // The step is so small that its secant overflows.
  EXPECT_THROW(TimeCurve(V{0.0, std::numeric_limits<double>::denorm_min()}), std::invalid_argument);
  EXPECT_THROW(TimeCurve(V{}), std::invalid_argument);
  try {
    TimeCurve(V{0.0, 1.0, 1.0});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("knot 2"), std::string::npos) << e.what();
  }
}

TEST(TimeCurve, ConstructorsAgree) {
  const std::vector<double> t = auvKnots(300, 5);
  const TimeCurve from_vector(t);
  const TimeCurve from_big(BigVector<double>(t.begin(), t.end()));
  const TimeCurve from_list({t[0], t[1], t[2]});
  ASSERT_EQ(from_vector.size(), t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    EXPECT_EQ(from_vector.knotTimes_s()[i], t[i]);
    EXPECT_EQ(from_vector.tangent_per_s(i), from_big.tangent_per_s(i));
  }
  EXPECT_EQ(from_list.size(), 3u);
  EXPECT_EQ(from_list.endTime_s(), t[2]);
}

TEST(TimeCurve, OneKnotIsAlwaysMarkerZero) {
  const TimeCurve curve({42.0});
  EXPECT_EQ(curve.size(), 1u);
  EXPECT_EQ(curve.startTime_s(), 42.0);
  EXPECT_EQ(curve.endTime_s(), 42.0);
  TimeCurve::Cursor cursor;
  for (double t : {-1e9, 0.0, 41.9, 42.0, 42.1, 1e9}) {
    EXPECT_EQ(curve.marker(t), 0.0);
    EXPECT_EQ(curve.marker(t, cursor), 0.0);
    EXPECT_EQ(curve.markerRate_per_s(t), 0.0);
  }
  EXPECT_EQ(curve.timeAt_s(0.0), 42.0);
  EXPECT_EQ(curve.tangent_per_s(0), 0.0);
}

TEST(TimeCurve, TwoKnotsAreLinear) {
  const TimeCurve curve({10.0, 14.0});
  EXPECT_EQ(curve.tangent_per_s(0), 0.25);
  EXPECT_EQ(curve.tangent_per_s(1), 0.25);
  TimeCurve::Cursor cursor;
  for (int k = 0; k <= 40; ++k) {
    const double t = 10.0 + k * 0.1;
    EXPECT_NEAR(curve.marker(t), (t - 10.0) / 4.0, 1e-15);
    EXPECT_EQ(curve.marker(t, cursor), curve.marker(t));
    EXPECT_NEAR(curve.markerRate_per_s(t), 0.25, 1e-15);
    EXPECT_NEAR(curve.timeAt_s(k / 40.0), 10.0 + k * 0.1, 1e-13);
  }
  EXPECT_EQ(curve.marker(9.0), 0.0);
  EXPECT_EQ(curve.marker(15.0), 1.0);
  EXPECT_EQ(curve.markerRate_per_s(9.0), 0.0);
  EXPECT_EQ(curve.markerRate_per_s(15.0), 0.0);
  EXPECT_EQ(curve.timeAt_s(-0.5), 10.0);
  EXPECT_EQ(curve.timeAt_s(1.5), 14.0);
}

TEST(TimeCurve, EmptyNaNAndMemory) {
  const TimeCurve empty;
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_EQ(empty.marker(5.0), 0.0);
  EXPECT_EQ(empty.markerRate_per_s(5.0), 0.0);
  EXPECT_EQ(empty.timeAt_s(0.5), 0.0);

  const TimeCurve curve(auvKnots(1000, 3));
  EXPECT_TRUE(std::isnan(curve.marker(kNaN)));
  TimeCurve::Cursor cursor;
  EXPECT_TRUE(std::isnan(curve.marker(kNaN, cursor)));
  EXPECT_TRUE(std::isnan(curve.markerRate_per_s(kNaN)));
  EXPECT_TRUE(std::isnan(curve.timeAt_s(kNaN)));
  // One double a knot, its time: the tangents are computed when asked, not stored.
  EXPECT_GE(curve.memoryBytes(), 1000 * sizeof(double));
  EXPECT_LE(curve.memoryBytes(), 1000 * sizeof(double) + 256);
}

}  // namespace
}  // namespace sharksim
