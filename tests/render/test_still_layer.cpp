// The still layer (render/StillLayer.h): frames that copy the kept still part in must show what
// a whole frame shows, on the sample, the real tracks (with their land) and a big walk, while
// the animal moves, after the path's colours change and after the view is resized.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include "RenderTestSupport.h"
#include "core/map/MapContext.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"
#include "render/SharkActor.h"
#include "render/StillLayer.h"

namespace sharksim::render {
namespace {

constexpr int kWidth = 762, kHeight = 389;

struct Track {
  const char* name;
  QcTable table;
  bool map;
};

// Two views of one track: `kept` with the still layer, `whole` with every frame drawn whole.
struct TwinViews {
  explicit TwinViews(const Track& track, CameraMode mode = CameraMode::Overview)
      : sim(track.table, test::smallShark()) {
    PlaybackOptions options;
    options.camera = mode;
    options.title = track.name;
    if (track.map && track.table.coordinates == CoordinateKind::Geographic)
      options.map = buildMapContext(track.table, MapContextOptions{});
    kept_scene.build(sim, track.table, kept.renderer(), options);
    whole_scene.build(sim, track.table, whole.renderer(), options);
    whole_scene.stillLayer().setEnabled(false);
  }
  // The same change to both scenes.
  template <class Change>
  void both(Change change) {
    change(kept_scene);
    change(whole_scene);
  }
  // Both at clock time `t_s`, a playback step of 1/30 s after the last.
  void step(double t_s) {
    both([t_s](PlaybackScene& scene) { scene.setTime(t_s, 1.0 / 30.0); });
  }
  // `frames` steps from `t0_s`, `dt_s` apart, each frame compared.
  ::testing::AssertionResult play(double t0_s, double dt_s, int frames, const std::string& what) {
    for (int k = 0; k < frames; ++k) {
      step(t0_s + k * dt_s);
      auto result = same(what + " " + std::to_string(k));
      if (!result) return result;
    }
    return ::testing::AssertionSuccess();
  }
  ::testing::AssertionResult same(const std::string& what) {
    const test::RgbImage a = test::renderAndRead(kept);
    const test::RgbImage b = test::renderAndRead(whole);
    if (a.width != b.width || a.height != b.height)
      return ::testing::AssertionFailure() << what << ": sizes differ";
    std::size_t differ = 0;
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.pixels[i][c]) - b.pixels[i][c]));
      worst = std::max(worst, d);
      if (d > 0) ++differ;
    }
    // Byte for byte: the same Mesa draws the same props into the same pixels either way.
    if (differ > 0) {
      std::string file = what;
      std::replace(file.begin(), file.end(), ' ', '_');
      kept.writePng(test::renderOutputPath("still_layer_" + file + "_kept.png"));
      whole.writePng(test::renderOutputPath("still_layer_" + file + "_whole.png"));
      return ::testing::AssertionFailure()
             << what << ": " << differ << " pixels differ (worst by " << worst << ")";
    }
    return ::testing::AssertionSuccess();
  }

  Simulation sim;
  OffscreenView kept{kWidth, kHeight}, whole{kWidth, kHeight};
  PlaybackScene kept_scene, whole_scene;
};

Track trackNamed(const std::string& which) {
  if (which == "sample")
    return {"sample", test::loadDataTable("sample_leopard_shark_auv.csv"), false};
  if (which == "seal")
    return {"seal", test::loadDataTable("bearded_seal_argos_alaska.csv", "EB2011_3000"), true};
  if (which == "storm")
    return {"storm", test::loadDataTable("atlantic_storm_tracks_hurdat2.csv", "Bonnie_1992"), true};
  return {"walk", test::randomWalk(200000, 5), false};
}

class StillLayerTracks : public ::testing::TestWithParam<const char*> {};

TEST_P(StillLayerTracks, ReusedOverviewFramesShowWhatWholeFramesShow) {
  if (!test::haveDisplay()) return;
  const Track track = trackNamed(GetParam());
  TwinViews views(track);
  const double t0 = views.sim.startTime_s(), t1 = views.sim.endTime_s();
  // Playback across a fifth of the track: the animal, the path's colours near it and the HUD
  // change every frame, the rest stays.
  constexpr int kFrames = 24;
  ASSERT_TRUE(views.play(t0 + 0.4 * (t1 - t0), 0.2 * (t1 - t0) / kFrames, kFrames,
                         std::string(track.name) + " frame"));
  const StillLayerStats& stats = views.kept_scene.stillLayer().stats();
  // The first frames are whole (the camera settles) and one keeps the still part; most of the
  // rest copy it in.
  EXPECT_GE(stats.capture_frames, 1u);
  EXPECT_GE(stats.reuse_frames, kFrames / 2u);
  EXPECT_GE(stats.kept_props, 1u);
  EXPECT_EQ(views.whole_scene.stillLayer().stats().reuse_frames, 0u);
  views.kept.writePng(test::renderOutputPath(std::string("still_layer_") + track.name + ".png"));
}

INSTANTIATE_TEST_SUITE_P(RealAndSample, StillLayerTracks,
                         ::testing::Values("sample", "seal", "storm", "walk"));

