// Applies a rig-independent SharkPose (Locomotion) to the generated Skeleton, and places the
// posed model in the world at the path's root: the last core step before drawing (SPEC 4, 8).
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>

#include <vector>

#include "core/path/PathAnalysis.h"
#include "core/shark/Locomotion.h"
#include "core/shark/Skeleton.h"

namespace sharksim {

// Local rotations (deltas from the rest pose) of every bone for `pose`, with the sign
// conventions documented in Locomotion.h and docs/shark-model.md.
void poseDeltas(const Skeleton& skeleton, const SharkPose& pose, std::vector<glm::dquat>& delta);

// Model (x nose -> tail, y up, z left; origin at the snout) to world (x east, y north, z up):
// the root pivot at the path's root, the nose toward the heading and climbing at the path's
// pitch. The body's own pitch (locomotion) is in the pose, not here.
glm::dmat4 sharkModelToWorld(const Skeleton& skeleton, const PathState& state);

}  // namespace sharksim
