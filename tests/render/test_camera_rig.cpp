// Camera modes of the playback view: where each puts the camera, how mode changes blend, and
// how heading changes are smoothed.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec2.hpp>

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include "RenderTestSupport.h"
#include "render/CameraRig.h"
#include "render/Hud.h"
#include "render/TrackColouring.h"

namespace sharksim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;
const TrackBounds kBounds{-120.0, 380.0, 40.0, 250.0, -30.0, 0.0};

CameraTarget shark(double heading_deg, glm::dvec3 root = {10.0, 20.0, -5.0}) {
  CameraTarget t;
  t.root = root;
  t.heading_deg = heading_deg;
  t.body_length_m = 1.5;
  return t;
}

double angleBetween_deg(const glm::dvec3& a, const glm::dvec3& b) {
  return std::acos(std::clamp(glm::dot(glm::normalize(a), glm::normalize(b)), -1.0, 1.0)) * 180.0 /
         kPi;
}

TEST(CameraRig, FollowIsBehindAndAboveTheShark) {
  for (double heading : {0.0, 90.0, 225.0}) {
    const CameraTarget t = shark(heading);
    const CameraPose pose = *targetPose(CameraMode::Follow, t, {}, kBounds, 1.5);
    const glm::dvec3 ahead = headingDirection(heading);
    const glm::dvec3 eye = pose.position - t.root;
    EXPECT_NEAR(glm::dot(eye, ahead), -4.0 * 1.5, 1e-9) << heading;            // 4 L behind
    EXPECT_NEAR(eye.z, 1.5 * 1.5, 1e-9) << heading;                            // 1.5 L above
    EXPECT_NEAR(glm::length(glm::cross(eye, ahead)), eye.z, 1e-9) << heading;  // not to a side
    EXPECT_GT(glm::dot(pose.focal - t.root, ahead), 0.0) << heading;           // looks ahead
    EXPECT_EQ(pose.view_up, glm::dvec3(0.0, 0.0, 1.0));
  }
  // Compass: heading 90 is east, so the camera is west of the shark.
  const CameraPose east = *targetPose(CameraMode::Follow, shark(90.0), {}, kBounds, 1.5);
  EXPECT_LT(east.position.x, 10.0 - 5.9);
  EXPECT_NEAR(east.position.y, 20.0, 1e-9);
}

TEST(CameraRig, TopLooksStraightDownWithNorthUp) {
  const CameraTarget t = shark(137.0);
  const CameraPose pose = *targetPose(CameraMode::Top, t, {}, kBounds, 16.0 / 9.0);
  const glm::dvec3 look = glm::normalize(pose.focal - pose.position);
  EXPECT_NEAR(glm::length(look - glm::dvec3(0.0, 0.0, -1.0)), 0.0, 1e-12);
  EXPECT_EQ(pose.focal, t.root);
  vtkNew<vtkCamera> camera;
  apply(pose, camera);
  EXPECT_NEAR(camera->GetViewUp()[1], 1.0, 1e-12);
  EXPECT_NEAR(northOnScreen(camera).angle_deg, 0.0, 1e-9);
  // The view's height (the shorter side) spans 30 body lengths at the shark.
  const double height_m =
      2.0 * glm::length(pose.position - pose.focal) * std::tan(15.0 * kPi / 180);
  EXPECT_NEAR(height_m, 30.0 * 1.5, 1e-9);
  EXPECT_NEAR(pose.parallel_scale, 0.5 * height_m, 1e-9);
  // A portrait view: the width is the shorter side.
  const CameraPose tall = *targetPose(CameraMode::Top, t, {}, kBounds, 0.5);
  EXPECT_NEAR(glm::length(tall.position - tall.focal),
              2.0 * glm::length(pose.position - pose.focal), 1e-9);
}

// True when every corner of `b` projects inside the view (normalized device coordinates).
bool cornersInView(const CameraPose& pose, const TrackBounds& b, double aspect) {
  vtkNew<vtkCamera> camera;
  apply(pose, camera);
  vtkMatrix4x4* m = camera->GetCompositeProjectionTransformMatrix(aspect, -1.0, 1.0);
  for (int corner = 0; corner < 8; ++corner) {
    const double world[4] = {b[corner & 1], b[2 + ((corner >> 1) & 1)], b[4 + ((corner >> 2) & 1)],
                             1.0};
    double clip[4];
    m->MultiplyPoint(world, clip);
    if (clip[3] <= 0.0) return false;  // behind the eye
    if (std::abs(clip[0] / clip[3]) > 1.0 || std::abs(clip[1] / clip[3]) > 1.0) return false;
  }
  return true;
}

