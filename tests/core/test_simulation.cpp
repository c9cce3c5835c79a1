// The clock-driven pipeline: frames equal the separate stages' results, seek equals play, the
// display lift applies only to flat data, and the playback clock's rules.
#include <gtest/gtest.h>

#include <cmath>

#include "PathFixtures.h"
#include "core/path/DisplayOffset.h"
#include "core/shark/SharkRig.h"
#include "core/sim/PlaybackClock.h"
#include "core/sim/Simulation.h"

namespace sharksim {
namespace {

const char* kFlatTrack = "t,x,y\n0,0,0\n10,6,0\n20,12,2\n30,16,8\n40,18,14\n50,24,18\n60,30,18\n";
const char* kDeepTrack = "t,x,y,z\n0,0,0,-2\n10,6,0,-2.5\n20,12,2,-3\n30,16,8,-3\n40,18,14,-2\n";

SimulationOptions smallMesh() {
  SimulationOptions options;
  options.mesh_vertices = 3000;
  return options;
}

TEST(Simulation, FrameMatchesTheStagesItComposes) {
  const QcTable table = testing::tableFrom(kDeepTrack);
  Simulation sim(table, smallMesh());
  EXPECT_DOUBLE_EQ(sim.startTime_s(), 0.0);
  EXPECT_DOUBLE_EQ(sim.endTime_s(), 40.0);
  EXPECT_FALSE(sim.liftsDisplay());
  const SimFrame& frame = sim.frameAt(17.0);
  const PathState expected = analysePath(sim.path(), 17.0, sim.analysisOptions());
  EXPECT_DOUBLE_EQ(frame.state.root.x, expected.root.x);
  EXPECT_DOUBLE_EQ(frame.state.speed_m_s, expected.speed_m_s);
  EXPECT_DOUBLE_EQ(frame.tail_beat_hz, sim.phases().frequency_hz(17.0));
  const glm::dmat4 placed = sharkModelToWorld(sim.skeleton(), expected);
  EXPECT_DOUBLE_EQ(frame.model_to_world[3][0], placed[3][0]);
  EXPECT_DOUBLE_EQ(frame.model_to_world[3][2], placed[3][2]);
  ASSERT_NE(frame.skinned, nullptr);
  EXPECT_EQ(frame.skinned->x_m.size(), sim.mesh().vertexCount());
  // The skinned shark stays about one body long: the root pivot within 0.3 L of the nose.
  float min_x = 1e9f, max_x = -1e9f;
  for (float x : frame.skinned->x_m) {
    min_x = std::min(min_x, x);
    max_x = std::max(max_x, x);
  }
  EXPECT_NEAR(max_x - min_x, 1.0, 0.08);
}

TEST(Simulation, SeekEqualsPlay) {
  const QcTable table = testing::tableFrom(kFlatTrack);
  Simulation played(table, smallMesh());
  for (double t = 0.0; t < 33.0; t += 1.0 / 60.0) played.frameAt(t);
  const SimFrame a = played.frameAt(33.0);
  const std::vector<float> xs(a.skinned->x_m.begin(), a.skinned->x_m.end());
  Simulation seeked(table, smallMesh());
  const SimFrame& b = seeked.frameAt(33.0);
  EXPECT_DOUBLE_EQ(a.state.root.y, b.state.root.y);
  EXPECT_DOUBLE_EQ(tailLateral_deg(a.pose), tailLateral_deg(b.pose));
  for (std::size_t i = 0; i < xs.size(); i += 97) EXPECT_FLOAT_EQ(xs[i], b.skinned->x_m[i]);
}

TEST(Simulation, LiftsOnlyFlatData) {
  const QcTable flat = testing::tableFrom(kFlatTrack);
  EXPECT_TRUE(tableIsFlat(flat));
  Simulation sim(flat, smallMesh());
  ASSERT_TRUE(sim.liftsDisplay());
  const SimFrame& frame = sim.frameAt(25.0);
  EXPECT_NEAR(frame.display_lift_m, displayLift_m(frame.state.marker), 1e-12);
  EXPECT_GT(std::fabs(frame.display_lift_m), 0.01);
  // The lift moves the drawn shark, never the path analysis.
  EXPECT_DOUBLE_EQ(frame.state.root.z, 0.0);
  EXPECT_NEAR(frame.model_to_world[3][2] - sharkModelToWorld(sim.skeleton(), frame.state)[3][2],
              frame.display_lift_m, 1e-12);
  SimulationOptions off = smallMesh();
  off.lift = DisplayLift::Off;
  Simulation unlifted(flat, off);
  EXPECT_EQ(unlifted.frameAt(25.0).display_lift_m, 0.0);
  EXPECT_FALSE(tableIsFlat(testing::tableFrom(kDeepTrack)));
}

TEST(PlaybackClock, AdvancesAtItsRateAndStopsAtTheEnd) {
  PlaybackClock clock(10.0, 20.0);
  EXPECT_DOUBLE_EQ(clock.advance(1.0), 10.0);  // paused: time stands
  clock.play();
  clock.setRate(2.0);
  EXPECT_DOUBLE_EQ(clock.advance(1.5), 13.0);
  EXPECT_DOUBLE_EQ(clock.advance(100.0), 20.0);
  EXPECT_FALSE(clock.playing());
  clock.play();  // at the end: from the start again
  EXPECT_DOUBLE_EQ(clock.time_s(), 10.0);
  clock.step(-5.0);
  EXPECT_DOUBLE_EQ(clock.time_s(), 10.0);
  EXPECT_FALSE(clock.playing());
  clock.seek(15.5);
  EXPECT_DOUBLE_EQ(clock.time_s(), 15.5);
  clock.seek(std::nan(""));
  EXPECT_DOUBLE_EQ(clock.time_s(), 15.5);
}

TEST(PlaybackClock, RateLadderFromQuarterToThousand) {
  PlaybackClock clock(0.0, 1.0);
  clock.setRate(0.01);
  EXPECT_DOUBLE_EQ(clock.rate(), 0.25);
  clock.slower();
  EXPECT_DOUBLE_EQ(clock.rate(), 0.25);
  const double ladder[] = {0.5, 1, 2, 5, 10, 20, 50, 100, 200, 500, 1000, 1000};
  for (double expected : ladder) {
    clock.faster();
    EXPECT_DOUBLE_EQ(clock.rate(), expected);
  }
  clock.setRate(3.0);
  clock.slower();
  EXPECT_DOUBLE_EQ(clock.rate(), 2.0);
  clock.setRate(1e6);
  EXPECT_DOUBLE_EQ(clock.rate(), 1000.0);  // a 1 s track plays in 10 s at x0.1: x1000 is enough
}

constexpr double kSealTrack_s = 290.0 * 86400.0;              // 2.5e7 s
constexpr double kAlbatrossTrack_s = 3.0 * 365.25 * 86400.0;  // 9.5e7 s

TEST(PlaybackClock, TheLadderReachesARateThatPlaysTheTrackInTenSeconds) {
  const std::vector<double> seal = PlaybackClock::rateLadder(kSealTrack_s);
  EXPECT_DOUBLE_EQ(seal.back(), 5e6);                     // 5.0 s of play
  EXPECT_GT(kSealTrack_s / seal[seal.size() - 2], 10.0);  // x2,000,000: 12.5 s, not enough
  EXPECT_EQ(seal.size(), 23u);                            // 0.25, 0.5, then 1-2-5 from 1 to 5e6
  EXPECT_DOUBLE_EQ(PlaybackClock::rateLadder(kAlbatrossTrack_s).back(), 1e7);  // 9.5 s
  EXPECT_DOUBLE_EQ(PlaybackClock::rateLadder(2096.7).back(), 1000.0);  // the sample, as before
  EXPECT_DOUBLE_EQ(PlaybackClock::rateLadder(1e7).back(), 1e6);        // exactly 10 s
  PlaybackClock clock(0.0, kSealTrack_s);
  clock.setRate(1e9);
  EXPECT_DOUBLE_EQ(clock.rate(), 5e6);
  clock.slower();
  EXPECT_DOUBLE_EQ(clock.rate(), 2e6);
  clock.play();
  EXPECT_DOUBLE_EQ(clock.advance(10.0), 2e7);  // 10 wall seconds at x2,000,000
  clock.faster();
  EXPECT_DOUBLE_EQ(clock.advance(2.0), kSealTrack_s);  // 1e7 more would pass the end
  EXPECT_FALSE(clock.playing());
}

TEST(PlaybackClock, FitPlaysTheWholeTrackInAMinute) {
  PlaybackClock clock(1000.0, 1000.0 + kSealTrack_s);
  clock.setFit();
  EXPECT_TRUE(clock.fitting());
  EXPECT_DOUBLE_EQ(clock.rate(), kSealTrack_s / 60.0);  // x417,600
  clock.play();
  EXPECT_DOUBLE_EQ(clock.advance(15.0), 1000.0 + kSealTrack_s / 4.0);
  EXPECT_DOUBLE_EQ(clock.advance(30.0), 1000.0 + kSealTrack_s * 0.75);
  EXPECT_TRUE(clock.playing());
  EXPECT_DOUBLE_EQ(clock.advance(15.0), 1000.0 + kSealTrack_s);
  EXPECT_FALSE(clock.playing());
  // A new range keeps fitting it.
  clock.setRange(0.0, 600.0);
  EXPECT_DOUBLE_EQ(clock.rate(), 10.0);
  clock.setRange(0.0, 3.0);
  EXPECT_DOUBLE_EQ(clock.rate(), 0.25);  // never slower than the ladder's bottom
  // From fit, faster and slower step to the ladder's neighbours of the fit rate, and stop
  // fitting.
  clock.setRange(0.0, kSealTrack_s);
  clock.faster();
  EXPECT_FALSE(clock.fitting());
  EXPECT_DOUBLE_EQ(clock.rate(), 5e5);
  clock.setFit();
  clock.slower();
  EXPECT_DOUBLE_EQ(clock.rate(), 2e5);
  clock.setFit();
  clock.setRate(20.0);
  EXPECT_FALSE(clock.fitting());
  EXPECT_DOUBLE_EQ(clock.rate(), 20.0);
}

TEST(PlaybackClock, LongTracksOpenAtFit) {
  EXPECT_TRUE(PlaybackClock::opensAtFit(kSealTrack_s, 1.0));
  EXPECT_TRUE(PlaybackClock::opensAtFit(kSealTrack_s, 1000.0));  // still 290 min
  EXPECT_FALSE(PlaybackClock::opensAtFit(kSealTrack_s, 1e4));    // 42 min: the user's choice
  EXPECT_FALSE(PlaybackClock::opensAtFit(2096.7, 1.0));          // the sample keeps x1
  EXPECT_FALSE(PlaybackClock::opensAtFit(2096.7, 0.25));         // and a slower choice too
  EXPECT_TRUE(PlaybackClock::opensAtFit(7200.0, 1.0));           // a 2-hour track
  EXPECT_FALSE(PlaybackClock::opensAtFit(7200.0, 2.0));
}

}  // namespace
}  // namespace sharksim
