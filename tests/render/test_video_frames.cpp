// The one video frame loop (render/VideoFrames.h) that the window and sharksim-cli video share.
#include <gtest/gtest.h>

#include <filesystem>

#include "RenderTestSupport.h"
#include "render/VideoFrames.h"

namespace sharksim::render {
namespace {

TEST(VideoFrames, CountIsTheRangeOverTheSpeedTimesTheRate) {
  EXPECT_EQ(videoFrameCount({0.0, 10.0, 30.0, 1.0}), 300u);
  EXPECT_EQ(videoFrameCount({100.0, 110.0, 30.0, 4.0}), 75u);  // 2.5 s of video
  EXPECT_EQ(videoFrameCount({0.0, 10.0, 24.0, 7.0}), 34u);     // 34.29 rounds down
  EXPECT_EQ(videoFrameCount({0.0, 0.001, 30.0, 1.0}), 1u);     // never none of a real range
  EXPECT_EQ(videoFrameCount({5.0, 5.0, 30.0, 1.0}), 0u);
  EXPECT_EQ(videoFrameCount({5.0, 4.0, 30.0, 1.0}), 0u);
  EXPECT_EQ(videoFrameCount({0.0, 10.0, 0.0, 1.0}), 0u);
  EXPECT_EQ(videoFrameCount({0.0, 10.0, 30.0, -1.0}), 0u);
}

TEST(VideoFrames, EveryFrameIsHandedOnAndAStopLeavesNoFile) {
  if (!test::haveDisplay()) return;
  const QcTable table = test::loadDataTable("sample_leopard_shark_auv.csv");
  Simulation sim(table, test::smallShark());
  OffscreenView view(96, 64);
  PlaybackScene scene;
  scene.build(sim, table, view.renderer(), {});
  const VideoRange range{300.0, 301.0, 5.0, 1.0};
  const std::string whole = test::renderOutputPath("video_frames_whole.ogv");
  const std::string stopped = test::renderOutputPath("video_frames_stopped.ogv");
  std::filesystem::remove(whole);
  std::filesystem::remove(stopped);

  std::vector<std::size_t> seen;
  {
    VideoEncoder encoder(whole, videoOptionsFor(view, range.fps));
    EXPECT_TRUE(
        writeVideoFrames(scene, view, range, encoder, [&](std::size_t done, std::size_t total) {
          EXPECT_EQ(total, 5u);
          seen.push_back(done);
          return true;
        }));
  }
  EXPECT_EQ(seen, (std::vector<std::size_t>{1, 2, 3, 4, 5}));
  EXPECT_GT(std::filesystem::file_size(whole), 0u);

  {
    VideoEncoder encoder(stopped, videoOptionsFor(view, range.fps));
    EXPECT_FALSE(writeVideoFrames(scene, view, range, encoder,
                                  [](std::size_t done, std::size_t) { return done < 3; }));
  }
  EXPECT_FALSE(std::filesystem::exists(stopped));
  VideoEncoder encoder(stopped, videoOptionsFor(view, range.fps));
  EXPECT_THROW(writeVideoFrames(scene, view, {1.0, 1.0, 5.0, 1.0}, encoder), std::invalid_argument);
}

}  // namespace
}  // namespace sharksim::render