TEST(CameraRig, OverviewContainsTheWholeTrack) {
  for (double aspect : {16.0 / 9.0, 1.0, 0.6}) {
    const CameraPose pose = *targetPose(CameraMode::Overview, shark(0.0), {}, kBounds, aspect);
    EXPECT_TRUE(cornersInView(pose, kBounds, aspect)) << aspect;
    // Looking north and down at 60 degrees, at the box's centre.
    const glm::dvec3 look = glm::normalize(pose.focal - pose.position);
    EXPECT_NEAR(look.z, -std::sin(60.0 * kPi / 180.0), 1e-9);
    EXPECT_NEAR(look.x, 0.0, 1e-12);
    EXPECT_EQ(pose.focal, glm::dvec3(130.0, 145.0, -15.0));
  }
  // A single point still gets a camera in front of it.
  const TrackBounds point{5.0, 5.0, 5.0, 5.0, 0.0, 0.0};
  EXPECT_TRUE(
      cornersInView(*targetPose(CameraMode::Overview, shark(0.0), {}, point, 1.0), point, 1.0));
  EXPECT_FALSE(targetPose(CameraMode::Free, shark(0.0), {}, kBounds, 1.0).has_value());
}

TEST(CameraRig, OverviewThroughTheRendererIsFittedTighterAndStillContainsTheTrack) {
  if (!test::haveDisplay()) return;
  vtkNew<vtkRenderWindow> window;  // never rendered: the fit needs the size only
  window->SetOffScreenRendering(1);
  window->SetSize(800, 450);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  CameraRig rig;
  rig.setMode(CameraMode::Overview, renderer->GetActiveCamera());
  for (int frame = 0; frame < 40; ++frame) rig.update(renderer, shark(0.0), kBounds, 1.0 / 60.0);
  EXPECT_FALSE(rig.transitioning());
  const CameraPose fitted = poseOf(renderer->GetActiveCamera());
  EXPECT_TRUE(cornersInView(fitted, kBounds, 800.0 / 450.0));
  const CameraPose pure = *targetPose(CameraMode::Overview, shark(0.0), {}, kBounds, 800.0 / 450.0);
  EXPECT_LT(glm::length(fitted.position - fitted.focal), glm::length(pure.position - pure.focal));
}

struct TransitionRun {
  CameraPose first, last;
  bool monotone = true;  // eye swings toward the target direction and only recedes
  double longest_step_m = 0.0;
  bool still_blending = false;
};

// Follow to Top for a still shark, in `steps` frames over the 0.6 s blend.
TransitionRun runFollowToTop(int steps) {
  CameraRig rig;
  const CameraTarget t = shark(45.0);
  const CameraPose follow = *targetPose(CameraMode::Follow, t, {}, kBounds, 1.5);
  const CameraPose top = *targetPose(CameraMode::Top, t, {}, kBounds, 1.5);
  rig.setMode(CameraMode::Follow, follow);
  rig.advance(t, kBounds, 1.5, 1.0);  // settle
  rig.setMode(CameraMode::Top, follow);
  TransitionRun run;
  run.first = *rig.advance(t, kBounds, 1.5, 0.0);
  CameraPose previous = run.first;
  double last_angle = 1e9, last_distance = 0.0;
  for (int k = 1; k <= steps; ++k) {
    const CameraPose pose = *rig.advance(t, kBounds, 1.5, 0.6 / steps);
    const double angle = angleBetween_deg(pose.position - pose.focal, top.position - top.focal);
    const double distance = glm::length(pose.position - pose.focal);
    run.monotone = run.monotone && angle <= last_angle + 1e-9 && distance >= last_distance - 1e-9;
    run.longest_step_m =
        std::max(run.longest_step_m, glm::length(pose.position - previous.position));
    last_angle = angle;
    last_distance = distance;
    previous = pose;
  }
  run.last = previous;
  run.still_blending = rig.transitioning();
  return run;
}