TEST(StillLayer, AChangeToAKeptPropShowsInTheNextFrame) {
  if (!test::haveDisplay()) return;
  const Track track = trackNamed("walk");
  TwinViews views(track);
  const double t = 0.5 * (views.sim.startTime_s() + views.sim.endTime_s());
  ASSERT_TRUE(views.play(t, 1.0, 6, "before"));
  const std::size_t reused = views.kept_scene.stillLayer().stats().reuse_frames;
  ASSERT_GE(reused, 1u);
  // Every piece of path changes colour (and the glyphs are rebuilt for the new legend).
  views.both([](PlaybackScene& scene) { scene.setColouring(PathColouring::Qc); });
  views.step(t + 6);
  EXPECT_TRUE(views.same("after the colouring changed"));
  // The fix the table selected gets its halo, drawn whole.
  views.both([](PlaybackScene& scene) { scene.highlightFix(100000); });
  views.step(t + 7);
  EXPECT_TRUE(views.same("with a highlighted fix"));
  ASSERT_TRUE(views.play(t + 8, 1.0, 6, "after"));
  EXPECT_GT(views.kept_scene.stillLayer().stats().reuse_frames, reused);
}

// The largest visible actor but the shark: on the walk, a flat piece of path, kept.
vtkActor* largestStillActor(PlaybackScene& scene, vtkRenderer* renderer) {
  vtkActor* largest = nullptr;
  vtkIdType most = -1;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal();
  while (vtkProp* prop = props->GetNextProp()) {
    auto* actor = vtkActor::SafeDownCast(prop);
    if (!actor || !actor->GetVisibility() || actor == scene.shark()->actor()) continue;
    auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0));
    if (data && data->GetNumberOfPoints() > most) most = data->GetNumberOfPoints(), largest = actor;
  }
  return largest;
}

TEST(StillLayer, AKeptActorChangedInPlaceShowsInTheNextFrame) {
  if (!test::haveDisplay()) return;
  const Track track = trackNamed("walk");
  TwinViews views(track);
  const double t = 0.5 * (views.sim.startTime_s() + views.sim.endTime_s());
  ASSERT_TRUE(views.play(t, 1.0, 6, "before"));
  const StillLayerStats before = views.kept_scene.stillLayer().stats();
  ASSERT_GE(before.reuse_frames, 1u);
  // Nothing is added, removed or hidden: only the kept actor's modification time says it.
  views.both([&](PlaybackScene& scene) {
    vtkRenderer* renderer =
        &scene == &views.kept_scene ? views.kept.renderer() : views.whole.renderer();
    vtkActor* actor = largestStillActor(scene, renderer);
    ASSERT_NE(actor, nullptr);
    actor->GetMapper()->ScalarVisibilityOff();
    actor->GetProperty()->SetColor(1.0, 0.0, 1.0);
  });
  EXPECT_TRUE(views.play(t + 6, 1.0, 4, "after the recolouring"));
  const StillLayerStats after = views.kept_scene.stillLayer().stats();
  EXPECT_GE(after.capture_frames, before.capture_frames + 1);  // the kept part was redrawn
  EXPECT_GT(after.reuse_frames, before.reuse_frames + 1);      // and is reused again
}

TEST(StillLayer, AResizedOrMovedViewIsDrawnWhole) {
  if (!test::haveDisplay()) return;
  const Track track = trackNamed("seal");
  TwinViews views(track);
  const double t = 0.5 * (views.sim.startTime_s() + views.sim.endTime_s());
  ASSERT_TRUE(views.play(t, 600.0, 5, "before"));
  const StillLayerStats before = views.kept_scene.stillLayer().stats();
  ASSERT_GE(before.reuse_frames, 1u);
  for (OffscreenView* view : {&views.kept, &views.whole}) view->resize(kWidth + 40, kHeight);
  views.step(t + 3000.0);
  EXPECT_TRUE(views.same("resized"));
  EXPECT_EQ(views.kept_scene.stillLayer().stats().whole_frames, before.whole_frames + 1);
  // The free camera, zoomed: the kept part is of the old view.
  views.both([](PlaybackScene& scene) { scene.zoomAt(100, 100, 1.5); });
  views.step(t + 3600.0);
  EXPECT_TRUE(views.same("zoomed"));
  EXPECT_EQ(views.kept_scene.stillLayer().stats().whole_frames, before.whole_frames + 2);
}

TEST(StillLayer, AFollowingCameraDrawsEveryFrameWhole) {
  if (!test::haveDisplay()) return;
  const Track track = trackNamed("sample");  // the scenes keep a reference to its table
  TwinViews views(track, CameraMode::Follow);
  const double t = views.sim.startTime_s() + 30.0;
  ASSERT_TRUE(views.play(t, 1.0 / 30.0, 8, "follow"));
  EXPECT_EQ(views.kept_scene.stillLayer().stats().reuse_frames, 0u);
}

TEST(StillLayer, TheEnvironmentCanTurnItOff) {
  ::setenv("SHARKSIM_STILL_LAYER", "0", 1);
  const StillLayer off;
  ::setenv("SHARKSIM_STILL_LAYER", "1", 1);
  const StillLayer on;
  ::unsetenv("SHARKSIM_STILL_LAYER");
  const StillLayer by_default;
  EXPECT_FALSE(off.enabled());
  EXPECT_TRUE(on.enabled());
  EXPECT_TRUE(by_default.enabled());
}

}  // namespace
}  // namespace sharksim::render
