// The playback scene as a whole: the shark where the path says, the camera modes framing it,
// seek and play drawing the same picture, and the display lift for data without depth.
#include <gtest/gtest.h>

#include <cmath>

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include "render/PathLod.h"

#include "RenderTestSupport.h"
#include "core/path/DisplayOffset.h"
#include "render/Hud.h"
#include "render/OffscreenView.h"
#include "render/Overlay2D.h"
#include "render/PlaybackScene.h"
#include "render/SharkActor.h"
#include "render/TrackScene.h"

namespace sharksim::render {
namespace {

SimulationOptions smallShark() {
  SimulationOptions options;
  options.mesh_vertices = 4000;
  return options;
}

std::array<double, 2> toDisplay(vtkRenderer* renderer, const glm::dvec3& world) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(world.x, world.y, world.z);
  const double* d = c->GetComputedDoubleDisplayValue(renderer);
  return {d[0], d[1]};
}

TEST(PlaybackScene, FollowViewFramesTheSharkAtItsPathPosition) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  Simulation sim(table, smallShark());
  OffscreenView view(640, 360);
  PlaybackScene scene;
  scene.build(sim, table, view.renderer());
  scene.setTime(300.0);
  view.render();
  double b[6];
  scene.shark()->worldBounds(b);
  const glm::dvec3 centre(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]));
  // The model is one body length (1 m) long and lies at the path's root.
  EXPECT_LT(glm::length(centre - scene.frame().state.root), 0.6);
  EXPECT_NEAR(std::hypot(b[1] - b[0], b[3] - b[2]), 1.0, 0.25);
  // Behind and above: the shark is in the middle third of the picture, its nose further up
  // the screen than its tail (it swims away from the camera).
  const auto shark_px = toDisplay(view.renderer(), centre);
  EXPECT_GT(shark_px[0], 640.0 / 3);
  EXPECT_LT(shark_px[0], 2 * 640.0 / 3);
  EXPECT_GT(shark_px[1], 360.0 / 4);
  EXPECT_LT(shark_px[1], 3 * 360.0 / 4);
  const glm::dmat4& m = scene.frame().model_to_world;
  const glm::dvec3 nose(m * glm::dvec4(0, 0, 0, 1)), tail(m * glm::dvec4(1, 0, 0, 1));
  EXPECT_GT(toDisplay(view.renderer(), nose)[1], toDisplay(view.renderer(), tail)[1]);
}

TEST(PlaybackScene, TopViewLooksDownOnTheSharkWithNorthUp) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  Simulation sim(table, smallShark());
  OffscreenView view(400, 400);
  PlaybackScene scene;
  PlaybackOptions options;
  options.camera = CameraMode::Top;
  scene.build(sim, table, view.renderer(), options);
  scene.setTime(800.0);
  view.render();
  const glm::dvec3 root = scene.frame().state.root;
  const auto at = toDisplay(view.renderer(), root);
  EXPECT_NEAR(at[0], 200.0, 2.0);
  EXPECT_NEAR(at[1], 200.0, 2.0);
  const auto north = toDisplay(view.renderer(), root + glm::dvec3(0, 5, 0));
  EXPECT_NEAR(north[0], at[0], 1.0);
  EXPECT_GT(north[1], at[1] + 20.0);
}

TEST(PlaybackScene, SeekDrawsWhatPlayingDraws) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  PlaybackOptions options;
  options.camera = CameraMode::Top;  // follows the root exactly: no smoothing history
  std::vector<std::uint8_t> played, seeked;
  {
    Simulation sim(table, smallShark());
    OffscreenView view(320, 240);
    PlaybackScene scene;
    scene.build(sim, table, view.renderer(), options);
    for (int k = 0; k <= 90; ++k) scene.setTime(120.0 + k / 30.0, 1.0 / 30.0);
    view.render();
    view.readRgb(played);
  }
  {
    Simulation sim(table, smallShark());
    OffscreenView view(320, 240);
    PlaybackScene scene;
    scene.build(sim, table, view.renderer(), options);
    scene.setTime(123.0);
    view.render();
    view.readRgb(seeked);
  }
  ASSERT_EQ(played.size(), seeked.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < played.size(); ++i) differing += played[i] != seeked[i];
  EXPECT_EQ(differing, 0u);
}

TEST(PlaybackScene, PositionMarkOnlyWhenTheSharkIsDrawnSmall) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  Simulation sim(table, smallShark());
  OffscreenView view(640, 360);
  PlaybackScene scene;
  PlaybackOptions options;
  options.camera = CameraMode::Overview;
  scene.build(sim, table, view.renderer(), options);
  scene.setTime(300.0);
  view.render();
  std::vector<std::uint8_t> with_ring;
  view.readRgb(with_ring);
  // Near the shark's projected position the overview shows the position mark's dark ring (it
  // frames the enlarged animal, at least 11 px out).
  const auto at = toDisplay(view.renderer(), scene.frame().state.root);
  std::size_t black = 0;
  for (int dy = -30; dy <= 30; ++dy) {
    for (int dx = -30; dx <= 30; ++dx) {
      const int x = int(at[0]) + dx, y = int(at[1]) + dy;
      if (x < 0 || y < 0 || x >= 640 || y >= 360) continue;
      const std::size_t i = 3 * (std::size_t(y) * 640 + std::size_t(x));
      black += with_ring[i] < 40 && with_ring[i + 1] < 40 && with_ring[i + 2] < 40;
    }
  }
  EXPECT_GT(black, 20u);
  scene.setCameraMode(CameraMode::Follow);
  scene.setTime(300.0);
  view.render();
  std::vector<std::uint8_t> close_up;
  view.readRgb(close_up);
  EXPECT_NE(close_up, with_ring);
}

