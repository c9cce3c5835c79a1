#include "core/shark/Locomotion.h"

#include <glm/vec3.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <complex>
#include <iterator>
#include <stdexcept>
#include "core/util/Angles.h"
#include "core/util/ParallelHalves.h"

namespace sharksim {
namespace {

constexpr double kDegPerRad = 180.0 / kPi;
constexpr std::size_t kBlock = 16;               // grid points per stored cumulative phase
constexpr std::size_t kMaxGridPoints = 1 << 23;  // caps the table near 70 MB on huge tracks

// Wilga & Lauder 2000 (thesis 2.2.5): body angle by speed, and at 1 L/s by behaviour.
constexpr double kPitchSlowDeg = 11.0, kPitchSlowBlS = 0.5;
constexpr double kPitchFastDeg = 0.6, kPitchFastBlS = 2.0;
constexpr double kPitchRisingDeg = 22.0, kPitchSinkingDeg = -11.0;
// Table 4.2 (Wilga & Lauder 2000), degrees hedral to the body.
constexpr FinAngles kFinRising{5.0, -35.0, -9.0};
constexpr FinAngles kFinHolding{-6.0, -23.0, -1.0};
constexpr FinAngles kFinSinking{-12.0, -5.0, 10.0};

// Joint positions along the body (of L from the snout) for ten 0.1 L bones with the root at
// 0.3 L: head bones pivot at their rear end, tail bones at their front end.
double pivot_bl(int bone) {
  return 0.1 * (bone < 3 ? bone + 1 : bone);
}
double middle_bl(int bone) {
  return 0.1 * bone + 0.05;
}

// Identity up to 80% of the limit, then a tanh that approaches it: C1, so a bend that reaches
// the limit bends smoothly instead of stopping dead, and never exceeds it.
double softLimit(double angle, double limit) {
  const double knee = 0.8 * limit, a = std::fabs(angle);
  if (a <= knee) return angle;
  return std::copysign(knee + (limit - knee) * std::tanh((a - knee) / (limit - knee)), angle);
}

double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3.0 - 2.0 * x);
}

FinAngles mix(const FinAngles& base, const FinAngles& to, double w) {
  return {base.alpha_deg + w * (to.alpha_deg - base.alpha_deg),
          base.centre_deg + w * (to.centre_deg - base.centre_deg),
          base.beta_deg + w * (to.beta_deg - base.beta_deg)};
}

// Mean path speed over [t1, t2]: continuous in both ends even where ds/dt steps.
double meanSpeed_m_s(const Path& path, double t1, double t2, TimeCurve::Cursor* cursor) {
  return (path.distanceAt_m(t2, cursor) - path.distanceAt_m(t1, cursor)) / (t2 - t1);
}

// Integral of f over [a, b] from f at a, a + h/4, the middle, a + 3h/4 and b, and the
// one-panel Simpson estimate `whole`: halves until two panels agree with one to 1e-5 cycles
// (Richardson-corrected).
template <class F>
double adaptiveSimpson(F& f, double a, double b, const double (&v)[5], double whole, int depth) {
  const double h = b - a;
  const double left = (v[0] + 4.0 * v[1] + v[2]) * h / 12.0;
  const double right = (v[2] + 4.0 * v[3] + v[4]) * h / 12.0;
  const double error = left + right - whole;
  // A non-finite integrand cannot be refined: halving it only multiplies the work.
  if (depth <= 0 || !(std::fabs(error) > 15e-5)) return left + right + error / 15.0;
  const double m = 0.5 * (a + b);
  const double lv[5] = {v[0], f(a + 0.125 * h), v[1], f(a + 0.375 * h), v[2]};
  const double rv[5] = {v[2], f(m + 0.125 * h), v[3], f(m + 0.375 * h), v[4]};
  return adaptiveSimpson(f, a, m, lv, left, depth - 1) +
         adaptiveSimpson(f, m, b, rv, right, depth - 1);
}

}  // namespace

SizeClass sizeClassForLength(double body_length_m) {
  const double cm = body_length_m * 100.0;
  if (cm < 61.0) return SizeClass::Small;
  if (cm < 91.0) return SizeClass::Medium;
  return SizeClass::Large;
}

TailBeatRange tailBeatRange(SizeClass size) {
  static constexpr TailBeatRange kTable41[3] = {
      {1.25, 2.25, 20.0, 100.0}, {1.00, 1.75, 20.0, 100.0}, {0.75, 1.20, 20.0, 100.0}};
  return kTable41[static_cast<int>(size)];
}

