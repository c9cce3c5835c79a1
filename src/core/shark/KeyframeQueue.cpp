#include "core/shark/KeyframeQueue.h"

#include <cmath>
#include <stdexcept>

namespace sharksim {
namespace {

double lerp(double a, double b, double u) {
  return a + (b - a) * u;
}

FinAngles lerp(const FinAngles& a, const FinAngles& b, double u) {
  return {lerp(a.alpha_deg, b.alpha_deg, u), lerp(a.centre_deg, b.centre_deg, u),
          lerp(a.beta_deg, b.beta_deg, u)};
}

}  // namespace

SharkPose interpolatePoses(const SharkPose& a, const SharkPose& b, double u) {
  SharkPose out;
  for (int p = 0; p < kSpineBoneCount; ++p) {
    out.lateral_deg[p] = lerp(a.lateral_deg[p], b.lateral_deg[p], u);
    out.axial_deg[p] = lerp(a.axial_deg[p], b.axial_deg[p], u);
  }
  out.body_pitch_deg = lerp(a.body_pitch_deg, b.body_pitch_deg, u);
  out.pectoral = lerp(a.pectoral, b.pectoral, u);
  out.pelvic = lerp(a.pelvic, b.pelvic, u);
  out.tail_beat_hz = lerp(a.tail_beat_hz, b.tail_beat_hz, u);
  out.tail_amplitude_bl = lerp(a.tail_amplitude_bl, b.tail_amplitude_bl, u);
  out.phase_rad = lerp(a.phase_rad, b.phase_rad, u);
  return out;
}

KeyframeQueue::KeyframeQueue(const Locomotion& locomotion, const Path& path,
                             const PhaseTable& phases, const PathAnalysisOptions& analysis,
                             double key_interval_s)
    : locomotion_(locomotion),
      path_(path),
      phases_(phases),
      analysis_(analysis),
      t0_s_(path.startTime_s()),
      key_interval_s_(key_interval_s) {
  if (!(key_interval_s > 0.0)) throw std::invalid_argument("keyframe interval must be positive");
}

SharkPose KeyframeQueue::keyframe(std::int64_t k) {
  ++posed_;
  // The time from the index, never accumulated: the same k always gives the same time.
  const double t = t0_s_ + static_cast<double>(k) * key_interval_s_;
  return locomotion_.poseAtTime(path_, phases_, analysis_, t, &cursor_);
}

SharkPose KeyframeQueue::poseAt(double t_s) {
  const double x = (t_s - t0_s_) / key_interval_s_;
  if (!(std::fabs(x) < 1e15)) return SharkPose{};  // NaN or beyond any track: the rest pose
  const double cell = std::floor(x);
  const auto k = static_cast<std::int64_t>(cell);
  if (!filled_ || k < front_ || k > front_ + 2) {
    // A seek: pose the three keyframes from k on, as playing would have left them.
    ++refills_;
    for (int i = 0; i < 3; ++i) keys_[i] = keyframe(k + i);
    head_ = 0;
    front_ = k;
    filled_ = true;
  }
  while (front_ < k) {
    // Interpolation between the first two finished: drop the front, pose the next into the back.
    keys_[head_] = keyframe(front_ + 3);
    head_ = (head_ + 1) % 3;
    ++front_;
  }
  return interpolatePoses(slot(0), slot(1), x - cell);
}

}  // namespace sharksim
