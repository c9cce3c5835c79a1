// Locomotion (thesis 2.2, 4.3.2-4.3.4; SPEC 9): the pose of a subcarangiform swimmer from what
// the path says at a clock time. Rig-independent: a SharkPose is a list of angles that any rig
// with ten spine bones (root between spine 2 and spine 3, SPEC 8) and Table 4.2's fin bones can
// apply. Every function here is stateless, so seeking to a time gives the pose playing reaches
// (docs/locomotion.md gives every equation and choice).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "core/path/PathAnalysis.h"

namespace sharksim {

// Table 4.1's size classes (Graham et al. 1990). Lengths outside 30-121 cm take the nearest
// class; the gaps between classes (60-61, 90-91 cm) belong to the smaller one.
enum class SizeClass { Small, Medium, Large };  // 30-60, 61-90, 91-121 cm
SizeClass sizeClassForLength(double body_length_m);
struct TailBeatRange {
  double f_min_hz, f_max_hz, v_min_cm_s, v_max_cm_s;
};
TailBeatRange tailBeatRange(SizeClass size);
// Eq. 4.4, speed clamped to 20-100 cm/s: never outside [f_min, f_max], non-decreasing.
double tailBeatFrequency_hz(double speed_m_s, SizeClass size);

// The thesis's user study (SPEC 9). B, the thesis's method, is the default.
enum class HarmonicMode {
  A,  // 4 harmonics on the whole body, harmonic i at 1/i of the fundamental
  B,  // fundamental everywhere; harmonics 2, 3, 4 added one by one on the last third's bones
  C,  // A without the 1/i reduction
  D,  // fundamental only
};
HarmonicMode harmonicModeFromName(const std::string& name);  // "A".."D" (or a..d); else throws
std::string harmonicModeName(HarmonicMode mode);

constexpr int kSpineBoneCount = 10;

struct FinAngles {
  double alpha_deg = 0.0, centre_deg = 0.0, beta_deg = 0.0;  // hedral to the body, - anhedral
};

// Angles of spine bone i (0 nose ... 9 tail) are relative to its parent, the neighbour toward
// the root (spine 2 and 3 hang from the root). Lateral: positive when the bone's far end (away
// from the root) swings to the shark's right, so a right turn bends every joint positive.
// Axial: positive when the far end rises. In the Skeleton's frame (x nose -> tail, y up, z left)
// the tail chain (3..9) turns by +angle about y (lateral) and z (axial), the head chain by
// -angle; body pitch (nose up positive) turns the root by -pitch about z.
struct SharkPose {
  std::array<double, kSpineBoneCount> lateral_deg{};
  std::array<double, kSpineBoneCount> axial_deg{};
  double body_pitch_deg = 0.0;
  FinAngles pectoral;  // both sides alike (Table 4.2)
  FinAngles pelvic;    // parallel to the pectorals; a one-bone pelvic fin takes centre_deg
  double tail_beat_hz = 0.0;
  double tail_amplitude_bl = 0.0;  // Eq. 4.7: the fundamental's tail-tip amplitude, of L
  double phase_rad = 0.0;          // integrated tail-beat phase (PhaseTable)
};
// Yaw of the tail bone against the root: the sum of the tail chain's lateral angles.
double tailLateral_deg(const SharkPose& pose);

struct LocomotionOptions {
  double body_length_m = 1.0;
  HarmonicMode harmonics = HarmonicMode::B;
  double max_bend_deg = 15.0;        // per joint; a soft limit (smooth above 80% of it)
  double front_damping = 0.1;        // joint amplitude of the front third, of the tail's
  double wavelength_bl = 0.85;       // shorter than the body: more than one wave on it
  double axial_fraction = 0.15;      // axial amplitude, of the lateral (flat figure eight)
  double amplitude_at_5hz_bl = 0.2;  // Bainbridge: tail amplitude 0.2 L at 5 beats/s
  // Turning angle added into each joint's lateral angle times these weights (head to tail):
  // the head leads into the turn by the turn angle per joint (the thesis's addition), the tail
  // chain bends by twice it, which on a circle is the path's own bend per 0.1 L bone.
  std::array<double, kSpineBoneCount> turn_spread = {1, 1, 1, 2, 2, 2, 2, 2, 2, 2};
  // The turning angle fed in: the heading change of four chords spanning this length of path,
  // centred where the path analysis measures it (0.35 L ahead of the root), scaled to one
  // 0.1 L bone. On a circle it is the path's turn_deg; at a sharp knot it spreads the turn over
  // the window instead of flicking the body. 0 takes PathState::turn_deg as it is.
  double turn_window_bl = 1.0;
  // Limit (soft) of the turn's share of each joint's bend, below max_bend_deg so the tail still
  // beats in a turn tighter than the body can follow; 7 tail joints bend the tail by up to 63 deg.
  double max_turn_bend_deg = 9.0;
  // Stateless smoothing (no filter state, so seek == play): speed and climb are window means
  // of the path around the look-ahead point, lookahead_s ahead of the clock.
  double lookahead_s = 0.5;
  double speed_window_s = 0.5;
  double climb_window_s = 1.0;
  // Vertical state weight: 0 within the dead band, a smoothstep to 1 at the full climb rate.
  double vertical_dead_band_m_s = 0.02;
  double full_climb_m_s = 0.1;
};

// Speed and climb that feed frequency, amplitude, pitch and fins: (s(t2) - s(t1)) / W over a
// window W centred lookahead_s ahead, continuous in t even where the path's speed steps; and
// the windowed turning angle.
struct SmoothedInputs {
  double speed_m_s = 0.0;
  double climb_m_s = 0.0;
  double turn_deg = 0.0;  // negative left, positive right (used when turn_window_bl > 0)
};
// `cursor` is only a search hint (a copy of the clock's); results do not depend on it.
SmoothedInputs smoothedInputs(const Path& path, double t_s, const LocomotionOptions& options,
                              TimeCurve::Cursor cursor = {});

// Tail-beat phase at t: the integral of 2 pi f from the path's start, f = Eq. 4.4 of the
// smoothed speed. Built once on a fixed grid (default 0.5 s): each cell's integral by adaptive
// Simpson, summed; within a cell a cubic Hermite through the cell's end phases with slopes
// 2 pi f there. The phase is C1, depends on t alone (seek == play), needs no path look-up, and
// takes 8.5 bytes per grid point (17 per second of track). Before the start and after the end
// it continues at the end frequencies.
class PhaseTable {
 public:
  PhaseTable() = default;
  PhaseTable(const Path& path, const LocomotionOptions& options, double grid_s = 0.5);
  double phase_rad(double t_s) const;
  double frequency_hz(double t_s) const;  // the phase's rate / 2 pi
  double grid_s() const { return grid_s_; }
  std::size_t memoryBytes() const;

