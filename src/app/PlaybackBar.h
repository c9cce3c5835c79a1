// Playback controls under the 3D view: play/pause, step, the rate (the track's 1-2-5 ladder
// and "fit", the whole track in 60 s), a timeline that scrubs and names the date under the
// pointer, and the clock in the data's own time. Owns the PlaybackClock and the timer that
// drives it; emits the clock time for the window to draw. No drawing, no computation.
#pragma once

#include <QElapsedTimer>
#include <QString>
#include <QTimer>
#include <QWidget>

#include "core/sim/PlaybackClock.h"
#include "core/track/Track.h"

class QComboBox;
class QLabel;
class QSlider;
class QToolButton;

namespace sharksim::app {

class PlaybackBar : public QWidget {
  Q_OBJECT

 public:
  explicit PlaybackBar(QWidget* parent = nullptr);

  // A new track: its clock range, its rate ladder and how to print its times; pauses at the
  // start. The rate stays what it was (clamped to the new ladder), or fit if it was fit.
  void setTrack(double start_s, double end_s, TimeKind kind, double epoch_start_s);
  void clearTrack();
  const PlaybackClock& clock() const { return clock_; }

  // What the read-out shows at clock time t_s: a UTC date-time for absolute tracks (to the
  // minute on tracks longer than a day), seconds otherwise (with the span on long tracks).
  QString timeText(double t_s) const;
  // The date (or time since the first fix) at a slider position, for its tool tip.
  QString sliderText(int value) const;
  QComboBox* rateBox() const { return rate_; }
  QSlider* slider() const { return slider_; }
  QLabel* timeLabel() const { return time_; }

 public slots:
  void togglePlay();
  void seek(double t_s);  // emits timeChanged with wall_dt 0 (the camera jumps)
  void stepForward();     // one second of clock, or 1/100 of the track for long tracks
  void stepBack();
  void setRate(double rate);  // programmatic: emits rateChanged, not rateChosen
  void setFit();
  void faster();  // the user's ] and [: emit rateChosen too
  void slower();

 signals:
  // The clock moved: `wall_dt_s` is the real time since the last frame (0 after a seek).
  void timeChanged(double t_s, double wall_dt_s);
  // The rate changed, by the user or not (the scene draws the tail beat for it).
  void rateChanged(double rate);
  // The user picked a rate (the picker, ] or [): what the window remembers.
  void rateChosen(double rate, bool fit);
  void playingChanged(bool playing);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void tick();
  void showTime();
  void fillRates();
  void showRate();
  double stepSize_s() const;
  double timeAtSlider(int value) const;

  PlaybackClock clock_;
  QTimer timer_;
  QElapsedTimer wall_;
  TimeKind time_kind_ = TimeKind::Seconds;
  double epoch_start_s_ = 0.0;
  bool has_track_ = false;
  QToolButton* play_ = nullptr;
  QToolButton* back_ = nullptr;
  QToolButton* forward_ = nullptr;
  QComboBox* rate_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* time_ = nullptr;
};

}  // namespace sharksim::app
