#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <random>
#include <sstream>

#include "PathFixtures.h"
#include "core/path/PathAnalysis.h"
#include "core/track/CsvReader.h"
#include "core/track/QualityControl.h"

namespace sharksim {
namespace {

constexpr double kPi = 3.14159265358979323846;

using testing::tableFrom;

// Knots on a counter-clockwise circle of radius r at constant speed v, one every `step` m.
std::string circle(double r, double v, double step, int n, double z_rate = 0.0) {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y,z\n";
  for (int i = 0; i < n; ++i) {
    const double arc = i * step, angle = arc / r;
    s << arc / v << "," << r * std::cos(angle) << "," << r * std::sin(angle) << ","
      << z_rate * arc / v << "\n";
  }
  return s.str();
}

SpaceCurveOptions spline(SplineKind k) {
  SpaceCurveOptions o;
  o.kind = k;
  return o;
}

TEST(PathAnalysis, StraightLineAtConstantSpeed) {
  std::string csv = "t,x,y\n";
  for (int i = 0; i < 30; ++i)
    csv += std::to_string(2.0 * i) + "," + std::to_string(1.0 * i) + ",0\n";
  const Path path(tableFrom(csv), spline(SplineKind::Centripetal));
  PathAnalysisOptions options;
  for (double t = 1.0; t < 50.0; t += 0.7) {
    const PathState s = analysePath(path, t, options);
    EXPECT_NEAR(s.speed_m_s, 0.5, 1e-6) << t;
    EXPECT_NEAR(s.heading_deg, 90.0, 1e-6) << t;  // east
    EXPECT_NEAR(s.turn_deg, 0.0, 1e-6) << t;
    EXPECT_NEAR(s.root.x, 0.5 * t, 1e-6) << t;
    EXPECT_EQ(s.vertical, VerticalState::Holding);
    EXPECT_FALSE(s.illegal);
  }
}

TEST(PathAnalysis, PassesThroughEveryKnotAtItsTime) {
  const QcTable table = tableFrom(circle(5.0, 0.4, 1.3, 25));
  const Path path(table, spline(SplineKind::Thesis));
  for (std::size_t k = 0; k < path.knotCount(); ++k) {
    const std::size_t row = path.knotRows()[k];
    const PathState s = analysePath(path, table.t_s(row), {});
    EXPECT_NEAR(s.marker, static_cast<double>(k), 1e-9);
    EXPECT_LT(glm::length(s.root - glm::dvec3(table.fixes[row].x_m, table.fixes[row].y_m,
                                              table.fixes[row].z_m)),
              1e-6);
  }
}

TEST(PathAnalysis, ConstantSpeedTrackDoesNotPulseAtFixes) {
  // Fixes every 1.5 m and 2.5 s on a circle: the true speed is 0.6 m/s throughout. SPEC 7:
  // mapping the marker's progress to distance keeps every spline within 5% of constant, where
  // reading it as the Hermite parameter u makes the speed swing with |dP/du| at every fix.
  const QcTable table = tableFrom(circle(8.0, 0.6, 1.5, 40));
  for (SplineKind kind : {SplineKind::Thesis, SplineKind::CatmullRom, SplineKind::Centripetal}) {
    const Path path(table, spline(kind));
    double lo = 1e9, hi = 0.0, lo_u = 1e9, hi_u = 0.0;
    for (double t = 2.0; t < path.endTime_s() - 2.0; t += 0.05) {
      const double v = path.speedAt_m_s(t);
      lo = std::min(lo, v);
      hi = std::max(hi, v);
      // The naive reading: u = progress, speed = |dP/du| x d(marker)/dt.
      const double m = path.marker(t);
      const auto segment = static_cast<std::size_t>(m);
      const double v_u = glm::length(path.spaceCurve().segment(segment).derivative(m - segment)) *
                         path.timeCurve().markerRate_per_s(t);
      lo_u = std::min(lo_u, v_u);
      hi_u = std::max(hi_u, v_u);
    }
    EXPECT_GT(lo, 0.6 * 0.95) << splineKindName(kind);
    EXPECT_LT(hi, 0.6 * 1.05) << splineKindName(kind);
    if (kind == SplineKind::Thesis) {
      EXPECT_GT(hi_u / lo_u, 1.1) << "the u reading should pulse: " << lo_u << " .. " << hi_u;
    }
  }
}

TEST(PathAnalysis, IrregularFixesAtConstantSpeedStaySteadyWithDistanceTiming) {
  // Fixes 0.5-2 m apart at a true 0.6 m/s on a circle. The thesis's marker timing steps the
  // speed at knots (its rate is a harmonic mean of neighbouring intervals); the distance timing
  // (default) interpolates distance against time and keeps it steady.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> step(0.5, 2.0);
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y\n";
  double arc = 0.0;
  const double r = 8.0;
  for (int i = 0; i < 40; ++i) {
    s << arc / 0.6 << "," << r * std::cos(arc / r) << "," << r * std::sin(arc / r) << "\n";
    arc += step(rng);
  }
  const QcTable table = tableFrom(s.str());
  for (SplineKind kind : {SplineKind::Thesis, SplineKind::CatmullRom, SplineKind::Centripetal}) {
    for (PathTiming timing : {PathTiming::Distance, PathTiming::Marker}) {
      const Path path(table, spline(kind), nullptr, timing);
      double lo = 1e9, hi = 0.0;
      for (double t = 2.0; t < path.endTime_s() - 2.0; t += 0.05) {
        lo = std::min(lo, path.speedAt_m_s(t));
        hi = std::max(hi, path.speedAt_m_s(t));
      }
      if (timing == PathTiming::Distance) {
        // Chords are a little shorter than the arcs they stand for, so the path speed runs
        // slightly under 0.6 on the spline; it must not swing.
        EXPECT_LT(hi / lo, 1.05) << splineKindName(kind) << ": " << lo << " .. " << hi;
        EXPECT_NEAR(0.5 * (lo + hi), 0.6, 0.03) << splineKindName(kind);
      } else {
        EXPECT_GT(hi / lo, 1.5) << splineKindName(kind) << ": " << lo << " .. " << hi;
      }
    }
  }
}

TEST(PathAnalysis, PathMarkerIsWhereTheAnimalIsAlongTheDrawnPath) {
  // Uneven steps at uneven times: under the distance timing the time curve's progress through
  // a segment is not the fraction of its length swum, so the drawn path's colours, which count
  // in that fraction, must split at path_marker, not marker.
  const QcTable table = tableFrom("t,x,y\n0,0,0\n10,100,0\n11,101,0\n100,1000,0\n");
  const PathAnalysisOptions options;
  for (PathTiming timing : {PathTiming::Distance, PathTiming::Marker}) {
    const Path path(table, SpaceCurveOptions{}, nullptr, timing);
    double largest_difference = 0.0;
    for (double t = 0.0; t <= 100.0; t += 0.25) {
      const PathState state = analysePath(path, t, options);
      EXPECT_NEAR(path.distanceAtMarker_m(state.path_marker), state.distance_m,
                  1e-9 * std::max(1.0, state.distance_m))
          << "t = " << t;
      largest_difference = std::max(largest_difference, std::abs(state.path_marker - state.marker));
    }
    if (timing == PathTiming::Marker) {
      EXPECT_LT(largest_difference, 1e-9);
    } else {
      EXPECT_GT(largest_difference, 0.05);
    }
  }
}

TEST(PathAnalysis, CircleGivesTangentHeadingAndLeftTurn) {
  const double r = 5.0;
  const Path path(tableFrom(circle(r, 0.5, 0.5, 80)), spline(SplineKind::Centripetal));
  PathAnalysisOptions options;
  options.body_length_m = 1.0;
  for (double t = 5.0; t < 60.0; t += 3.1) {
    const PathState s = analysePath(path, t, options);
    const double angle = std::atan2(s.root.y, s.root.x);
    EXPECT_NEAR(std::hypot(s.root.x, s.root.y), r, 0.01) << t;
    // Heading of the chord to the nose (0.3 m ahead): tangent direction turned by half the
    // subtended angle. Counter-clockwise travel at angle a heads along (-sin a, cos a).
    const double chord_angle = angle + kPi / 2 + 0.5 * (0.3 / r);
    const double expected_heading =
        std::fmod(std::atan2(std::cos(chord_angle), std::sin(chord_angle)) * 180 / kPi + 360, 360);
    double diff = std::fabs(s.heading_deg - expected_heading);
    diff = std::min(diff, 360 - diff);
    EXPECT_LT(diff, 0.5) << t;
    // Inscribed angle: chords of arc 0.3 and 0.4 from the same point differ by 0.1 / (2 r).
    EXPECT_NEAR(s.turn_deg, -0.1 / (2 * r) * 180 / kPi, 0.05) << t;  // left is negative
    EXPECT_NEAR(s.speed_m_s, 0.5, 0.01) << t;
  }
}

TEST(PathAnalysis, VerticalStatesAndIllegalSpeed) {
  PathAnalysisOptions options;
  options.vmax_m_s = 0.3;
  const Path rising(tableFrom(circle(20.0, 0.5, 1.0, 40, 0.1)), spline(SplineKind::Centripetal));
  const PathState up = analysePath(rising, 20.0, options);
  EXPECT_EQ(up.vertical, VerticalState::Rising);
  EXPECT_NEAR(up.climb_m_s, 0.1, 0.005);
  EXPECT_TRUE(up.illegal);  // 0.5 m/s against 0.3
  const Path sinking(tableFrom(circle(20.0, 0.2, 1.0, 40, -0.1)), spline(SplineKind::Centripetal));
  const PathState down = analysePath(sinking, 50.0, options);
  EXPECT_EQ(down.vertical, VerticalState::Sinking);
  EXPECT_FALSE(down.illegal);
  EXPECT_EQ(verticalStateName(down.vertical), "sinking");
}

TEST(PathAnalysis, SeekingEqualsPlaying) {
  const Path path(tableFrom(circle(6.0, 0.5, 1.1, 50)), spline(SplineKind::Thesis));
  TimeCurve::Cursor cursor;
  for (double t = 0.0; t < path.endTime_s(); t += 1.0 / 60.0) {
    const PathState played = analysePath(path, t, {}, &cursor);
    const PathState sought = analysePath(path, t, {});
    ASSERT_EQ(played.marker, sought.marker) << t;
    ASSERT_EQ(played.root, sought.root) << t;
    ASSERT_EQ(played.turn_deg, sought.turn_deg) << t;
  }
}

TEST(PathAnalysis, OneAndTwoFixTracks) {
  const Path one(tableFrom("t,x,y\n0,1,2\n"), spline(SplineKind::Thesis));
  const PathState s1 = analysePath(one, 0.0, {});
  EXPECT_EQ(s1.root, glm::dvec3(1, 2, 0));
  EXPECT_EQ(s1.speed_m_s, 0.0);
  const Path two(tableFrom("t,x,y\n0,0,0\n10,0,5\n"), spline(SplineKind::Thesis));
  const PathState s2 = analysePath(two, 5.0, {});
  EXPECT_NEAR(s2.root.y, 2.5, 1e-9);
  EXPECT_NEAR(s2.heading_deg, 0.0, 1e-9);  // north
  EXPECT_NEAR(s2.speed_m_s, 0.5, 1e-9);
}

}  // namespace
}  // namespace sharksim

