// Procedural keyframes (thesis 4.4, SPEC 4 steps 3-4): Locomotion poses the shark every few
// steps, each pose becomes a keyframe in a queue of three, and the frame drawn interpolates the
// first two while the third waits. Keyframes sit on a fixed grid of clock times t0 + k dt_key,
// so the frame at t depends only on t: seeking refills the queue with the very keyframes
// playing would hold there, and seek == play exactly.
#pragma once

#include <array>
#include <cstdint>

#include "core/shark/Locomotion.h"

namespace sharksim {

// Linear in-betweening of every angle (joint angles are small and never wrap; the phase is
// unwrapped), u in [0, 1].
SharkPose interpolatePoses(const SharkPose& a, const SharkPose& b, double u);

class KeyframeQueue {
 public:
  // Keeps references: locomotion, path and phases must outlive the queue. key_interval_s > 0.
  // The default, 1/60 s, is one keyframe per step at 60 steps/s: lerp between keyframes 3
  // frames apart bends a small shark's tail by up to 5 deg off its pose in modes A-C, whose
  // 4th harmonic beats at 9 Hz (docs/locomotion.md has the table).
  KeyframeQueue(const Locomotion& locomotion, const Path& path, const PhaseTable& phases,
                const PathAnalysisOptions& analysis, double key_interval_s = 1.0 / 60.0);

  // The frame at clock time t. Playing forward pops the front keyframe and poses the next one
  // into the back; a step back or more than one keyframe ahead refills all three. A time that
  // is not finite gives the rest pose (all angles zero).
  SharkPose poseAt(double t_s);

  double keyInterval_s() const { return key_interval_s_; }
  std::uint64_t keyframesPosed() const { return posed_; }  // for tests and benchmarks
  std::uint64_t refills() const { return refills_; }

 private:
  SharkPose keyframe(std::int64_t k);
  const SharkPose& slot(int i) const { return keys_[(head_ + i) % 3]; }

  const Locomotion& locomotion_;
  const Path& path_;
  const PhaseTable& phases_;
  PathAnalysisOptions analysis_;
  double t0_s_ = 0.0, key_interval_s_ = 1.0 / 60.0;
  std::array<SharkPose, 3> keys_{};
  int head_ = 0;
  std::int64_t front_ = 0;  // grid index of keys_[head_]
  bool filled_ = false;
  TimeCurve::Cursor cursor_;  // carried between keyframes: O(1) path look-ups while playing
  std::uint64_t posed_ = 0, refills_ = 0;
};

}  // namespace sharksim