 private:
  double cellStart_rad(std::size_t k) const;
  double t0_s_ = 0.0, grid_s_ = 0.5;
  std::vector<float> f_hz_;        // at each grid point
  std::vector<float> cell_rad_;    // each cell's phase increase
  std::vector<double> block_rad_;  // phase at every 16th grid point
};

class Locomotion {
 public:
  explicit Locomotion(const LocomotionOptions& options = {});
  const LocomotionOptions& options() const { return options_; }
  SizeClass sizeClass() const { return size_; }

  // Eq. 4.7: phi = phi_min + (phi_max - phi_min)(f - f_min)/(f_max - f_min), of L.
  double tailAmplitude_bl(double frequency_hz) const;
  // Wilga & Lauder 2000: 11 deg at 0.5 L/s to 0.6 deg at 2 L/s, level outside.
  double speedPitch_deg(double speed_m_s) const;
  // -1 sinking ... 0 holding ... +1 rising, continuous in the climb rate.
  double verticalWeight(double climb_m_s) const;

  // `inputs` give speed, climb and (with a turn window) the turning angle, else `state` gives
  // it; the phase comes from a PhaseTable. A pure function of its arguments.
  SharkPose poseAt(const PathState& state, double phase_rad, const SmoothedInputs& inputs) const;
  // Everything at clock time t, straight from the path.
  SharkPose poseAtTime(const Path& path, const PhaseTable& phases,
                       const PathAnalysisOptions& analysis, double t_s,
                       TimeCurve::Cursor* cursor = nullptr) const;

 private:
  LocomotionOptions options_;
  SizeClass size_;
  double tail_joint_rad_per_bl_ = 0.0;  // tail joint amplitude per unit tail-tip amplitude
  std::array<double, kSpineBoneCount> envelope_{}, cos_lag_{}, sin_lag_{};  // wave phase lags
  std::array<int, kSpineBoneCount> harmonic_count_{};
};

}  // namespace sharksim