#include "TestFiles.h"
#include "core/path/DisplayOffset.h"
#include "core/track/TrackReader.h"

namespace sharksim {
namespace {

TEST(DisplayOffset, SineOfTheIndexUnderOneMetre) {
  EXPECT_DOUBLE_EQ(displayLift_m(0.0), 0.0);
  EXPECT_DOUBLE_EQ(displayLift_m(2.0), 0.3 * std::sin(2.0));
  double largest = 0.0;
  for (double m = 0; m < 100; m += 0.01) largest = std::max(largest, std::fabs(displayLift_m(m)));
  EXPECT_LT(largest, 1.0);
  EXPECT_GT(largest, 0.29);
  // Continuous between knots: no step larger than the slope allows.
  EXPECT_LT(std::fabs(displayLift_m(3.001) - displayLift_m(3.0)), 0.001);
}

// Every real file: each individual's path passes its knots, never runs backwards, and gives
// finite kinematics everywhere, including across the seals' multi-day gaps.
TEST(PathOnRealFiles, EveryIndividualOfEveryBundledFile) {
  for (const std::string name :
       {"sample_leopard_shark_auv.csv", "thesis_appendix_a.csv", "bearded_seal_argos_alaska.csv"}) {
    const TrackFile file = readTrackFile(testing::dataFile(name));
    for (std::size_t i = 0; i < file.individuals.size(); ++i) {
      const QcTable table =
          runQualityControl(file, i, qcOptionsForPreset("auto", file.coordinates));
      const Path path(table, SpaceCurveOptions{});
      TimeCurve::Cursor cursor;
      double previous = -1.0;
      const double step = (path.endTime_s() - path.startTime_s()) / 5000.0;
      for (double t = path.startTime_s(); t <= path.endTime_s(); t += step) {
        const PathState s = analysePath(path, t, {}, &cursor);
        ASSERT_TRUE(std::isfinite(s.root.x) && std::isfinite(s.root.y) &&
                    std::isfinite(s.speed_m_s))
            << name << " t=" << t;
        ASSERT_GE(s.distance_m, previous - 1e-9) << name << " t=" << t;
        previous = s.distance_m;
      }
      for (std::size_t k = 0; k < path.knotCount(); k += 97) {
        const Fix& f = table.fixes[path.knotRows()[k]];
        const PathState s = analysePath(path, table.t_s(path.knotRows()[k]), {});
        EXPECT_LT(glm::length(s.root - glm::dvec3(f.x_m, f.y_m, f.z_m)), 1e-3)
            << name << " knot " << k;
      }
    }
  }
}

}  // namespace
}  // namespace sharksim
