// Long tracks in the window: a 290-day seal opens at fit and its tail beat is drawn slowed
// (and said to be), the 35-minute sample keeps real time, and a rate the user picks is kept.
#include <gtest/gtest.h>

#include <QComboBox>

#include "PlaybackBar.h"
#include "WindowTestSupport.h"
#include "core/sim/PlaybackClock.h"
#include "render/Hud.h"
#include "render/PlaybackScene.h"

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

}  // namespace
}  // namespace sharksim::app