TEST(CameraRig, TransitionRunsFromTheOldPoseToTheNewOneWithoutJumps) {
  const CameraTarget t = shark(45.0);
  const CameraPose follow = *targetPose(CameraMode::Follow, t, {}, kBounds, 1.5);
  const CameraPose top = *targetPose(CameraMode::Top, t, {}, kBounds, 1.5);
  const TransitionRun run = runFollowToTop(120);
  EXPECT_NEAR(glm::length(run.first.position - follow.position), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(run.first.focal - follow.focal), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(run.first.view_up - follow.view_up), 0.0, 1e-12);
  EXPECT_TRUE(run.monotone);
  EXPECT_FALSE(run.still_blending);
  EXPECT_NEAR(glm::length(run.last.position - top.position), 0.0, 1e-9);
  EXPECT_NEAR(glm::length(run.last.view_up - top.view_up), 0.0, 1e-12);
  // Continuous: twice the frames, half the longest step (a jump would not shrink).
  const TransitionRun finer = runFollowToTop(240);
  EXPECT_NEAR(finer.longest_step_m / run.longest_step_m, 0.5, 0.02);

  // The new mode's target moves meanwhile: the blend ends on where the shark is then.
  CameraRig rig;
  rig.setMode(CameraMode::Orbit, top);
  CameraTarget moving = t;
  CameraPose pose;
  for (int k = 0; k < 40; ++k) {
    moving.root.x += 0.05;
    pose = *rig.advance(moving, kBounds, 1.5, 1.0 / 60.0);
    if (k == 0) {  // one frame in: still within 1% of the old view's distance from the old eye
      EXPECT_LT(glm::length(pose.position - top.position),
                0.01 * glm::length(top.position - top.focal));
    }
  }
  EXPECT_FALSE(rig.transitioning());
  EXPECT_NEAR(glm::length(pose.focal - moving.root), 0.0, 1e-9);
}

TEST(CameraRig, HeadingStepIsSmoothedWithoutOvershoot) {
  CameraRig rig;
  rig.setMode(CameraMode::Follow, CameraPose{});
  rig.advance(shark(0.0), kBounds, 1.5, 1.0 / 60.0);  // the first frame takes the heading as is
  EXPECT_EQ(rig.smoothedHeading_deg(), 0.0);
  double last = 0.0;
  for (int k = 0; k < 30; ++k) {  // 0.5 s, one time constant
    rig.advance(shark(90.0), kBounds, 1.5, 1.0 / 60.0);
    EXPECT_GE(rig.smoothedHeading_deg(), last);
    EXPECT_LE(rig.smoothedHeading_deg(), 90.0);
    last = rig.smoothedHeading_deg();
  }
  EXPECT_GT(last, 0.63 * 90.0);
  EXPECT_NEAR(last, 90.0 * (1.0 - std::exp(-1.0)), 1e-9);
  for (int k = 0; k < 600; ++k) {
    rig.advance(shark(90.0), kBounds, 1.5, 1.0 / 60.0);
    EXPECT_LE(rig.smoothedHeading_deg(), 90.0);
  }
  EXPECT_NEAR(rig.smoothedHeading_deg(), 90.0, 1e-6);
  // Frame-rate independent, and the short way across north.
  EXPECT_NEAR(smoothHeading_deg(0.0, 90.0, 0.5, 0.5), last, 1e-9);
  EXPECT_NEAR(smoothHeading_deg(350.0, 10.0, 0.5, 0.5),
              350.0 + 20.0 * (1.0 - std::exp(-1.0)) - 360.0, 1e-9);
}

TEST(CameraRig, OrbitAndZoomMoveTheCameraRoundTheShark) {
  CameraRig rig;
  const CameraTarget t = shark(0.0);
  rig.setMode(CameraMode::Orbit, CameraPose{});
  rig.orbitBy(90.0, 30.0);  // looking east, 60 degrees down
  rig.zoomBy(2.0);
  const CameraPose pose = *targetPose(CameraMode::Orbit, t, rig.view(), kBounds, 1.5);
  const glm::dvec3 eye = pose.position - t.root;
  EXPECT_NEAR(glm::length(eye), 4.0 * 1.5, 1e-9);  // 8 body lengths, zoomed in twice
  EXPECT_LT(eye.x, 0.0);                           // west of the shark, looking east
  EXPECT_NEAR(eye.y, 0.0, 1e-9);
  EXPECT_NEAR(std::asin(eye.z / glm::length(eye)) * 180.0 / kPi, 60.0, 1e-9);
  rig.orbitBy(0.0, 90.0);
  EXPECT_EQ(rig.view().orbit_elevation_deg, 85.0);  // short of the pole
  // Free leaves the camera alone.
  rig.setMode(CameraMode::Free, pose);
  EXPECT_FALSE(rig.advance(t, kBounds, 1.5, 0.1).has_value());
}

}  // namespace
}  // namespace sharksim::render

