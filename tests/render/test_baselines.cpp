// Image regression: fixed playback scenes at a fixed size (multisampling off) against the
// PNGs in tests/baselines/, through the one tolerance helper. Each baseline was looked at
// before it was committed; SHARKSIM_UPDATE_BASELINES=1 rewrites them.
#include <gtest/gtest.h>

#include "ImageBaseline.h"
#include "RenderTestSupport.h"
#include "core/map/MapContext.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"

namespace sharksim::render {
namespace {

struct BaselineScene {
  const char* name;
  const char* file;
  double t_s;
  CameraMode camera;
  PathColouring colouring;
  bool map = false;  // Natural Earth land (lon/lat tracks; the graticule is always drawn)
};

test::RgbImage renderScene(const BaselineScene& scene) {
  const QcTable table = test::loadDataTable(scene.file);
  Simulation sim(table);
  OffscreenView view(640, 360);
  PlaybackScene playback;
  PlaybackOptions options;
  options.title = scene.name;
  options.camera = scene.camera;
  options.colouring = scene.colouring;
  if (scene.map) options.map = buildMapContext(table, MapContextOptions{});
  playback.build(sim, table, view.renderer(), options);
  playback.setTime(scene.t_s);
  return test::renderAndRead(view);
}

class Baseline : public ::testing::TestWithParam<BaselineScene> {};

TEST_P(Baseline, MatchesItsImage) {
  if (!test::haveDisplay()) return;
  const BaselineScene& scene = GetParam();
  EXPECT_TRUE(test::matchesBaseline(renderScene(scene), scene.name, test::kSceneImage));
}

INSTANTIATE_TEST_SUITE_P(
    PlaybackScenes, Baseline,
    ::testing::Values(BaselineScene{"thesis_follow_knots", "thesis_appendix_a.csv", 5.0,
                                    CameraMode::Follow, PathColouring::Knots},
                      BaselineScene{"sample_overview_qc", "sample_leopard_shark_auv.csv", 900.0,
                                    CameraMode::Overview, PathColouring::Qc},
                      BaselineScene{"sample_top_speed", "sample_leopard_shark_auv.csv", 600.0,
                                    CameraMode::Top, PathColouring::Speed},
                      BaselineScene{"sample_orbit_time", "sample_leopard_shark_auv.csv", 1500.0,
                                    CameraMode::Orbit, PathColouring::Time},
                      // A real track on its map: Alaska's coast and the graticule under the seal in
                      // the whole-track view; the map view 19 km off Point Hope, at sea, with
                      // minutes of arc.
                      BaselineScene{"seal_overview_land", "bearded_seal_argos_alaska.csv", 1e6,
                                    CameraMode::Overview, PathColouring::Knots, true},
                      BaselineScene{"seal_top_graticule", "bearded_seal_argos_alaska.csv", 945671.0,
                                    CameraMode::Top, PathColouring::Time, true}),
    [](const auto& info) { return std::string(info.param.name); });

// The helper itself: a changed image fails, an identical one passes.
TEST(ImageBaselineHelper, FailsOnADifferentImageAndPassesTheSame) {
  if (!test::haveDisplay()) return;
  test::RgbImage image = renderScene({"thesis_follow_knots", "thesis_appendix_a.csv", 5.0,
                                      CameraMode::Follow, PathColouring::Knots});
  EXPECT_TRUE(test::matchesBaseline(image, "thesis_follow_knots", test::kSceneImage));
  for (std::size_t i = 0; i < image.pixels.size() / 20; ++i) image.pixels[i] = {255, 0, 0};
  EXPECT_FALSE(test::matchesBaseline(image, "thesis_follow_knots", test::kSceneImage));
}

}  // namespace
}  // namespace sharksim::render
