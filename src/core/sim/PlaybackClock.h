// Simulation time as the user plays it: play, pause, rate, step, seek. Wall-clock seconds in,
// clock seconds out; no timer of its own, so Qt (or a test, or a video writer) drives it.
#pragma once

#include <array>

namespace sharksim {

class PlaybackClock {
 public:
  static constexpr double kMinRate = 0.25, kMaxRate = 1000.0;
  // The 1-2-5 ladder faster() and slower() step along, for rate pickers.
  static constexpr std::array<double, 12> kRates = {0.25, 0.5, 1,   2,   5,   10,
                                                    20,   50,  100, 200, 500, 1000};

  PlaybackClock(double start_s = 0.0, double end_s = 0.0);

  double time_s() const { return t_s_; }
  double start_s() const { return start_s_; }
  double end_s() const { return end_s_; }
  bool playing() const { return playing_; }
  double rate() const { return rate_; }

  void setRange(double start_s, double end_s);  // clamps the current time into it
  void play();                                  // from the start again when at the end
  void pause();
  void toggle();
  void seek(double t_s);      // clamped to the range
  void setRate(double rate);  // clamped to [kMinRate, kMaxRate]
  // The next and previous rate of the 1-2-5 ladder from x0.25 to x1000 (x0.25, 0.5, 1, 2, 5,
  // 10, 20, 50, ...).
  void faster();
  void slower();
  // Moves by `step_s` clock seconds (negative: back) and pauses.
  void step(double step_s);
  // Advances by wall_dt_s x rate while playing; stops (pauses) at the end. Returns the time.
  double advance(double wall_dt_s);

 private:
  double start_s_, end_s_, t_s_;
  double rate_ = 1.0;
  bool playing_ = false;
};

}  // namespace sharksim
