// Locomotion through time: the phase table, continuity when the speed steps, and keyframes
// whose result at t depends on t alone (seek == play).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "PathFixtures.h"
#include "core/shark/KeyframeQueue.h"
#include "core/track/CsvReader.h"
#include "core/track/QualityControl.h"

namespace sharksim {
namespace {

constexpr double kPi = 3.14159265358979323846;

using testing::pathFrom;

// A fix every 2 s on a gentle arc of radius `r` (0: straight): `slow` m/s until half time,
// then `fast`: the speed steps at the middle fix.
std::string speedStep(double slow, double fast, double duration_s, double r = 0.0) {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y\n";
  double d = 0.0;
  for (double t = 0.0; t <= duration_s + 1e-9; t += 2.0) {
    if (r > 0.0)
      s << t << "," << r * std::sin(d / r) << "," << r * (1.0 - std::cos(d / r)) << "\n";
    else
      s << t << "," << d << ",0\n";
    d += 2.0 * (t < 0.5 * duration_s - 1e-9 ? slow : fast);
  }
  return s.str();
}

LocomotionOptions optionsFor(double length_m, HarmonicMode mode = HarmonicMode::B) {
  LocomotionOptions o;
  o.body_length_m = length_m;
  o.harmonics = mode;
  return o;
}

void expectSamePose(const SharkPose& a, const SharkPose& b, double t) {
  for (int p = 0; p < kSpineBoneCount; ++p) {
    EXPECT_NEAR(a.lateral_deg[p], b.lateral_deg[p], 1e-9) << t;
    EXPECT_NEAR(a.axial_deg[p], b.axial_deg[p], 1e-9) << t;
  }
  EXPECT_NEAR(a.body_pitch_deg, b.body_pitch_deg, 1e-9) << t;
  EXPECT_NEAR(a.pectoral.alpha_deg, b.pectoral.alpha_deg, 1e-9) << t;
  EXPECT_NEAR(a.pectoral.centre_deg, b.pectoral.centre_deg, 1e-9) << t;
  EXPECT_NEAR(a.pectoral.beta_deg, b.pectoral.beta_deg, 1e-9) << t;
  EXPECT_NEAR(a.tail_beat_hz, b.tail_beat_hz, 1e-9) << t;
  EXPECT_NEAR(a.tail_amplitude_bl, b.tail_amplitude_bl, 1e-9) << t;
  EXPECT_NEAR(a.phase_rad, b.phase_rad, 1e-9) << t;
}

TEST(PhaseTable, ContinuousAndTheIntegralOfTheFrequency) {
  for (PathTiming timing : {PathTiming::Distance, PathTiming::Marker}) {
    const Path path = pathFrom(speedStep(0.3, 1.2, 40.0), timing);
    const LocomotionOptions options = optionsFor(0.5);
    const PhaseTable phases(path, options);
    const SizeClass size = sizeClassForLength(0.5);
    // Rate: between samples 1 ms apart the phase advances by 2 pi f dt, never backwards.
    const double dt = 1e-3;
    double integral = phases.phase_rad(1.0);
    for (double t = 1.0; t < 39.0; t += dt) {
      const double step = phases.phase_rad(t + dt) - phases.phase_rad(t);
      ASSERT_GT(step, 0.0);
      EXPECT_NEAR(step, 2.0 * kPi * phases.frequency_hz(t + 0.5 * dt) * dt, 1e-6) << t;
      // And against the frequency of the smoothed speed itself (what the grid samples).
      const double f =
          tailBeatFrequency_hz(smoothedInputs(path, t + 0.5 * dt, options).speed_m_s, size);
      integral += 2.0 * kPi * f * dt;
    }
    EXPECT_NEAR(phases.phase_rad(39.0), integral, 2e-3 * integral);
    // No step where grid cells or blocks of 16 meet.
    for (double k = 1; k < 80; ++k) {
      const double t = k * phases.grid_s();
      EXPECT_NEAR(phases.phase_rad(t + 1e-9), phases.phase_rad(t - 1e-9), 1e-6) << t;
    }
    // Before the start and after the end: the end frequencies, continued.
    EXPECT_NEAR(phases.phase_rad(-1.0), -2.0 * kPi * phases.frequency_hz(0.0), 1e-9);
    EXPECT_NEAR(phases.phase_rad(50.0) - phases.phase_rad(45.0),
                2.0 * kPi * phases.frequency_hz(60.0) * 5.0, 1e-9);
    // A few bytes per second of track.
    EXPECT_LT(phases.memoryBytes(), 20.0 * 40.0 + 100.0);
  }
}

// Largest frame-to-frame change of bone p's lateral angle that the model allows: the beat at
// f_max with the largest rate of change of the shape, plus the amplitude following the fastest
// change of the smoothed speed.
struct Bounds {
  std::array<double, kSpineBoneCount> lateral_deg{};
};
Bounds frameBounds(const Locomotion& loco, double max_speed_change_m_s, double fps) {
  const TailBeatRange r = tailBeatRange(loco.sizeClass());
  Bounds b;
  auto extremes = [&](double speed, int p, double* value, double* slope) {
    SmoothedInputs in;
    in.speed_m_s = speed;
    constexpr int kN = 4096;
    *value = *slope = 0.0;
    double previous = loco.poseAt(PathState{}, 0.0, in).lateral_deg[p];
    for (int j = 1; j <= kN; ++j) {
      const double v = loco.poseAt(PathState{}, 2.0 * kPi * j / kN, in).lateral_deg[p];
      *value = std::max(*value, std::fabs(v));
      *slope = std::max(*slope, std::fabs(v - previous) / (2.0 * kPi / kN));
      previous = v;
    }
  };
  const double v_range_m_s = (r.v_max_cm_s - r.v_min_cm_s) / 100.0;
  const double window_s = loco.options().speed_window_s;
  for (int p = 0; p < kSpineBoneCount; ++p) {
    double a_max, d_max, a_min, d_min;
    extremes(r.v_max_cm_s / 100.0, p, &a_max, &d_max);
    extremes(r.v_min_cm_s / 100.0, p, &a_min, &d_min);
    // |d amplitude / dt| <= (A(f_max) - A(f_min)) / v_range x |d speed / dt|, and the window
    // mean changes by at most the speed's range over one window.
    const double amplitude_rate =
        (a_max - a_min) / v_range_m_s * std::min(max_speed_change_m_s, v_range_m_s) / window_s;
    b.lateral_deg[p] = 1.25 * (2.0 * kPi * r.f_max_hz * d_max + amplitude_rate) / fps + 1e-6;
  }
  return b;
}

TEST(Locomotion, NoJumpWhenTheSpeedSteps) {
  const double fps = 60.0;
  for (PathTiming timing : {PathTiming::Distance, PathTiming::Marker}) {
    for (double length : {0.5, 1.0}) {
      const Path path = pathFrom(speedStep(0.3, 1.2, 40.0), timing);
      const Locomotion loco(optionsFor(length));
      PathAnalysisOptions analysis;
      analysis.body_length_m = length;
      const PhaseTable phases(path, loco.options());
      double lo = 1e9, hi = 0.0;
      for (double t = 0.0; t <= 40.0; t += 0.01) {
        lo = std::min(lo, path.speedAt_m_s(t));
        hi = std::max(hi, path.speedAt_m_s(t));
      }
      const Bounds bounds = frameBounds(loco, hi - lo, fps);
      std::array<double, kSpineBoneCount> steady{}, change{};
      double pitch_step = 0.0, frequency_step = 0.0;
      TimeCurve::Cursor cursor;
      SharkPose previous = loco.poseAtTime(path, phases, analysis, 1.0, &cursor);
      for (int frame = 61; frame < 39 * 60; ++frame) {
        const double t = frame / fps;
        const SharkPose pose = loco.poseAtTime(path, phases, analysis, t, &cursor);
        for (int p = 0; p < kSpineBoneCount; ++p) {
          const double step = std::fabs(pose.lateral_deg[p] - previous.lateral_deg[p]);
          EXPECT_LE(step, bounds.lateral_deg[p]) << "bone " << p << " at " << t;
          // Around the step (the look-ahead window crosses 20 s) and in steady fast swimming.
          if (t > 18.5 && t < 21.0) change[p] = std::max(change[p], step);
          if (t > 25.0) steady[p] = std::max(steady[p], step);
        }
        pitch_step = std::max(pitch_step, std::fabs(pose.body_pitch_deg - previous.body_pitch_deg));
        frequency_step =
            std::max(frequency_step, std::fabs(pose.tail_beat_hz - previous.tail_beat_hz));
        previous = pose;
      }
      // Nothing spikes where the speed changes: the largest change there is of the order of
      // the steady beat's (the amplitude grows while the frequency does).
      for (int p = 3; p < kSpineBoneCount; ++p) EXPECT_LT(change[p], 1.5 * steady[p]) << p;
      // Pitch follows the window mean: 10.4 deg over 1.5 L/s, at most the speed range per window.
      EXPECT_LT(pitch_step, 10.4 / 1.5 / length * (hi - lo) / 0.5 / fps * 1.01 + 1e-9);
      const TailBeatRange r = tailBeatRange(loco.sizeClass());
      EXPECT_LT(frequency_step, (r.f_max_hz - r.f_min_hz) / 0.8 * (hi - lo) / 0.5 / fps * 1.01);
    }
  }
}

TEST(KeyframeQueue, SeekEqualsPlay) {
  const Path path = pathFrom(speedStep(0.3, 1.2, 40.0, 6.0));
  const Locomotion loco(optionsFor(0.5));
  PathAnalysisOptions analysis;
  analysis.body_length_m = 0.5;
  const PhaseTable phases(path, loco.options());
  KeyframeQueue played(loco, path, phases, analysis);
  std::vector<SharkPose> frames;
  const int count = 40 * 60;
  for (int frame = 0; frame <= count; ++frame) frames.push_back(played.poseAt(frame / 60.0));
  EXPECT_EQ(played.refills(), 1u);  // playing forward never refills
  EXPECT_EQ(played.keyframesPosed(), static_cast<std::uint64_t>(count + 3));  // one a frame
  // A fresh queue sought to a time shows that time's frame.
  for (int frame = 0; frame <= count; frame += 13) {
    KeyframeQueue sought(loco, path, phases, analysis);
    expectSamePose(sought.poseAt(frame / 60.0), frames[frame], frame / 60.0);
  }
  // One queue jumping about (back, far ahead, a little ahead) shows the same frames too.
  std::vector<int> order;
  for (int frame = 0; frame <= count; frame += 7) order.push_back(frame);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  KeyframeQueue jumping(loco, path, phases, analysis);
  for (int frame : order) {
    expectSamePose(jumping.poseAt(frame / 60.0), frames[frame], frame / 60.0);
    const int next = std::min(frame + 1, count);
    expectSamePose(jumping.poseAt(next / 60.0), frames[next], next / 60.0);
  }
  EXPECT_GT(jumping.refills(), order.size() / 2);
}

TEST(KeyframeQueue, InterpolatesTheFirstTwoKeyframes) {
  const Path path = pathFrom(speedStep(0.6, 0.6, 40.0));
  const Locomotion loco(optionsFor(1.0));
  PathAnalysisOptions analysis;
  const PhaseTable phases(path, loco.options());
  KeyframeQueue coarse(loco, path, phases, analysis, 0.05);
  // On a keyframe time the frame is the keyframe; halfway it is the mean of the two.
  const SharkPose k0 = loco.poseAtTime(path, phases, analysis, 10.0);
  const SharkPose k1 = loco.poseAtTime(path, phases, analysis, 10.05);
  expectSamePose(coarse.poseAt(10.0), k0, 10.0);
  const SharkPose half = coarse.poseAt(10.025);
  for (int p = 0; p < kSpineBoneCount; ++p)
    EXPECT_NEAR(half.lateral_deg[p], 0.5 * (k0.lateral_deg[p] + k1.lateral_deg[p]), 1e-9);
  // With the default interval, frames drawn at 144 Hz stay close to the pose of their own time.
  KeyframeQueue queue(loco, path, phases, analysis);
  double worst = 0.0;
  for (int frame = 1440; frame < 4320; ++frame) {
    const double t = frame / 144.0;
    const SharkPose a = queue.poseAt(t), b = loco.poseAtTime(path, phases, analysis, t);
    for (int p = 0; p < kSpineBoneCount; ++p)
      worst = std::max(worst, std::fabs(a.lateral_deg[p] - b.lateral_deg[p]));
  }
  EXPECT_LT(worst, 0.25);
  EXPECT_THROW(KeyframeQueue(loco, path, phases, analysis, 0.0), std::invalid_argument);
}

TEST(PhaseTable, DegeneratePaths) {
  const LocomotionOptions options = optionsFor(1.0);
  const Path empty;
  const PhaseTable none(empty, options);
  EXPECT_EQ(none.phase_rad(3.0), none.phase_rad(3.0));
  const Path one = pathFrom("t,x,y\n5,1,2\n");
  const PhaseTable single(one, options);
  // A shark that never moves still beats at f_min (speed clamped to 20 cm/s).
  EXPECT_NEAR(single.frequency_hz(5.0), 0.75, 1e-6);
  EXPECT_NEAR(single.phase_rad(7.0) - single.phase_rad(5.0), 2.0 * kPi * 0.75 * 2.0, 1e-6);
  const Locomotion loco(options);
  KeyframeQueue queue(loco, one, single, PathAnalysisOptions{});
  EXPECT_NEAR(queue.poseAt(6.0).tail_beat_hz, 0.75, 1e-9);
  EXPECT_EQ(queue.poseAt(std::nan("")).tail_beat_hz, 0.0);  // not a time: the rest pose
}

}  // namespace
}  // namespace sharksim
