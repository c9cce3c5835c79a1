// The posed, placed shark against its path: the last core step before drawing.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include <cmath>
#include <sstream>

#include "core/shark/KeyframeQueue.h"
#include "core/shark/SharkMesh.h"
#include "core/shark/SharkRig.h"
#include "core/shark/SkinWeights.h"
#include "core/track/CsvReader.h"
#include "core/track/QualityControl.h"

namespace sharksim {
namespace {

QcTable circleTable(double r, double v, int n) {
  std::ostringstream s;
  s.precision(17);
  s << "t,x,y\n";
  for (int i = 0; i < n; ++i) {
    const double arc = i * 1.0;
    s << arc / v << "," << r * std::cos(arc / r) << "," << r * std::sin(arc / r) << "\n";
  }
  const TrackFile file = readCsvText("circle.csv", s.str(), {});
  return runQualityControl(file, 0, qcOptionsForPreset("none", file.coordinates));
}

// World position of the mesh vertex nearest the snout (smallest model x).
glm::dvec3 noseWorld(const SharkMesh& mesh, const SkinnedVertices& skinned,
                     const glm::dmat4& to_world) {
  std::size_t nose = 0;
  for (std::size_t i = 1; i < mesh.vertexCount(); ++i) {
    if (mesh.x_m[i] < mesh.x_m[nose]) nose = i;
  }
  const glm::dvec4 p(skinned.x_m[nose], skinned.y_m[nose], skinned.z_m[nose], 1.0);
  return glm::dvec3(to_world * p);
}

TEST(SharkRig, NoseStaysOnThePathAheadOfTheRoot) {
  const QcTable table = circleTable(10.0, 0.6, 60);
  const Path path(table, SpaceCurveOptions{});
  LocomotionOptions options;
  const Locomotion locomotion(options);
  const PhaseTable phases(path, options);
  KeyframeQueue queue(locomotion, path, phases, PathAnalysisOptions{});
  const Skeleton skeleton(1.0);
  const SharkMesh mesh = buildSkinnedSharkMesh(skeleton, 6000);
  std::vector<glm::dquat> deltas;
  std::vector<glm::mat4> matrices;
  SkinnedVertices skinned;
  double worst_m = 0.0;
  for (double t = 5.0; t < path.endTime_s() - 5.0; t += 0.37) {
    const PathState state = analysePath(path, t, PathAnalysisOptions{});
    poseDeltas(skeleton, queue.poseAt(t), deltas);
    skeleton.poseModelMatrices(deltas, matrices);
    skinMesh(mesh, matrices, skinned);
    const glm::dvec3 nose = noseWorld(mesh, skinned, sharkModelToWorld(skeleton, state));
    const glm::dvec3 on_path = path.positionAtDistance(state.distance_m + skeleton.rootToNose_m());
    // In plan view: the body pitch (11 deg at this slow 0.6 L/s) lifts the nose a few cm, by
    // design; sideways it must stay on the path.
    worst_m = std::max(worst_m, std::hypot(nose.x - on_path.x, nose.y - on_path.y));
    // Ahead of the root: the nose is on the heading side.
    const glm::dvec3 ahead = nose - state.root;
    const double heading = state.grid_heading_deg * 3.14159265358979323846 / 180.0;
    EXPECT_GT(ahead.x * std::sin(heading) + ahead.y * std::cos(heading), 0.25) << t;
  }
  // The head is damped (front third): it sways a few centimetres about the path, no more.
  EXPECT_LT(worst_m, 0.03);
}

TEST(SharkRig, RightBendSwingsTheTailToTheRight) {
  const Skeleton skeleton(1.0);
  const SharkMesh mesh = buildSkinnedSharkMesh(skeleton, 6000);
  SharkPose pose;
  for (int i = 3; i < kSpineBoneCount; ++i) pose.lateral_deg[i] = 5.0;  // far ends to the right
  std::vector<glm::dquat> deltas;
  std::vector<glm::mat4> matrices;
  SkinnedVertices skinned;
  poseDeltas(skeleton, pose, deltas);
  skeleton.poseModelMatrices(deltas, matrices);
  skinMesh(mesh, matrices, skinned);
  std::size_t tail = 0;
  for (std::size_t i = 1; i < mesh.vertexCount(); ++i) {
    if (mesh.x_m[i] > mesh.x_m[tail]) tail = i;
  }
  // Facing -x with y up, the shark's right is -z.
  EXPECT_LT(skinned.z_m[tail], mesh.z_m[tail] - 0.1);
  // Placed heading north, right is east: the tail (behind, bent right) lies east of the axis.
  PathState north;
  north.grid_heading_deg = 0.0;
  const glm::dvec3 tail_world =
      glm::dvec3(sharkModelToWorld(skeleton, north) *
                 glm::dvec4(skinned.x_m[tail], skinned.y_m[tail], skinned.z_m[tail], 1.0));
  EXPECT_GT(tail_world.x, 0.1);
  EXPECT_LT(tail_world.y, -0.5);  // behind the root, which sits at the origin
}

TEST(SharkRig, ZeroPoseIsTheRestPose) {
  const Skeleton skeleton(1.0);
  std::vector<glm::dquat> deltas;
  poseDeltas(skeleton, SharkPose{}, deltas);
  std::vector<glm::mat4> matrices;
  skeleton.poseModelMatrices(deltas, matrices);
  const std::vector<glm::mat4> rest = skeleton.restPose();
  ASSERT_EQ(matrices.size(), rest.size());
  for (std::size_t b = 0; b < rest.size(); ++b) {
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) EXPECT_NEAR(matrices[b][c][r], rest[b][c][r], 1e-6);
    }
  }
}

