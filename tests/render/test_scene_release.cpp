// A cleared playback scene hands its preparation to a BackgroundRelease (core/util): it is
// freed, nothing the scene added stays in the renderer, and the scene builds and draws again.
#include <gtest/gtest.h>

#include <chrono>
#include <memory>
#include <thread>

#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include "RenderTestSupport.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"

namespace sharksim::render {
namespace {

// The scene hands its preparation (geometry, path levels, lifted table) to a worker when
// cleared: it is freed, and the scene builds and draws again meanwhile.
TEST(SceneRelease, AClearedSceneFreesItsPreparationAndBuildsAgain) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  SimulationOptions model;
  model.mesh_vertices = 4000;
  Simulation sim(table, model);
  OffscreenView view(320, 180);
  PlaybackScene scene;
  std::shared_ptr<PlaybackPrep> prep = preparePlaybackScene(sim, table, {});
  const std::weak_ptr<PlaybackPrep> watch = prep;
  scene.build(sim, table, view.renderer(), {}, std::move(prep));
  scene.setTime(300.0);
  view.render();
  scene.clear();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!watch.expired() && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(watch.expired());
  // Everything the scene added is gone, the close-up's fixes too (they were left behind).
  EXPECT_EQ(view.renderer()->GetViewProps()->GetNumberOfItems(), 0);
  scene.build(sim, table, view.renderer());
  scene.setTime(300.0);
  view.render();
  EXPECT_GT(view.renderer()->GetViewProps()->GetNumberOfItems(), 10);
  scene.clear();
  EXPECT_EQ(view.renderer()->GetViewProps()->GetNumberOfItems(), 0);
}

}  // namespace
}  // namespace sharksim::render