namespace sharksim::render {
namespace {

TEST(ViewNames, RoundTripAndUnknownNamesFallBackToTheDefaults) {
  for (CameraMode m : {CameraMode::Follow, CameraMode::Orbit, CameraMode::Top, CameraMode::Overview,
                       CameraMode::Free})
    EXPECT_EQ(cameraModeFromName(cameraModeName(m)), m);
  EXPECT_STREQ(cameraModeName(CameraMode::Top), "top");
  EXPECT_EQ(cameraModeFromName("sideways"), CameraMode::Follow);
  for (PathColouring c :
       {PathColouring::Knots, PathColouring::Time, PathColouring::Speed, PathColouring::Qc})
    EXPECT_EQ(pathColouringFromName(pathColouringName(c)), c);
  EXPECT_STREQ(pathColouringName(PathColouring::Qc), "qc");
  EXPECT_EQ(pathColouringFromName("rainbow"), PathColouring::Knots);
}

}  // namespace
}  // namespace sharksim::render

namespace sharksim::render {
namespace {

// Zooming on the pointer: the point of the track's plane under it stays under it, and the
// camera comes `factor` times closer to it.
TEST(CameraRig, ZoomTowardsKeepsThePointUnderThePointer) {
  vtkNew<vtkCamera> camera;
  CameraPose pose;
  pose.position = {1000.0, -4000.0, 3000.0};
  pose.focal = {1000.0, 0.0, 0.0};
  pose.view_up = {0.0, 0.0, 1.0};
  const double aspect = 16.0 / 9.0;
  apply(pose, camera);
  pose = poseOf(camera);  // orthogonalised view-up
  const double x_ndc = 0.6, y_ndc = -0.3;
  vtkMatrix4x4* before = camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  // The plane point under the pointer, found by marching along its ray.
  auto ndcOf = [&](vtkMatrix4x4* m, const glm::dvec3& p) {
    const double in[4] = {p.x, p.y, p.z, 1.0};
    double out[4];
    m->MultiplyPoint(in, out);
    return glm::dvec2(out[0] / out[3], out[1] / out[3]);
  };
  const CameraPose zoomed = zoomTowards(pose, aspect, x_ndc, y_ndc, 2.0, 0.0);
  // Recover the fixed point: it is on the plane z = 0 and its NDC were (0.6, -0.3).
  vtkNew<vtkCamera> after_camera;
  apply(zoomed, after_camera);
  vtkMatrix4x4* after = after_camera->GetCompositeProjectionTransformMatrix(aspect, -1, 1);
  // Search the plane point with those NDC before the zoom.
  // Newton's method on the plane, with a numerical Jacobian.
  glm::dvec3 at{1000.0, 0.0, 0.0};
  for (int it = 0; it < 30; ++it) {
    const glm::dvec2 e = ndcOf(before, at) - glm::dvec2(x_ndc, y_ndc);
    const double h = 1.0;
    const glm::dvec2 dx = (ndcOf(before, at + glm::dvec3(h, 0, 0)) - ndcOf(before, at)) / h;
    const glm::dvec2 dy = (ndcOf(before, at + glm::dvec3(0, h, 0)) - ndcOf(before, at)) / h;
    const double det = dx.x * dy.y - dy.x * dx.y;
    at.x -= (e.x * dy.y - dy.x * e.y) / det;
    at.y -= (dx.x * e.y - e.x * dx.y) / det;
  }
  ASSERT_LT(glm::length(ndcOf(before, at) - glm::dvec2(x_ndc, y_ndc)), 1e-6);
  EXPECT_LT(glm::length(ndcOf(after, at) - glm::dvec2(x_ndc, y_ndc)), 1e-6);
  EXPECT_NEAR(glm::length(zoomed.position - at), 0.5 * glm::length(pose.position - at), 1e-6);
  // The view direction is kept.
  EXPECT_LT(glm::length(glm::normalize(zoomed.focal - zoomed.position) -
                        glm::normalize(pose.focal - pose.position)),
            1e-9);
}

}  // namespace
}  // namespace sharksim::render