double tailBeatFrequency_hz(double speed_m_s, SizeClass size) {
  const TailBeatRange r = tailBeatRange(size);
  const double v = std::clamp(speed_m_s * 100.0, r.v_min_cm_s, r.v_max_cm_s);
  return r.f_min_hz +
         (r.f_max_hz - r.f_min_hz) * (v - r.v_min_cm_s) / (r.v_max_cm_s - r.v_min_cm_s);
}

HarmonicMode harmonicModeFromName(const std::string& name) {
  const char c =
      name.size() == 1 ? static_cast<char>(std::toupper(static_cast<unsigned char>(name[0]))) : '?';
  if (c < 'A' || c > 'D')
    throw std::invalid_argument("harmonic mode must be A, B, C or D, not '" + name + "'");
  return static_cast<HarmonicMode>(c - 'A');
}

std::string harmonicModeName(HarmonicMode mode) {
  return std::string(1, static_cast<char>('A' + static_cast<int>(mode)));
}

double tailLateral_deg(const SharkPose& pose) {
  double sum = 0.0;
  for (int p = 3; p < kSpineBoneCount; ++p) sum += pose.lateral_deg[p];
  return sum;
}

SmoothedInputs smoothedInputs(const Path& path, double t_s, const LocomotionOptions& options,
                              TimeCurve::Cursor cursor) {
  // All the times lie within a few seconds: one cursor walks to them all.
  const double ahead = t_s + options.lookahead_s;
  const double half_v = 0.5 * options.speed_window_s, half_c = 0.5 * options.climb_window_s;
  SmoothedInputs in;
  in.speed_m_s = meanSpeed_m_s(path, ahead - half_v, ahead + half_v, &cursor);
  const double s1 = path.distanceAt_m(ahead - half_c, &cursor);
  const double s2 = path.distanceAt_m(ahead + half_c, &cursor);
  std::size_t segment = cursor.segment;
  const double z1 = path.locate(s1, &segment).position.z;
  in.climb_m_s = (path.locate(s2, &segment).position.z - z1) / options.climb_window_s;
  if (options.turn_window_bl > 0.0) {
    // Heading change of four chords spanning the window (chords of positions, like the path
    // analysis's own turning angle, so it moves continuously even through a corner of the
    // path), over the 3/4 window between the first and the last chord's middles, scaled to
    // one 0.1 L bone and halved as an inscribed angle is. Two chords nearly about (a reversal
    // at a resting fix, where left and right are arbitrary) fade out instead of flipping.
    const double length = options.body_length_m, window = options.turn_window_bl * length;
    const double from =
        path.distanceAt_m(t_s, &cursor) + (0.35 - 0.5 * options.turn_window_bl) * length;
    glm::dvec3 point = path.locate(from, &segment).position, chord(0.0);
    double heading_change = 0.0;
    for (int j = 1; j <= 4; ++j) {
      const glm::dvec3 next = path.locate(from + 0.25 * j * window, &segment).position;
      const glm::dvec3 c = next - point;
      point = next;
      if (c.x == 0.0 && c.y == 0.0) continue;  // standing still, or straight up or down
      if (chord.x != 0.0 || chord.y != 0.0) {
        const double angle =
            -std::atan2(chord.x * c.y - chord.y * c.x, chord.x * c.x + chord.y * c.y);  // right +
        heading_change += angle * smoothstep((kPi - std::fabs(angle)) / (kPi / 3.0));
      }
      chord = c;
    }
    in.turn_deg = heading_change * 0.1 / (1.5 * options.turn_window_bl) * kDegPerRad;
  }
  return in;
}

