#include "core/shark/SharkRig.h"
#include "core/util/Angles.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace sharksim {
namespace {

constexpr double kRadPerDeg = kPi / 180.0;

glm::dquat about(double angle_deg, const glm::dvec3& axis) {
  return glm::angleAxis(angle_deg * kRadPerDeg, axis);
}

}  // namespace

void poseDeltas(const Skeleton& skeleton, const SharkPose& pose, std::vector<glm::dquat>& delta) {
  delta.assign(static_cast<std::size_t>(skeleton.boneCount()), glm::dquat(1.0, 0.0, 0.0, 0.0));
  const glm::dvec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  // Body pitch, nose up positive: the nose is at -x from the root, so nose-up turns by -pitch
  // about z.
  delta[bones::kRoot] = about(-pose.body_pitch_deg, z);
  for (int i = 0; i < bones::kSpineCount; ++i) {
    // Tail chain (3..9) hangs toward +x: +angle about y swings its far end to the right (-z),
    // +angle about z raises it. The head chain points to -x, where the same swing is -angle.
    const double sign = i >= bones::kHeadChainCount ? 1.0 : -1.0;
    delta[bones::kSpine[i]] =
        about(sign * pose.lateral_deg[i], y) * about(sign * pose.axial_deg[i], z);
  }
  // Hedral angles, tip up positive: the left fin (+z) rises by a rotation about -x, the right
  // (-z) about +x.
  for (int side : {bones::kLeft, bones::kRight}) {
    const glm::dvec3 axis = side == bones::kLeft ? -x : x;
    delta[bones::kPectoralAlpha[side]] = about(pose.pectoral.alpha_deg, axis);
    delta[bones::kPectoralCentre[side]] = about(pose.pectoral.centre_deg, axis);
    delta[bones::kPectoralBeta[side]] = about(pose.pectoral.beta_deg, axis);
    delta[bones::kPelvic[side]] = about(pose.pelvic.centre_deg, axis);
  }
}

glm::dmat4 sharkModelToWorld(const Skeleton& skeleton, const PathState& state) {
  // Model axes in the world: forward (nose) = -x_model, up = y_model, left = z_model.
  const double heading = state.grid_heading_deg * kRadPerDeg;  // drawn in the plane
  const double pitch = state.pitch_path_deg * kRadPerDeg;
  const glm::dvec3 forward(std::sin(heading) * std::cos(pitch), std::cos(heading) * std::cos(pitch),
                           std::sin(pitch));
  const glm::dvec3 left_horizontal(-std::cos(heading), std::sin(heading), 0.0);
  const glm::dvec3 up = glm::normalize(glm::cross(forward, left_horizontal));
  const glm::dvec3 left = glm::cross(up, forward);
  glm::dmat4 m(1.0);
  m[0] = glm::dvec4(-forward, 0.0);  // model x (toward the tail)
  m[1] = glm::dvec4(up, 0.0);        // model y
  m[2] = glm::dvec4(left, 0.0);      // model z
  // The root pivot (rootToNose_m behind the snout on the model's x axis) lands on the root.
  const glm::dvec3 pivot_model(skeleton.rootToNose_m(), 0.0, 0.0);
  const glm::dvec3 pivot_world = glm::dvec3(m * glm::dvec4(pivot_model, 1.0));
  m[3] = glm::dvec4(state.root - pivot_world, 1.0);
  return m;
}

}  // namespace sharksim
