// A replaced scene's data are freed on a worker (issue 16: a ten-million-fix track's 1.5 GB took
// the window's thread 145 ms to free): the last reference is dropped off the calling thread, a
// shared one is left to its other holders, and nothing outlives the releaser.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include "RenderTestSupport.h"
#include "render/BackgroundRelease.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"

namespace sharksim::render {
namespace {

// Records where and whether it was destroyed.
struct Watched {
  Watched(std::atomic<bool>* f, std::thread::id* on, std::chrono::milliseconds l = {})
      : freed(f), freed_on(on), linger(l) {}
  Watched(const Watched&) = delete;
  Watched& operator=(const Watched&) = delete;
  std::atomic<bool>* freed;
  std::thread::id* freed_on;
  std::chrono::milliseconds linger;
  ~Watched() {
    std::this_thread::sleep_for(linger);
    *freed_on = std::this_thread::get_id();
    freed->store(true);
  }
};

TEST(BackgroundRelease, TheLastReferenceIsFreedOnAnotherThread) {
  std::atomic<bool> freed{false};
  std::thread::id freed_on;
  BackgroundRelease release;
  release.release(std::make_shared<Watched>(&freed, &freed_on));
  release.wait();
  EXPECT_TRUE(freed.load());
  EXPECT_NE(freed_on, std::this_thread::get_id());
}

TEST(BackgroundRelease, DataStillHeldElsewhereIsLeftToItsHolder) {
  std::atomic<bool> freed{false};
  std::thread::id freed_on;
  BackgroundRelease release;
  auto kept = std::make_shared<Watched>(&freed, &freed_on);
  release.release(kept);
  release.wait();
  EXPECT_FALSE(freed.load());
  EXPECT_EQ(kept.use_count(), 1);
  kept.reset();
  EXPECT_TRUE(freed.load());
  EXPECT_EQ(freed_on, std::this_thread::get_id());
}

TEST(BackgroundRelease, ItsDestructorWaitsForWhatIsBeingFreed) {
  std::atomic<bool> freed{false};
  std::thread::id freed_on;
  {
    BackgroundRelease release;
    release.release(std::make_shared<Watched>(&freed, &freed_on, std::chrono::milliseconds(200)));
    EXPECT_FALSE(freed.load());  // still sleeping in its destructor
  }
  EXPECT_TRUE(freed.load());
}

// The scene hands its preparation (geometry, path levels, lifted table) to a worker when
// cleared: it is freed, and the scene builds and draws again meanwhile.
TEST(BackgroundRelease, AClearedSceneFreesItsPreparationAndBuildsAgain) {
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