PhaseTable::PhaseTable(const Path& path, const LocomotionOptions& options, double grid_s) {
  if (!(grid_s > 0.0)) throw std::invalid_argument("phase grid must be positive");
  t0_s_ = path.startTime_s();
  const double duration = path.endTime_s() - t0_s_;
  grid_s_ = std::max(grid_s, duration / static_cast<double>(kMaxGridPoints - 1));
  const auto n = static_cast<std::size_t>(std::ceil(duration / grid_s_)) + 1;
  const SizeClass size = sizeClassForLength(options.body_length_m);
  const double ahead = options.lookahead_s, half = 0.5 * options.speed_window_s;
  f_hz_.resize(n);
  cell_rad_.resize(n - 1);
  // Frequency at grid point k, and the cell's integral of 2 pi f by adaptive Simpson: the
  // frequency is smooth but for kinks where the window meets a step in speed or the speed
  // clamps, and only the cells holding one are split. The first level samples quarter cells;
  // when the window spans whole quarters, its ends fall on that lattice too and distances are
  // shared between points and cells (4 path look-ups per cell instead of 10). Cells are
  // independent: long tracks use two threads, each with its own cursor.
  const double quarter = 0.25 * grid_s_, reach = half / quarter;
  const auto lattice_reach = static_cast<long long>(std::lround(reach));
  const bool on_lattice = std::fabs(reach - lattice_reach) < 1e-9 && lattice_reach < 29;
  auto fill = [&](std::size_t from, std::size_t to) {
    TimeCurve::Cursor cursor;
    auto f = [&](double t) {
      return tailBeatFrequency_hz(meanSpeed_m_s(path, t + ahead - half, t + ahead + half, &cursor),
                                  size);
    };
    long long keys[64];
    double distances[64];
    std::fill(std::begin(keys), std::end(keys), -1);
    auto distance = [&](long long j) {  // s at lattice point j; j >= 0 once shifted
      const std::size_t slot = static_cast<std::size_t>(j) % 64;
      if (keys[slot] != j) {
        keys[slot] = j;
        distances[slot] = path.distanceAt_m(
            t0_s_ + ahead + static_cast<double>(j - lattice_reach) * quarter, &cursor);
      }
      return distances[slot];
    };
    auto quarterF = [&](std::size_t k, int i) {  // f at t_k + i quarters
      if (!on_lattice) return f(t0_s_ + (static_cast<double>(k) + 0.25 * i) * grid_s_);
      const long long j = 4 * static_cast<long long>(k) + i + lattice_reach;
      return tailBeatFrequency_hz(
          (distance(j + lattice_reach) - distance(j - lattice_reach)) / (2.0 * half), size);
    };
    double f0 = quarterF(from, 0);
    for (std::size_t k = from; k < to; ++k) {
      f_hz_[k] = static_cast<float>(f0);
      if (k + 1 == n) break;
      const double t = t0_s_ + static_cast<double>(k) * grid_s_;
      const double v[5] = {f0, quarterF(k, 1), quarterF(k, 2), quarterF(k, 3), quarterF(k, 4)};
      const double whole = (v[0] + 4.0 * v[2] + v[4]) * grid_s_ / 6.0;
      cell_rad_[k] =
          static_cast<float>(2.0 * kPi * adaptiveSimpson(f, t, t + grid_s_, v, whole, 8));
      f0 = v[4];
    }
  };
  forRangeInTwoHalves(n, 100000, fill);
  // The same sum, in the same order, that cellStart_rad() continues: bit-identical phases at
  // block boundaries whichever way a time is reached.
  block_rad_.resize((n + kBlock - 1) / kBlock);
  double phase = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (k % kBlock == 0) block_rad_[k / kBlock] = phase;
    if (k + 1 < n) phase += cell_rad_[k];
  }
}

double PhaseTable::cellStart_rad(std::size_t k) const {
  double phase = block_rad_[k / kBlock];
  for (std::size_t j = k - k % kBlock; j < k; ++j) phase += cell_rad_[j];
  return phase;
}

double PhaseTable::phase_rad(double t_s) const {
  if (f_hz_.empty()) return 0.0;
  const double x = (t_s - t0_s_) / grid_s_;
  if (!(x > 0.0)) return 2.0 * kPi * f_hz_.front() * (t_s - t0_s_);
  const std::size_t last = f_hz_.size() - 1;
  const double cell = std::floor(x);
  if (cell >= static_cast<double>(last)) {
    const double t_last = t0_s_ + static_cast<double>(last) * grid_s_;
    return cellStart_rad(last) + 2.0 * kPi * f_hz_[last] * (t_s - t_last);
  }
  // Cubic Hermite through the cell's ends with slopes 2 pi f there: C1 across cells, exact at
  // every grid point.
  const auto k = static_cast<std::size_t>(cell);
  const double u = x - cell, u2 = u * u, u3 = u2 * u;
  const double rise = cell_rad_[k];
  const double m0 = 2.0 * kPi * grid_s_ * f_hz_[k], m1 = 2.0 * kPi * grid_s_ * f_hz_[k + 1];
  return cellStart_rad(k) + (3.0 * u2 - 2.0 * u3) * rise + (u3 - 2.0 * u2 + u) * m0 +
         (u3 - u2) * m1;
}

