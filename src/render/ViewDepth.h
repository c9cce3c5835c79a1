// Near and far clipping planes from what the camera looks at, not from the whole track.
//
// VTK's ResetCameraClippingRange fits the planes to the bounds of every prop and then keeps the
// near plane at least a thousandth of the far one (24-bit depth). On a 1,000 km Argos track the
// far plane is a thousand kilometres out, so the near plane is a kilometre from the eye and a
// 2 m seal four body lengths in front of it is clipped away: every close view was empty on
// real tracks. Here the animal (the subject) is what the planes must keep; the rest of the
// scene only widens the range where the depth buffer can afford it.
#pragma once

#include "render/CameraRig.h"

namespace sharksim::render {

struct DepthRange {
  double near_m = 0.01;
  double far_m = 1000.0;
};

struct DepthRangeOptions {
  // The farthest the view draws (follow and orbit views stop at a few hundred body lengths);
  // infinity for no limit.
  double max_far_m = 1e300;
  // Far / near when something may lie arbitrarily close to the eye (a box around the camera):
  // 1e4 leaves a 24-bit depth buffer a resolution of 1e-3 of the distance at a tenth of far.
  double near_ratio = 1e-4;
};

// Depths are measured along the view direction from the eye (pose.position). `scene` bounds
// everything drawn but the subject; `subject` is the animal's box. Either may be empty
// (min > max). The subject is never clipped while it lies in front of the eye: the near plane
// stays in front of its nearest corner and the far plane behind its farthest.
DepthRange chooseDepthRange(const CameraPose& pose, const TrackBounds& scene,
                            const TrackBounds& subject, const DepthRangeOptions& options = {});

}  // namespace sharksim::render
