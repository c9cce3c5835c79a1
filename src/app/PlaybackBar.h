// Playback controls under the 3D view: play/pause, step, rate from x0.25 to x1000, a timeline
// that scrubs, and the clock in the data's own time. Owns the PlaybackClock and the timer that
// drives it; emits the clock time for the window to draw. No drawing, no computation.
#pragma once

#include <QElapsedTimer>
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

  // A new track: its clock range and how to print its times; pauses at the start.
  void setTrack(double start_s, double end_s, TimeKind kind, double epoch_start_s);
  void clearTrack();
  const PlaybackClock& clock() const { return clock_; }

 public slots:
  void togglePlay();
  void seek(double t_s);  // emits timeChanged with wall_dt 0 (the camera jumps)
  void stepForward();     // one second of clock, or 1/100 of the track for long tracks
  void stepBack();
  void setRate(double rate);
  void faster();
  void slower();

 signals:
  // The clock moved: `wall_dt_s` is the real time since the last frame (0 after a seek).
  void timeChanged(double t_s, double wall_dt_s);
  void rateChanged(double rate);
  void playingChanged(bool playing);

 private:
  void tick();
  void showTime();
  double stepSize_s() const;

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