double PhaseTable::frequency_hz(double t_s) const {
  if (f_hz_.empty()) return 0.0;
  const double x = (t_s - t0_s_) / grid_s_;
  if (!(x > 0.0)) return f_hz_.front();
  const std::size_t last = f_hz_.size() - 1;
  const double cell = std::floor(x);
  if (cell >= static_cast<double>(last)) return f_hz_[last];
  // The derivative of phase_rad()'s Hermite cubic, over 2 pi.
  const auto k = static_cast<std::size_t>(cell);
  const double u = x - cell, u2 = u * u;
  const double mean_hz = cell_rad_[k] / (2.0 * kPi * grid_s_);
  return 6.0 * (u - u2) * mean_hz + (3.0 * u2 - 4.0 * u + 1.0) * f_hz_[k] +
         (3.0 * u2 - 2.0 * u) * f_hz_[k + 1];
}

std::size_t PhaseTable::memoryBytes() const {
  return sizeof(*this) + (f_hz_.capacity() + cell_rad_.capacity()) * sizeof(float) +
         block_rad_.capacity() * sizeof(double);
}

Locomotion::Locomotion(const LocomotionOptions& options)
    : options_(options), size_(sizeClassForLength(options.body_length_m)) {
  if (!(options.body_length_m > 0.0)) throw std::invalid_argument("body length must be positive");
  if (!(options.wavelength_bl > 0.0)) throw std::invalid_argument("wavelength must be positive");
  if (!(options.max_bend_deg > 0.0) || !(options.max_turn_bend_deg > 0.0))
    throw std::invalid_argument("max bends must be positive");
  if (!(options.speed_window_s > 0.0) || !(options.climb_window_s > 0.0))
    throw std::invalid_argument("smoothing windows must be positive");
  if (!(options.full_climb_m_s > options.vertical_dead_band_m_s))
    throw std::invalid_argument("full climb rate must exceed the dead band");
  const double damping = options.front_damping, tail_middle = middle_bl(kSpineBoneCount - 1);
  // Joint amplitude envelope: flat and damped over the front third (subcarangiform), then
  // rising linearly to the tail (Donley & Shadwick 2003).
  std::complex<double> tip(0.0, 0.0);
  for (int p = 0; p < kSpineBoneCount; ++p) {
    const double x = middle_bl(p);
    envelope_[p] = x < 1.0 / 3.0
                       ? damping
                       : damping + (1.0 - damping) * (x - 1.0 / 3.0) / (tail_middle - 1.0 / 3.0);
    // Travelling wave toward the tail: harmonic i lags by i x 2 pi x / lambda.
    const double lag_rad = 2.0 * kPi * pivot_bl(p) / options.wavelength_bl;
    cos_lag_[p] = std::cos(lag_rad);
    sin_lag_[p] = std::sin(lag_rad);
    switch (options.harmonics) {
      case HarmonicMode::A:
      case HarmonicMode::C:
        harmonic_count_[p] = 4;
        break;
      case HarmonicMode::B:  // bones 7, 8, 9 lie in the last third: 2, 3, 4 harmonics
        harmonic_count_[p] = std::clamp(p - 5, 1, 4);
        break;
      case HarmonicMode::D:
        harmonic_count_[p] = 1;
        break;
    }
    // Linearised tail-tip displacement of the fundamental: each tail joint's angle times its
    // lever arm to the tip, with its phase.
    if (p >= 3) tip += (1.0 - pivot_bl(p)) * envelope_[p] * std::polar(1.0, -lag_rad);
  }
  tail_joint_rad_per_bl_ = 1.0 / std::abs(tip);
}

double Locomotion::tailAmplitude_bl(double frequency_hz) const {
  // phi_min and phi_max are Bainbridge's line through the origin (0.2 L at 5 Hz) at the class's
  // f_min and f_max, so Eq. 4.7 is that line within the class and level outside it.
  const TailBeatRange r = tailBeatRange(size_);
  const double phi_min = options_.amplitude_at_5hz_bl * r.f_min_hz / 5.0;
  const double phi_max = options_.amplitude_at_5hz_bl * r.f_max_hz / 5.0;
  const double f = std::clamp(frequency_hz, r.f_min_hz, r.f_max_hz);
  return phi_min + (phi_max - phi_min) * (f - r.f_min_hz) / (r.f_max_hz - r.f_min_hz);
}

