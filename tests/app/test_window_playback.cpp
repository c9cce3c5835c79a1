// Long tracks in the window: a 290-day seal opens at fit and its tail beat is drawn slowed
// (and said to be), the 35-minute sample keeps real time, and a rate the user picks is kept.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QImage>
#include <vector>

#include "PlaybackBar.h"
#include "PlaybackView.h"
#include "WindowTestSupport.h"
#include "core/sim/PlaybackClock.h"
#include "render/Hud.h"
#include "render/PlaybackScene.h"
#include "render/StillLayer.h"

namespace sharksim::app {
namespace {

using namespace window_test;

TEST_F(MainWindowTest, ASealOpensAtFitAndItsTailBeatIsShownSlowed) {
  ASSERT_TRUE(window_->openFile(kSeals, "EB2011_3001")) << window_->lastError().toStdString();
  const PlaybackClock& clock = window_->playbackBar()->clock();
  EXPECT_TRUE(clock.fitting());
  EXPECT_NEAR(clock.rate(), clock.duration_s() / 60.0, 1e-6);
  EXPECT_GT(clock.duration_s(), 200.0 * 86400.0);  // 230 days
  window_->playbackBar()->seek(100.0 * 86400.0);
  const SimFrame& frame = window_->scene()->frame();
  EXPECT_LT(frame.shown_phase_scale, 1e-5);  // x400,000: 3 Hz of a 1.2 Hz beat
  EXPECT_TRUE(render::makeHudReadout(frame, *window_->table(), 1.0).tail_beat_slowed);
  // The automatic fit is not the user's choice: the sample opens at x1 after it.
  ASSERT_TRUE(window_->openFile(kSample));
  EXPECT_FALSE(window_->playbackBar()->clock().fitting());
  EXPECT_DOUBLE_EQ(window_->playbackBar()->clock().rate(), 1.0);
  EXPECT_DOUBLE_EQ(window_->scene()->frame().shown_phase_scale, 1.0);
}

TEST_F(MainWindowTest, ARateThePlayerPicksIsKeptForTheNextTrack) {
  ASSERT_TRUE(window_->openFile(kSample));
  QComboBox* box = window_->playbackBar()->rateBox();
  const int x5 = box->findData(5.0);
  ASSERT_GE(x5, 0);
  box->setCurrentIndex(x5);
  emit box->activated(x5);
  EXPECT_DOUBLE_EQ(window_->settings().playback_rate, 5.0);
  EXPECT_FALSE(window_->settings().playback_fit);
  // x5 still plays the sample in 7 min; at x5 a 1 m shark's 1.2 Hz beat would be 6 Hz.
  window_->playbackBar()->seek(300.0);
  EXPECT_DOUBLE_EQ(window_->scene()->frame().shown_phase_scale, 3.0 / 6.0);
  emit box->activated(0);  // fit, picked: every track opens at fit
  EXPECT_TRUE(window_->settings().playback_fit);
  ASSERT_TRUE(window_->openFile(kSample));
  EXPECT_TRUE(window_->playbackBar()->clock().fitting());
}

// The still layer in the window's own framebuffer (Qt's, not an offscreen one): the overview
// plays with the still part copied in, and its frames are those drawn whole. (Once a skipped
// clear left the depth test off in Qt's context only: the rings were drawn over the animal.)
TEST_F(MainWindowTest, TheOverviewPlaysWithItsStillPartKeptAndLooksTheSame) {
  ASSERT_TRUE(window_->openFile(kSeals, "EB2011_3000")) << window_->lastError().toStdString();
  ASSERT_TRUE(waitForRenderer(*window_));
  ASSERT_FALSE(window_->playbackBar()->clock().playing());
  render::PlaybackScene& scene = *window_->scene();
  scene.setCameraMode(render::CameraMode::Overview);
  const double t0 = window_->playbackBar()->clock().start_s();
  scene.setTime(t0, 0.0);  // a seek: the camera is at the overview, not on its way
  const auto play = [&] {
    std::vector<QImage> frames;
    for (int k = 0; k < 10; ++k) {
      scene.setTime(t0 + 86400.0 * (20 + k), 1.0 / 30.0);
      frames.push_back(window_->trackView()->renderedFrame());
    }
    return frames;
  };
  const std::vector<QImage> kept = play();
  EXPECT_GE(scene.stillLayer().stats().reuse_frames, 5u);
  scene.stillLayer().setEnabled(false);
  const std::vector<QImage> whole = play();
  for (std::size_t k = 0; k < kept.size(); ++k) {
    ASSERT_FALSE(kept[k].isNull());
    ASSERT_EQ(kept[k].size(), whole[k].size());
    int differ = 0;
    for (int y = 0; y < kept[k].height(); ++y)
      for (int x = 0; x < kept[k].width(); ++x)
        differ += kept[k].pixel(x, y) != whole[k].pixel(x, y);
    // What moves is drawn after what is kept, so where two props meet at one depth (the path
    // on the graticule, 2,000 km away) the other wins: a pixel or two, not a prop.
    EXPECT_LE(differ, 20) << "frame " << k;
    if (differ > 20) {
      kept[k].save(outputPath(QString("still_part_kept_%1.png").arg(k)));
      whole[k].save(outputPath(QString("still_part_whole_%1.png").arg(k)));
    }
  }
}

}  // namespace
}  // namespace sharksim::app
