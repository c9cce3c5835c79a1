// The playback bar on long and short tracks: the track's rate ladder and fit in the picker,
// dates on the read-out and the timeline, and which rate changes count as the user's choice.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QLabel>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>

#include "PlaybackBar.h"
#include "core/track/TimeParse.h"

namespace sharksim::app {
namespace {

const double kSealStart = *parseUtcDateTime("2011-06-16T22:55:10Z");
constexpr double kSealTrack_s = 290.0 * 86400.0;

TEST(PlaybackBar, ALongTrackOffersFitAndRatesUpToTenSecondsOfPlay) {
  PlaybackBar bar;
  bar.setTrack(0.0, kSealTrack_s, TimeKind::UtcDateTime, kSealStart);
  QComboBox* box = bar.rateBox();
  EXPECT_EQ(box->itemText(0), "fit (x418,000)");
  EXPECT_EQ(box->itemText(box->count() - 1), "x5,000,000");  // the seal in 5 s
  EXPECT_EQ(box->itemText(2), "x0.25");
  bar.setFit();
  EXPECT_TRUE(bar.clock().fitting());
  EXPECT_DOUBLE_EQ(bar.clock().rate(), kSealTrack_s / 60.0);
  EXPECT_EQ(box->currentIndex(), 0);
  bar.faster();  // from fit to the next rung above it
  EXPECT_DOUBLE_EQ(bar.clock().rate(), 5e5);
  EXPECT_EQ(box->currentText(), "x500,000");
  bar.setRate(1e9);
  EXPECT_DOUBLE_EQ(bar.clock().rate(), 5e6);
}

TEST(PlaybackBar, TheSampleKeepsItsLadderToAThousand) {
  PlaybackBar bar;
  bar.setTrack(0.0, 2096.7, TimeKind::Seconds, 0.0);
  QComboBox* box = bar.rateBox();
  EXPECT_EQ(box->itemText(box->count() - 1), "x1,000");
  EXPECT_EQ(box->itemText(0), "fit (x34.9)");
  bar.setRate(3.0);  // an older setting off the ladder snaps to a rung the picker shows
  EXPECT_DOUBLE_EQ(bar.clock().rate(), 2.0);
  EXPECT_EQ(box->currentText(), "x2");
}

TEST(PlaybackBar, DatesOnTheReadOutAndTheTimeline) {
  PlaybackBar bar;
  bar.setTrack(0.0, kSealTrack_s, TimeKind::UtcDateTime, kSealStart);
  EXPECT_EQ(bar.timeLabel()->text(), "2011-06-16 22:55 UTC");  // minutes on a long track
  bar.seek(100.0 * 86400.0 + 3600.0);
  EXPECT_EQ(bar.timeLabel()->text(), "2011-09-24 23:55 UTC");
  const int middle = bar.slider()->maximum() / 2;
  EXPECT_EQ(bar.sliderText(middle).toStdString(),
            "2011-11-08 22:55 UTC, 145 days after the first fix (of 290 days)");
  // A short track in seconds reads to the tenth; a long one adds the span.
  bar.setTrack(0.0, 2096.7, TimeKind::Seconds, 0.0);
  bar.seek(743.24);
  EXPECT_EQ(bar.timeLabel()->text(), "t = 743.2 s");
  bar.setTrack(0.0, 3.0 * 86400.0, TimeKind::Seconds, 0.0);
  bar.seek(2.5 * 86400.0);
  EXPECT_EQ(bar.timeLabel()->text(), "t = 216000.0 s (2.5 days)");
  // A day-long date track reads to the second.
  bar.setTrack(0.0, 2096.7, TimeKind::UtcDateTime, kSealStart);
  bar.seek(5.0);
  EXPECT_EQ(bar.timeLabel()->text(), "2011-06-16 22:55:15 UTC");
}

TEST(PlaybackBar, OnlyTheUsersPicksAreChoices) {
  PlaybackBar bar;
  bar.setTrack(0.0, kSealTrack_s, TimeKind::UtcDateTime, kSealStart);
  QSignalSpy chosen(&bar, &PlaybackBar::rateChosen);
  QSignalSpy changed(&bar, &PlaybackBar::rateChanged);
  bar.setFit();
  bar.setRate(100.0);
  EXPECT_EQ(chosen.count(), 0);
  EXPECT_EQ(changed.count(), 2);
  emit bar.rateBox()->activated(0);  // the user picks fit
  ASSERT_EQ(chosen.count(), 1);
  EXPECT_TRUE(chosen.at(0).at(1).toBool());
  bar.slower();  // [
  ASSERT_EQ(chosen.count(), 2);
  EXPECT_DOUBLE_EQ(chosen.at(1).at(0).toDouble(), 2e5);
  EXPECT_FALSE(chosen.at(1).at(1).toBool());
}

}  // namespace
}  // namespace sharksim::app
