#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <sstream>

#include "PathFixtures.h"
#include "core/shark/Locomotion.h"
#include "core/shark/LocomotionColumns.h"
#include "core/track/CsvReader.h"
#include "core/track/QualityControl.h"

namespace sharksim {
namespace {

constexpr double kPi = 3.14159265358979323846;

using testing::pathFrom;

// Straight along x: `slow` m/s for the first half, `fast` for the second, a fix every 2 s; z
// climbs at `climb` m/s of the speed's share (0 = level).
std::string straight(double slow, double fast, double duration_s, double climb_fraction = 0.0) {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y,z\n";
  double d = 0.0;
  for (double t = 0.0; t <= duration_s + 1e-9; t += 2.0) {
    const double horizontal = std::sqrt(1.0 - climb_fraction * climb_fraction);
    s << t << "," << d * horizontal << ",0," << d * climb_fraction << "\n";
    d += 2.0 * (t < 0.5 * duration_s - 1e-9 ? slow : fast);
  }
  return s.str();
}

// Counter-clockwise (left) or clockwise (right) circle of radius r at speed v.
std::string circle(double r, double v, bool left, int n = 80, double step = 0.3) {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y\n";
  for (int i = 0; i < n; ++i) {
    const double angle = i * step / r;
    s << i * step / v << "," << r * std::cos(angle) << "," << (left ? 1 : -1) * r * std::sin(angle)
      << "\n";
  }
  return s.str();
}

LocomotionOptions optionsFor(double length_m, HarmonicMode mode = HarmonicMode::B) {
  LocomotionOptions o;
  o.body_length_m = length_m;
  o.harmonics = mode;
  return o;
}

PathState straightState() {
  return PathState{};
}

// Lateral displacement of the tail tip from the root's line, of L, by exact forward kinematics
// of the tail chain (ten 0.1 L bones, root at 0.3 L).
double tailTip_bl(const SharkPose& pose) {
  double angle = 0.0, y = 0.0;
  for (int p = 3; p < kSpineBoneCount; ++p) {
    angle += pose.lateral_deg[p] * kPi / 180.0;
    y += 0.1 * std::sin(angle);
  }
  return y;
}

TEST(Locomotion, SizeClassFromBodyLength) {
  EXPECT_EQ(sizeClassForLength(0.30), SizeClass::Small);
  EXPECT_EQ(sizeClassForLength(0.60), SizeClass::Small);
  EXPECT_EQ(sizeClassForLength(0.605), SizeClass::Small);  // the gap belongs to the smaller
  EXPECT_EQ(sizeClassForLength(0.61), SizeClass::Medium);
  EXPECT_EQ(sizeClassForLength(0.90), SizeClass::Medium);
  EXPECT_EQ(sizeClassForLength(0.91), SizeClass::Large);
  EXPECT_EQ(sizeClassForLength(1.21), SizeClass::Large);
  EXPECT_EQ(sizeClassForLength(0.10), SizeClass::Small);  // outside: the nearest class
  EXPECT_EQ(sizeClassForLength(1.80), SizeClass::Large);
}

TEST(Locomotion, FrequencyStaysInTable41AndRisesWithSpeed) {
  for (SizeClass size : {SizeClass::Small, SizeClass::Medium, SizeClass::Large}) {
    const TailBeatRange r = tailBeatRange(size);
    double previous = 0.0;
    for (double v = 0.0; v <= 3.0; v += 0.01) {
      const double f = tailBeatFrequency_hz(v, size);
      EXPECT_GE(f, r.f_min_hz);
      EXPECT_LE(f, r.f_max_hz);
      EXPECT_GE(f, previous);
      previous = f;
    }
    EXPECT_DOUBLE_EQ(tailBeatFrequency_hz(0.05, size), r.f_min_hz);  // clamped below 20 cm/s
    EXPECT_DOUBLE_EQ(tailBeatFrequency_hz(0.20, size), r.f_min_hz);
    EXPECT_NEAR(tailBeatFrequency_hz(0.60, size), 0.5 * (r.f_min_hz + r.f_max_hz), 1e-12);
    EXPECT_DOUBLE_EQ(tailBeatFrequency_hz(1.00, size), r.f_max_hz);
    EXPECT_DOUBLE_EQ(tailBeatFrequency_hz(2.50, size), r.f_max_hz);  // clamped above 100 cm/s
  }
  EXPECT_DOUBLE_EQ(tailBeatRange(SizeClass::Small).f_max_hz, 2.25);
  EXPECT_DOUBLE_EQ(tailBeatRange(SizeClass::Large).f_min_hz, 0.75);
}

TEST(Locomotion, HarmonicModeNames) {
  for (const char* name : {"A", "B", "C", "D"})
    EXPECT_EQ(harmonicModeName(harmonicModeFromName(name)), name);
  EXPECT_EQ(harmonicModeFromName("d"), HarmonicMode::D);
  EXPECT_THROW(harmonicModeFromName("E"), std::invalid_argument);
}

TEST(Locomotion, TailAmplitudeAtMostOneFifthOfBodyLength) {
  for (double length : {0.35, 0.45, 0.75, 1.0, 1.2}) {
    for (HarmonicMode mode : {HarmonicMode::A, HarmonicMode::B, HarmonicMode::C, HarmonicMode::D}) {
      const Locomotion loco(optionsFor(length, mode));
      for (double speed : {0.1, 0.6, 1.5}) {
        SmoothedInputs in;
        in.speed_m_s = speed;
        double tip = 0.0;
        SharkPose pose;
        for (int j = 0; j < 256; ++j) {
          pose = loco.poseAt(straightState(), 2.0 * kPi * j / 256.0, in);
          tip = std::max(tip, std::fabs(tailTip_bl(pose)));
        }
        EXPECT_NEAR(pose.tail_amplitude_bl, 0.2 * pose.tail_beat_hz / 5.0, 1e-12);  // Bainbridge
        EXPECT_LE(pose.tail_amplitude_bl, 0.2);
        EXPECT_LE(tip, 0.2) << length << " " << harmonicModeName(mode);
        // The fundamental alone puts the tail tip where Eq. 4.7 says (linearised mapping).
        if (mode == HarmonicMode::D) {
          EXPECT_NEAR(tip, pose.tail_amplitude_bl, 0.05 * tip);
        }
        if (mode == HarmonicMode::B) {
          EXPECT_GT(tip, pose.tail_amplitude_bl);  // harmonics add
        }
      }
    }
  }
}

TEST(Locomotion, FrontThirdStronglyDamped) {
  for (HarmonicMode mode : {HarmonicMode::A, HarmonicMode::B, HarmonicMode::C, HarmonicMode::D}) {
    const Locomotion loco(optionsFor(1.0, mode));
    SmoothedInputs in;
    in.speed_m_s = 1.0;
    double front = 0.0, tail = 0.0;
    for (int j = 0; j < 256; ++j) {
      const SharkPose pose = loco.poseAt(straightState(), 2.0 * kPi * j / 256.0, in);
      for (int p = 0; p < 3; ++p) front = std::max(front, std::fabs(pose.lateral_deg[p]));
      for (int p = 7; p < 10; ++p) tail = std::max(tail, std::fabs(pose.lateral_deg[p]));
    }
    EXPECT_GT(tail, 1.0);
    EXPECT_LT(front, 0.3 * tail) << harmonicModeName(mode);
  }
}

// Harmonic content of one bone's lateral angle over a tail-beat cycle (DFT over the phase).
std::array<double, 6> harmonics(const Locomotion& loco, int bone, double speed) {
  SmoothedInputs in;
  in.speed_m_s = speed;
  constexpr int kN = 64;
  std::array<std::complex<double>, 6> sum{};
  for (int j = 0; j < kN; ++j) {
    const double phase = 2.0 * kPi * j / kN;
    const double v = loco.poseAt(straightState(), phase, in).lateral_deg[bone];
    for (int h = 0; h < 6; ++h) sum[h] += v * std::polar(1.0, -h * phase);
  }
  std::array<double, 6> out{};
  for (int h = 0; h < 6; ++h) out[h] = std::abs(sum[h]) * 2.0 / kN;
  return out;
}

TEST(Locomotion, HarmonicModesDifferAsSpecified) {
  auto unlimited = [](HarmonicMode mode) {
    LocomotionOptions o = optionsFor(1.0, mode);
    o.max_bend_deg = 90.0;  // no limiting: exact Fourier content
    return Locomotion(o);
  };
  const double speed = 0.8;
  for (int bone = 0; bone < kSpineBoneCount; ++bone) {
    const auto d = harmonics(unlimited(HarmonicMode::D), bone, speed);
    const auto b = harmonics(unlimited(HarmonicMode::B), bone, speed);
    const auto a = harmonics(unlimited(HarmonicMode::A), bone, speed);
    const auto c = harmonics(unlimited(HarmonicMode::C), bone, speed);
    ASSERT_GT(d[1], 0.0);
    for (int h = 2; h < 6; ++h) EXPECT_LT(d[h], 1e-9 * d[1]) << "D is a pure sinusoid";
    // Every mode shares the fundamental; A and C add harmonics 2-4 everywhere.
    for (const auto* m : {&a, &b, &c}) EXPECT_NEAR((*m)[1], d[1], 1e-9 * d[1]);
    for (int h = 2; h <= 4; ++h) {
      EXPECT_NEAR(a[h], d[1] / h, 1e-9 * d[1]) << "A: harmonic i at 1/i";
      EXPECT_NEAR(c[h], d[1], 1e-9 * d[1]) << "C: no reduction";
      // B: bones 7, 8, 9 (the last third) carry 2, 3, 4 harmonics; the rest none.
      const bool in_b = bone >= 7 && h <= bone - 5;
      EXPECT_NEAR(b[h], in_b ? d[1] / h : 0.0, 1e-9 * d[1]) << "B bone " << bone << " h " << h;
    }
    for (const auto* m : {&a, &b, &c}) EXPECT_LT((*m)[5], 1e-9 * d[1]);  // at most 4
  }
  // With the default limit, C still bends further than A on every tail bone.
  SmoothedInputs in;
  in.speed_m_s = speed;
  const Locomotion a(optionsFor(1.0, HarmonicMode::A)), c(optionsFor(1.0, HarmonicMode::C));
  std::array<double, kSpineBoneCount> max_a{}, max_c{};
  for (int j = 0; j < 256; ++j) {
    const double phase = 2.0 * kPi * j / 256.0;
    const SharkPose pa = a.poseAt(straightState(), phase, in),
                    pc = c.poseAt(straightState(), phase, in);
    for (int p = 0; p < kSpineBoneCount; ++p) {
      max_a[p] = std::max(max_a[p], std::fabs(pa.lateral_deg[p]));
      max_c[p] = std::max(max_c[p], std::fabs(pc.lateral_deg[p]));
    }
  }
  for (int p = 0; p < kSpineBoneCount; ++p) EXPECT_GT(max_c[p], max_a[p]) << p;
}

TEST(Locomotion, AxialTracesAFlatFigureEight) {
  const Locomotion loco(optionsFor(1.0, HarmonicMode::D));
  SmoothedInputs in;
  in.speed_m_s = 0.8;
  double lateral_max = 0.0, axial_max = 0.0;
  for (int j = 0; j < 256; ++j) {
    const SharkPose pose = loco.poseAt(straightState(), 2.0 * kPi * j / 256.0, in);
    lateral_max = std::max(lateral_max, std::fabs(pose.lateral_deg[9]));
    axial_max = std::max(axial_max, std::fabs(pose.axial_deg[9]));
  }
  EXPECT_NEAR(axial_max, 0.15 * lateral_max, 0.01 * lateral_max);
  const auto axial_h = [&](int h) {
    std::complex<double> sum = 0.0;
    for (int j = 0; j < 64; ++j) {
      const double phase = 2.0 * kPi * j / 64.0;
      sum += loco.poseAt(straightState(), phase, in).axial_deg[9] * std::polar(1.0, -h * phase);
    }
    return std::abs(sum) / 32.0;
  };
  EXPECT_LT(axial_h(1), 1e-9);  // twice the lateral frequency: a figure eight, not an oval
  EXPECT_NEAR(axial_h(2), axial_max, 1e-4 * axial_max);
}

TEST(Locomotion, PitchFromSpeed) {
  const Locomotion loco(optionsFor(1.0));
  EXPECT_DOUBLE_EQ(loco.speedPitch_deg(0.5), 11.0);
  EXPECT_DOUBLE_EQ(loco.speedPitch_deg(2.0), 0.6);
  EXPECT_DOUBLE_EQ(loco.speedPitch_deg(0.2), 11.0);  // level beyond
  EXPECT_DOUBLE_EQ(loco.speedPitch_deg(3.0), 0.6);
  EXPECT_NEAR(loco.speedPitch_deg(1.0), 11.0 - 10.4 / 3.0, 1e-12);
  const Locomotion half(optionsFor(0.5));  // in body lengths per second
  EXPECT_DOUBLE_EQ(half.speedPitch_deg(0.25), 11.0);
  EXPECT_DOUBLE_EQ(half.speedPitch_deg(1.0), 0.6);
  // And along holding paths at 0.5 and 2 L/s.
  PathAnalysisOptions analysis;
  for (double speed : {0.5, 2.0}) {
    const Path path = pathFrom(straight(speed, speed, 40.0));
    const PhaseTable phases(path, loco.options());
    const SharkPose pose = loco.poseAtTime(path, phases, analysis, 15.0);
    EXPECT_NEAR(pose.body_pitch_deg, speed < 1.0 ? 11.0 : 0.6, 1e-6);
  }
}

TEST(Locomotion, Table42InSteadyRisingHoldingSinking) {
  const Locomotion loco(optionsFor(1.0));
  PathAnalysisOptions analysis;
  struct Case {
    double climb_fraction, pitch_deg;
    FinAngles fins;
  };
  const double holding_pitch = loco.speedPitch_deg(1.0);  // 7.53: the speed line (docs)
  for (const Case& c : {Case{0.2, 22.0, {5, -35, -9}}, Case{0.0, holding_pitch, {-6, -23, -1}},
                        Case{-0.2, -11.0, {-12, -5, 10}}}) {
    // 1 L/s along the path, climbing at 0.2 m/s: beyond the full climb rate (0.1 m/s).
    const Path path = pathFrom(straight(1.0, 1.0, 40.0, c.climb_fraction));
    const PhaseTable phases(path, loco.options());
    for (double t : {10.0, 20.0, 30.0}) {
      const SharkPose pose = loco.poseAtTime(path, phases, analysis, t);
      EXPECT_NEAR(pose.body_pitch_deg, c.pitch_deg, 1e-6) << c.climb_fraction;
      EXPECT_NEAR(pose.pectoral.alpha_deg, c.fins.alpha_deg, 1e-9);
      EXPECT_NEAR(pose.pectoral.centre_deg, c.fins.centre_deg, 1e-9);
      EXPECT_NEAR(pose.pectoral.beta_deg, c.fins.beta_deg, 1e-9);
      EXPECT_EQ(pose.pelvic.centre_deg, pose.pectoral.centre_deg);  // parallel
    }
  }
  // Between the states the weight is continuous: no jump at the dead band or the full rate.
  double previous = loco.verticalWeight(-0.3);
  for (double climb = -0.3; climb <= 0.3; climb += 1e-4) {
    const double w = loco.verticalWeight(climb);
    EXPECT_LE(std::fabs(w - previous), 2e-3);
    EXPECT_GE(w, previous - 1e-15);
    previous = w;
  }
  EXPECT_EQ(loco.verticalWeight(0.015), 0.0);
  EXPECT_EQ(loco.verticalWeight(0.1), 1.0);
  EXPECT_EQ(loco.verticalWeight(-0.1), -1.0);
}

TEST(Locomotion, TurningBendsTowardTheTurnWithinTheMaxBend) {
  PathAnalysisOptions analysis;
  const Locomotion loco(optionsFor(1.0));
  for (bool left : {true, false}) {
    for (double radius : {3.0, 0.5}) {
      const Path path = pathFrom(circle(radius, 0.5, left));
      const PhaseTable phases(path, loco.options());
      std::array<double, kSpineBoneCount> mean{};
      int n = 0;
      double turn = 0.0;
      for (double t = 5.0; t < 35.0; t += 1.0 / 60.0, ++n) {
        const SharkPose pose = loco.poseAtTime(path, phases, analysis, t);
        turn += analysePath(path, t, analysis).turn_deg;
        for (int p = 0; p < kSpineBoneCount; ++p) {
          mean[p] += pose.lateral_deg[p];
          EXPECT_LE(std::fabs(pose.lateral_deg[p]), loco.options().max_bend_deg);
        }
      }
      turn /= n;
      // Inscribed angle over one 0.1 L bone: 0.1 L / (2 r) rad, negative left.
      const double expected = (left ? -1 : 1) * 0.1 / (2 * radius) * 180 / kPi;
      if (radius > 1.0) {
        EXPECT_NEAR(turn, expected, 0.02 * std::fabs(expected));
      }
      for (int p = 0; p < kSpineBoneCount; ++p) {
        mean[p] /= n;
        EXPECT_LT(left ? mean[p] : -mean[p], 0.0) << p;
        // On the gentle circle the mean is the spread turning angle (the beat averages out).
        if (radius > 1.0) {
          EXPECT_NEAR(mean[p], loco.options().turn_spread[p] * turn, 0.1 * std::fabs(turn)) << p;
        }
      }
    }
  }
}

TEST(Locomotion, TurnWindowMatchesTheCircleAndSpreadsACorner) {
  // On a circle the windowed turning angle is the path analysis's: 0.1 L / (2 r).
  const Path circle_path = pathFrom(circle(3.0, 0.5, false));
  for (double window : {0.5, 1.0, 2.0}) {
    LocomotionOptions o = optionsFor(1.0);
    o.turn_window_bl = window;
    for (double t = 5.0; t < 30.0; t += 1.3) {
      EXPECT_NEAR(smoothedInputs(circle_path, t, o).turn_deg, 0.1 / 6.0 * 180.0 / kPi, 0.02)
          << window << " " << t;
    }
  }
  // A right-angle corner on the thesis spline (tight at the knot): the windowed turn changes
  // far less from frame to frame than the path's own, and the body bends within its limits.
  std::string csv = "t,x,y\n";
  for (int i = 0; i <= 20; ++i) csv += std::to_string(2 * i) + "," + std::to_string(i) + ",0\n";
  for (int i = 1; i <= 20; ++i)
    csv += std::to_string(40 + 2 * i) + ",20," + std::to_string(-i) + "\n";
  const TrackFile file = readCsvText("corner.csv", csv, {});
  SpaceCurveOptions thesis;
  thesis.kind = SplineKind::Thesis;
  const Path corner(runQualityControl(file, 0, qcOptionsForPreset("none", file.coordinates)),
                    thesis);
  const LocomotionOptions o = optionsFor(1.0);
  const Locomotion loco(o);
  const PhaseTable phases(corner, o);
  PathAnalysisOptions analysis;
  double raw_step = 0.0, windowed_step = 0.0, raw_max = 0.0, windowed_max = 0.0;
  double previous_raw = 0.0, previous_windowed = 0.0, tail_max = 0.0;
  for (int frame = 30 * 60; frame < 50 * 60; ++frame) {
    const double t = frame / 60.0;
    const double raw = analysePath(corner, t, analysis).turn_deg;
    const double windowed = smoothedInputs(corner, t, o).turn_deg;
    if (frame > 30 * 60) {
      raw_step = std::max(raw_step, std::fabs(raw - previous_raw));
      windowed_step = std::max(windowed_step, std::fabs(windowed - previous_windowed));
    }
    raw_max = std::max(raw_max, std::fabs(raw));
    windowed_max = std::max(windowed_max, std::fabs(windowed));
    previous_raw = raw;
    previous_windowed = windowed;
    const SharkPose pose = loco.poseAtTime(corner, phases, analysis, t);
    for (int p = 0; p < kSpineBoneCount; ++p) EXPECT_LE(std::fabs(pose.lateral_deg[p]), 15.0);
    tail_max = std::max(tail_max, std::fabs(tailLateral_deg(pose)));
  }
  EXPECT_GT(raw_max, 3.0);  // the corner is sharp
  EXPECT_LT(windowed_step, 0.5 * raw_step);
  EXPECT_LT(windowed_max, raw_max);
  EXPECT_LT(tail_max, 7 * 15.0);
}

TEST(Locomotion, ColumnsForTheCli) {
  EXPECT_EQ(locomotionColumnsHeader(),
            "tail_beat_hz,tail_amplitude_bl,tail_lateral_deg,pitch_deg,pectoral_alpha_deg,"
            "pectoral_centre_deg,pectoral_beta_deg");
  SharkPose pose;
  pose.tail_beat_hz = 1.2;
  pose.tail_amplitude_bl = 0.048;
  pose.lateral_deg[3] = 1.5;
  pose.lateral_deg[9] = -0.25;
  pose.body_pitch_deg = -0.0001;
  pose.pectoral = {-6, -23, -1};
  std::string line = "t";
  appendLocomotionColumns(line, pose);
  EXPECT_EQ(line, "t,1.2000,0.0480,1.250,0.000,-6.000,-23.000,-1.000");
}

}  // namespace
}  // namespace sharksim
