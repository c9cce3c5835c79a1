// Simulation time as the user plays it: play, pause, rate, step, seek. Wall-clock seconds in,
// clock seconds out; no timer of its own, so Qt (or a test, or a video writer) drives it.
//
// Tracks last from minutes (an AUV following a shark) to years (an albatross), so the rates
// come from the track: a 1-2-5 ladder from x0.25 up to the first rate that plays the whole
// track in 10 s (at least x1000), and "fit", which plays the whole track in 60 s whatever its
// length (docs/app.md says why 60 s and when fit is the default).
#pragma once

#include <vector>

namespace sharksim {

class PlaybackClock {
 public:
  static constexpr double kMinRate = 0.25;
  // The ladder reaches at least this (short tracks keep the x1000 they always had) ...
  static constexpr double kMinTopRate = 1000.0;
  // ... and at least the rate that plays the whole track in this many wall seconds.
  static constexpr double kTopRateWall_s = 10.0;
  // The fit rate plays the whole track in this many wall seconds.
  static constexpr double kFitWall_s = 60.0;
  // Tracks that would play longer than this at x1 and at the remembered rate open at fit.
  static constexpr double kLongPlayWall_s = 3600.0;

  // The ladder for a track of this duration: 0.25, 0.5, 1, 2, 5, 10, ... up to the first
  // 1-2-5 rate r with duration / r <= 10 s, and never below x1000.
  static std::vector<double> rateLadder(double duration_s);
  // duration / 60 s, at least kMinRate.
  static double fitRate(double duration_s);
  // Whether a track of this duration opens at fit rather than at the rate the user last chose:
  // when it would take more than an hour to play both at x1 and at that rate. A 290-day seal at
  // x1 would play for 290 days; the 35-minute AUV sample keeps x1, or x0.25 if that was chosen.
  static bool opensAtFit(double duration_s, double remembered_rate);

  PlaybackClock(double start_s = 0.0, double end_s = 0.0);

  double time_s() const { return t_s_; }
  double start_s() const { return start_s_; }
  double end_s() const { return end_s_; }
  double duration_s() const { return end_s_ - start_s_; }
  bool playing() const { return playing_; }
  // Clock seconds per wall second; while fitting, fitRate(duration_s()).
  double rate() const;
  bool fitting() const { return fit_; }
  std::vector<double> rates() const { return rateLadder(duration_s()); }
  double maxRate() const;

  void setRange(double start_s, double end_s);  // clamps the current time and the rate into it
  void play();                                  // from the start again when at the end
  void pause();
  void toggle();
  void seek(double t_s);      // clamped to the range
  void setRate(double rate);  // clamped to [kMinRate, maxRate()]; stops fitting
  void setFit();              // the rate follows the range: the whole track in 60 s
  // The next and previous rate of the ladder (from fit: the next above or below the fit rate).
  void faster();
  void slower();
  // Moves by `step_s` clock seconds (negative: back) and pauses.
  void step(double step_s);
  // Advances by wall_dt_s x rate while playing; stops (pauses) at the end. Returns the time.
  double advance(double wall_dt_s);

 private:
  double start_s_, end_s_, t_s_;
  double rate_ = 1.0;
  bool fit_ = false;
  bool playing_ = false;
};

}  // namespace sharksim