TEST(PlaybackScene, FollowViewDrawsOnlyTheTrackNearTheShark) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::randomWalk(120000, 3);
  Simulation sim(table, smallShark());
  OffscreenView view(640, 360);
  PlaybackScene scene;
  scene.build(sim, table, view.renderer());
  scene.setTime(0.5 * (sim.startTime_s() + sim.endTime_s()));
  view.render();
  double range[2];
  view.renderer()->GetActiveCamera()->GetClippingRange(range);
  EXPECT_LE(range[1], 400.0 + 1e-9);  // 400 body lengths
  const std::size_t follow_points = scene.pathLod().drawnPointCount();
  EXPECT_LT(scene.pathLod().drawnActorCount(), scene.pathLod().chunkCount());
  scene.setCameraMode(CameraMode::Overview);
  scene.setTime(0.5 * (sim.startTime_s() + sim.endTime_s()));
  view.render();
  view.renderer()->GetActiveCamera()->GetClippingRange(range);
  EXPECT_GT(range[1], 400.0);  // the whole track
  EXPECT_GT(scene.pathLod().drawnPointCount(), 0u);
  EXPECT_GT(follow_points, 0u);
}

TEST(PlaybackScene, DataWithoutDepthAreLiftedForDisplayOnly) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("thesis_appendix_a.csv");
  Simulation sim(table, smallShark());
  ASSERT_TRUE(sim.liftsDisplay());
  const QcTable lifted = liftedForDisplay(table, sim);
  std::size_t knot = 0;
  for (std::size_t i = 0; i < table.size(); ++i) {
    if (!table.used[i]) continue;
    EXPECT_NEAR(lifted.fixes[i].z_m - table.fixes[i].z_m, displayLift_m(double(knot)), 1e-12);
    ++knot;
  }
  OffscreenView view(320, 240);
  PlaybackScene scene;
  scene.build(sim, table, view.renderer());
  scene.setTime(0.5 * (sim.startTime_s() + sim.endTime_s()));
  EXPECT_NEAR(scene.frame().model_to_world[3][2] - scene.frame().state.root.z,
              displayLift_m(scene.frame().state.marker), 0.05);
}

// Played at x1000, the scene draws the tail beat slowed (a 1 m shark beats at most 1.2 Hz:
// 1200 Hz on screen) and its read-out says so; back at x1 the beat is the true one.
TEST(PlaybackScene, FastPlaybackDrawsTheTailBeatSlowedAndSaysSo) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  Simulation sim(table, smallShark());
  OffscreenView view(320, 240);
  PlaybackScene scene;
  scene.build(sim, table, view.renderer());
  scene.setPlaybackRate(1000.0);
  scene.setTime(300.0, 1.0 / 60.0);
  EXPECT_DOUBLE_EQ(scene.frame().shown_phase_scale, kShownTailBeatCap_hz / 1200.0);
  EXPECT_DOUBLE_EQ(scene.frame().tail_beat_hz, sim.phases().frequency_hz(300.0));
  EXPECT_TRUE(makeHudReadout(scene.frame(), table, 1.0).tail_beat_slowed);
  scene.setPlaybackRate(1.0);
  scene.setTime(300.0);
  EXPECT_DOUBLE_EQ(scene.frame().shown_phase_scale, 1.0);
  EXPECT_FALSE(makeHudReadout(scene.frame(), table, 1.0).tail_beat_slowed);
}

// In a narrow view the legend covered the title: the title is cut in the
// middle to the room left of the legend, and shown whole again in a wide view.
TEST(PlaybackScene, ANarrowViewCutsTheTitleClearOfTheLegend) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  Simulation sim(table, smallShark());
  const std::string title = "bearded_seal_argos_alaska.csv - EB2011_3000";
  PlaybackOptions options;
  options.title = title;
  for (const int width : {360, 1400}) {
    OffscreenView view(width, 300);
    PlaybackScene scene;
    scene.build(sim, table, view.renderer(), options);
    scene.setTime(300.0);
    const std::string shown = scene.track().shownTitle();
    if (width == 1400) {
      EXPECT_EQ(shown, title);
      continue;
    }
    ASSERT_NE(shown, title);
    EXPECT_EQ(shown.rfind("bearded", 0), 0u) << shown;  // both ends kept
    EXPECT_EQ(shown.substr(shown.size() - 4), "3000") << shown;
    // At the overlay scale of a small output (0.7 here, a compact legend).
    const double s = overlayScale(width, 300);
    OverlayFont font;
    font.size_px = scaledFontPx(18, s);
    font.bold = true;
    // Right of x = 12, clear of the legend (10 px from the right edge, 8 px of air), scaled.
    const int legend_px = scene.track().legendWidthPx();
    EXPECT_GT(legend_px, 60);
    EXPECT_LE(12 * s + textWidthPx(shown, font), width - 18 * s - legend_px + 1) << shown;
    view.render();
    view.writePng(test::renderOutputPath("playback_narrow_title.png"));
  }
}

}  // namespace
}  // namespace sharksim::render