TEST(SharkRig, FinsRiseSymmetrically) {
  const Skeleton skeleton(1.0);
  SharkPose pose;
  pose.pectoral.centre_deg = 20.0;  // dihedral: both tips up
  std::vector<glm::dquat> deltas;
  poseDeltas(skeleton, pose, deltas);
  const glm::dvec3 left_tip = deltas[bones::kPectoralCentre[bones::kLeft]] * glm::dvec3(0, 0, 1);
  const glm::dvec3 right_tip = deltas[bones::kPectoralCentre[bones::kRight]] * glm::dvec3(0, 0, -1);
  EXPECT_NEAR(left_tip.y, std::sin(20.0 * 3.14159265358979323846 / 180.0), 1e-9);
  EXPECT_NEAR(right_tip.y, left_tip.y, 1e-9);
}

}  // namespace
}  // namespace sharksim

namespace sharksim {
namespace {

TEST(SkeletonFromBones, AcceptsTheNamedBonesInAnyOrder) {
  const Skeleton generated(1.2);
  // The bones reversed, as another exporter might list them, with parents re-pointed.
  std::vector<Bone> reversed(generated.bones().rbegin(), generated.bones().rend());
  const int n = generated.boneCount();
  for (Bone& b : reversed) {
    if (b.parent >= 0) b.parent = n - 1 - b.parent;
  }
  const Skeleton rig = Skeleton::fromBones(reversed, 1.2);
  ASSERT_EQ(rig.boneCount(), n);
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(rig.bone(i).name, generated.bone(i).name);
    EXPECT_EQ(rig.bone(i).parent, generated.bone(i).parent);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        EXPECT_NEAR(rig.inverseBindMatrices()[i][c][r], generated.inverseBindMatrices()[i][c][r],
                    1e-12);
      }
    }
  }
  EXPECT_NEAR(rig.rootToNose_m(), generated.rootToNose_m(), 1e-12);
}

TEST(SkeletonFromBones, RejectsUnknownMissingAndCyclicRigs) {
  const Skeleton generated(1.0);
  std::vector<Bone> bones = generated.bones();
  bones[5].name = "tentacle";
  EXPECT_THROW(Skeleton::fromBones(bones, 1.0), std::invalid_argument);
  bones = generated.bones();
  bones.pop_back();
  EXPECT_THROW(Skeleton::fromBones(bones, 1.0), std::invalid_argument);
  bones = generated.bones();
  bones[bones::kSpine[4]].parent = bones::kSpine[5];  // a loop: 4 -> 5 -> 4
  EXPECT_THROW(Skeleton::fromBones(bones, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace sharksim
