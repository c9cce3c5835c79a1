// The drawn tail beat at fast playback: capped in wall-clock Hz, true at real speed, the true
// frequency still reported, and seek equals play at the same rate.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "PathFixtures.h"
#include "core/sim/BeatDisplay.h"
#include "core/sim/Simulation.h"

namespace sharksim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Two hours of fixes a minute apart at about 0.5 m/s, zigzagging so the speed and turn vary.
QcTable twoHourTrack() {
  std::ostringstream csv;
  csv << "t,x,y\n";
  for (int i = 0; i <= 120; ++i)
    csv << i * 60 << "," << i * 28.0 << "," << (i % 2 == 0 ? 0.0 : 9.0 + (i % 7)) << "\n";
  return testing::tableFrom(csv.str());
}

SimulationOptions smallMesh() {
  SimulationOptions options;
  options.mesh_vertices = 3000;
  return options;
}

TEST(BeatDisplay, ScaleKeepsTheShownBeatUnderTheCap) {
  EXPECT_DOUBLE_EQ(shownPhaseScale(1.0, 2.25), 1.0);  // real time is never slowed
  EXPECT_DOUBLE_EQ(shownPhaseScale(0.25, 2.25), 1.0);
  EXPECT_DOUBLE_EQ(shownPhaseScale(2.0, 1.2), 1.0);  // a large shark at x2: 2.4 Hz shown
  EXPECT_DOUBLE_EQ(shownPhaseScale(2.0, 2.25), 3.0 / 4.5);
  EXPECT_DOUBLE_EQ(shownPhaseScale(1000.0, 1.2), 3.0 / 1200.0);
  EXPECT_DOUBLE_EQ(shownPhaseScale(1000.0, 1.2, 4.0), 4.0 / 1200.0);
  EXPECT_DOUBLE_EQ(shownPhaseScale(std::nan(""), 1.2), 1.0);
}

TEST(BeatDisplay, AtX1000TheTailBeatsAtTheCapInWallTimeAndReportsTheTrueFrequency) {
  const QcTable table = twoHourTrack();
  Simulation sim(table, smallMesh());  // 1 m: the large class, f_max 1.2 Hz
  const double rate = 1000.0, wall_dt = 1.0 / 60.0;
  const FrameDisplay fast{rate};
  double previous = sim.frameAt(600.0, fast).pose.phase_rad;
  double fastest_hz = 0.0;
  for (double wall = wall_dt; wall < 5.0; wall += wall_dt) {
    const double t = 600.0 + wall * rate;
    const SimFrame& frame = sim.frameAt(t, fast);
    EXPECT_DOUBLE_EQ(frame.shown_phase_scale, 3.0 / 1200.0);
    EXPECT_DOUBLE_EQ(frame.tail_beat_hz, sim.phases().frequency_hz(t));  // the true one
    EXPECT_DOUBLE_EQ(frame.pose.tail_beat_hz,
                     sim.locomotion()
                         .poseAtTime(sim.path(), sim.phases(), sim.analysisOptions(), t)
                         .tail_beat_hz);
    const double shown_hz = (frame.pose.phase_rad - previous) / (2.0 * kPi) / wall_dt;
    fastest_hz = std::max(fastest_hz, shown_hz);
    EXPECT_GT(shown_hz, 0.0);
    previous = frame.pose.phase_rad;
  }
  EXPECT_LE(fastest_hz, kShownTailBeatCap_hz + 1e-6);
  // The true beat at this rate would be 1000 times the frequency: about 1000 Hz.
  EXPECT_GT(fastest_hz, 0.5 * kShownTailBeatCap_hz);
}

TEST(BeatDisplay, RealSpeedDrawsTheKeyframedPoseUnchanged) {
  const QcTable table = twoHourTrack();
  Simulation a(table, smallMesh()), b(table, smallMesh());
  for (double t = 100.0; t < 102.0; t += 1.0 / 60.0) {
    const SimFrame& plain = a.frameAt(t);
    const SimFrame& at_x1 = b.frameAt(t, FrameDisplay{1.0});
    EXPECT_EQ(at_x1.shown_phase_scale, 1.0);
    EXPECT_EQ(plain.pose.phase_rad, at_x1.pose.phase_rad);
    EXPECT_EQ(tailLateral_deg(plain.pose), tailLateral_deg(at_x1.pose));
  }
}

TEST(BeatDisplay, SeekEqualsPlayAtTheSameRate) {
  const QcTable table = twoHourTrack();
  const FrameDisplay fast{500.0};
  Simulation played(table, smallMesh());
  double t = 0.0;
  for (int frame = 0; frame < 600; ++frame, t += 500.0 / 60.0) played.frameAt(t, fast);
  const SimFrame a = played.frameAt(t, fast);
  const std::vector<float> xs(a.skinned->x_m.begin(), a.skinned->x_m.end());
  Simulation sought(table, smallMesh());
  const SimFrame& b = sought.frameAt(t, fast);
  EXPECT_EQ(a.pose.phase_rad, b.pose.phase_rad);
  for (int p = 0; p < kSpineBoneCount; ++p) EXPECT_EQ(a.pose.lateral_deg[p], b.pose.lateral_deg[p]);
  for (std::size_t i = 0; i < xs.size(); i += 97) EXPECT_EQ(xs[i], b.skinned->x_m[i]);
  // The drawn tail is still a beating tail: not the rest pose.
  EXPECT_GT(std::fabs(tailLateral_deg(b.pose)) + std::fabs(b.pose.lateral_deg[9]), 0.0);
}

}  // namespace
}  // namespace sharksim