double Locomotion::speedPitch_deg(double speed_m_s) const {
  const double v = std::clamp(speed_m_s / options_.body_length_m, kPitchSlowBlS, kPitchFastBlS);
  return kPitchSlowDeg +
         (kPitchFastDeg - kPitchSlowDeg) * (v - kPitchSlowBlS) / (kPitchFastBlS - kPitchSlowBlS);
}

double Locomotion::verticalWeight(double climb_m_s) const {
  const double dead = options_.vertical_dead_band_m_s;
  const double w = smoothstep((std::fabs(climb_m_s) - dead) / (options_.full_climb_m_s - dead));
  return climb_m_s < 0.0 ? -w : w;
}

SharkPose Locomotion::poseAt(const PathState& state, double phase_rad,
                             const SmoothedInputs& inputs) const {
  SharkPose pose;
  pose.phase_rad = phase_rad;
  pose.tail_beat_hz = tailBeatFrequency_hz(inputs.speed_m_s, size_);
  pose.tail_amplitude_bl = tailAmplitude_bl(pose.tail_beat_hz);
  const double tail_joint_rad = pose.tail_amplitude_bl * tail_joint_rad_per_bl_;
  const bool reduce = options_.harmonics != HarmonicMode::C;
  const double turn_deg = options_.turn_window_bl > 0.0 ? inputs.turn_deg : state.turn_deg;
  // cos and sin of theta = phase - lag by the angle-difference identities: one sine and cosine
  // per pose.
  const double cos_phase = std::cos(phase_rad), sin_phase = std::sin(phase_rad);
  for (int p = 0; p < kSpineBoneCount; ++p) {
    const double c1 = cos_phase * cos_lag_[p] + sin_phase * sin_lag_[p];
    const double s1 = sin_phase * cos_lag_[p] - cos_phase * sin_lag_[p];
    // cos(i theta) by the Chebyshev recurrence.
    double lateral = c1, c_prev = 1.0, c_i = c1;
    for (int i = 2; i <= harmonic_count_[p]; ++i) {
      const double c_next = 2.0 * c1 * c_i - c_prev;
      c_prev = c_i;
      c_i = c_next;
      lateral += reduce ? c_i / i : c_i;
    }
    const double amplitude_rad = tail_joint_rad * envelope_[p];
    pose.lateral_deg[p] =
        softLimit(amplitude_rad * lateral * kDegPerRad +
                      softLimit(options_.turn_spread[p] * turn_deg, options_.max_turn_bend_deg),
                  options_.max_bend_deg);
    // Axial at twice the lateral frequency, a quarter period off: Lissajous 1:2, the flat
    // figure eight of thesis 2.2.3.
    pose.axial_deg[p] =
        softLimit(options_.axial_fraction * amplitude_rad * 2.0 * s1 * c1 * kDegPerRad,
                  options_.max_bend_deg);
  }
  // Pitch: the speed line is the baseline (holding); the behaviour adds the difference between
  // its 1 L/s value and the speed line's at 1 L/s, so holding is not counted twice and rising
  // or sinking at 1 L/s gives exactly 22 or -11 deg.
  const double w = verticalWeight(inputs.climb_m_s);
  const double rising = std::max(w, 0.0), sinking = std::max(-w, 0.0);
  const double at_1_bl_s = speedPitch_deg(options_.body_length_m);
  pose.body_pitch_deg = speedPitch_deg(inputs.speed_m_s) + rising * (kPitchRisingDeg - at_1_bl_s) +
                        sinking * (kPitchSinkingDeg - at_1_bl_s);
  pose.pectoral = mix(mix(kFinHolding, kFinRising, rising), kFinSinking, sinking);
  pose.pelvic = pose.pectoral;
  return pose;
}

SharkPose Locomotion::poseAtTime(const Path& path, const PhaseTable& phases,
                                 const PathAnalysisOptions& analysis, double t_s,
                                 TimeCurve::Cursor* cursor) const {
  const PathState state = analysePath(path, t_s, analysis, cursor);
  const SmoothedInputs inputs =
      smoothedInputs(path, t_s, options_, cursor ? *cursor : TimeCurve::Cursor{});
  return poseAt(state, phases.phase_rad(t_s), inputs);
}

}  // namespace sharksim
