// Clipping planes from what is in view: the animal is never clipped, whatever the track's size.
#include <gtest/gtest.h>

#include <glm/geometric.hpp>

#include "render/ViewDepth.h"

namespace sharksim::render {
namespace {

CameraPose lookingAt(glm::dvec3 eye, glm::dvec3 focal) {
  CameraPose pose;
  pose.position = eye;
  pose.focal = focal;
  return pose;
}

TrackBounds boxAround(glm::dvec3 c, double half) {
  return {c.x - half, c.x + half, c.y - half, c.y + half, c.z - half, c.z + half};
}

// The follow view on a 1,500 km Argos track: the eye is inside the track's box and the 2 m
// seal is 9 m ahead. VTK's own fit put the near plane 1.5 km out.
TEST(ViewDepth, KeepsANearbyAnimalInsideAHugeTrack) {
  const glm::dvec3 seal{700e3, 400e3, 0.0};
  const CameraPose pose = lookingAt(seal + glm::dvec3(0, -8.0, 3.0), seal + glm::dvec3(0, 2, 0));
  const TrackBounds track{-50e3, 1450e3, -300e3, 1200e3, -0.5, 0.5};
  DepthRangeOptions options;
  options.max_far_m = 800.0;  // 400 body lengths
  const DepthRange range = chooseDepthRange(pose, track, boxAround(seal, 1.0), options);
  const double seal_depth =
      glm::dot(seal - pose.position, glm::normalize(pose.focal - pose.position));
  EXPECT_LT(range.near_m, seal_depth - 1.0);  // in front of the seal's nearest point
  EXPECT_GE(range.far_m, seal_depth + 1.0);
  EXPECT_LE(range.far_m, 800.0 + 1e-9);
  // The depth buffer's share: far / near no more than 1e4 when the track surrounds the eye.
  EXPECT_GE(range.near_m, range.far_m * 1e-4 * 0.999);
}

// Without a cap the far plane reaches the farthest corner of what is drawn.
TEST(ViewDepth, ReachesTheFarthestCornerWithoutACap) {
  const CameraPose pose = lookingAt({0, -1000, 500}, {0, 0, 0});
  const TrackBounds track{-200, 200, -200, 200, 0, 0};
  const DepthRange range = chooseDepthRange(pose, track, boxAround({0, 0, 0}, 1.0));
  const glm::dvec3 d = glm::normalize(pose.focal - pose.position);
  const double farthest = glm::dot(glm::dvec3(200, 200, 0) - pose.position, d);
  const double nearest = glm::dot(glm::dvec3(200, -200, 0) - pose.position, d);
  EXPECT_GE(range.far_m, farthest);
  EXPECT_LT(range.far_m, farthest * 1.02);
  // The camera is outside the box: the near plane sits just in front of its nearest corner.
  EXPECT_LE(range.near_m, nearest);
  EXPECT_GT(range.near_m, 0.8 * nearest);
}

// Zoomed in on the animal in the free view, far from the rest of a wide track: the animal's
// depth decides the near plane even though the track's box reaches behind the eye.
TEST(ViewDepth, AnAnimalCloserThanTheDepthBufferShareIsStillDrawn) {
  const glm::dvec3 shark{0, 0, 0};
  const CameraPose pose = lookingAt({0, -5, 0}, shark);
  const TrackBounds track{-2e6, 2e6, -2e6, 2e6, -1, 1};
  const DepthRange range = chooseDepthRange(pose, track, boxAround(shark, 0.5));
  EXPECT_LT(range.near_m, 4.5);
  EXPECT_GT(range.near_m, 0.0);
  EXPECT_GE(range.far_m, 2e6);
}

// Looking straight down on a flat track the depth range is the height above it.
TEST(ViewDepth, TopDownOnAWideFlatTrack) {
  const CameraPose pose = lookingAt({1e6, 1e6, 60.0}, {1e6, 1e6, 0.0});
  const TrackBounds track{0, 3e6, 0, 3e6, -0.3, 0.3};
  const DepthRange range = chooseDepthRange(pose, track, boxAround({1e6, 1e6, 0}, 1.0));
  EXPECT_GT(range.near_m, 50.0);
  EXPECT_LT(range.near_m, 59.0);
  EXPECT_GT(range.far_m, 60.3);
  EXPECT_LT(range.far_m, 62.0);
}

TEST(ViewDepth, NothingInFrontGivesARangeAroundTheFocalPoint) {
  const CameraPose pose = lookingAt({0, 0, 10}, {0, 0, 0});
  const TrackBounds behind{-1, 1, -1, 1, 20, 30};
  const TrackBounds empty{1, -1, 1, -1, 1, -1};
  const DepthRange range = chooseDepthRange(pose, behind, empty);
  EXPECT_LT(range.near_m, 10.0);
  EXPECT_GT(range.far_m, 10.0);
}

}  // namespace
}  // namespace sharksim::render
