#include "core/sim/PlaybackClock.h"

#include <algorithm>
#include <cmath>

namespace sharksim {

std::vector<double> PlaybackClock::rateLadder(double duration_s) {
  const double top =
      std::max(kMinTopRate, std::isfinite(duration_s) ? duration_s / kTopRateWall_s : 0.0);
  std::vector<double> rates = {0.25, 0.5};
  // Decades as exact integers, so x5,000,000 is 5e6 and not 4999999.999.
  for (double decade = 1.0;; decade *= 10.0) {
    for (double m : {1.0, 2.0, 5.0}) {
      rates.push_back(m * decade);
      if (m * decade >= top * (1.0 - 1e-12)) return rates;
    }
  }
}

double PlaybackClock::fitRate(double duration_s) {
  // Never above the ladder's top, which plays the track in 10 s, not 60.
  return std::isfinite(duration_s) ? std::max(kMinRate, duration_s / kFitWall_s) : kMinRate;
}

bool PlaybackClock::opensAtFit(double duration_s, double remembered_rate) {
  if (!(remembered_rate > 0.0) || !std::isfinite(duration_s)) return false;
  return duration_s / std::max(1.0, remembered_rate) > kLongPlayWall_s;
}

PlaybackClock::PlaybackClock(double start_s, double end_s)
    : start_s_(start_s), end_s_(std::max(start_s, end_s)), t_s_(start_s) {}

double PlaybackClock::rate() const {
  return fit_ ? fitRate(duration_s()) : rate_;
}

double PlaybackClock::maxRate() const {
  return rateLadder(duration_s()).back();
}

void PlaybackClock::setRange(double start_s, double end_s) {
  start_s_ = start_s;
  end_s_ = std::max(start_s, end_s);
  t_s_ = std::clamp(t_s_, start_s_, end_s_);
  rate_ = std::clamp(rate_, kMinRate, maxRate());
}

void PlaybackClock::play() {
  if (t_s_ >= end_s_) t_s_ = start_s_;
  playing_ = true;
}

void PlaybackClock::pause() {
  playing_ = false;
}

void PlaybackClock::toggle() {
  if (playing_)
    pause();
  else
    play();
}

void PlaybackClock::seek(double t_s) {
  if (!std::isfinite(t_s)) return;
  t_s_ = std::clamp(t_s, start_s_, end_s_);
}

void PlaybackClock::setRate(double rate) {
  if (!std::isfinite(rate)) return;
  rate_ = std::clamp(rate, kMinRate, maxRate());
  fit_ = false;
}

void PlaybackClock::setFit() {
  fit_ = true;
}

void PlaybackClock::faster() {
  const double now = rate();
  for (double r : rates()) {
    if (r > now * (1.0 + 1e-9)) {
      setRate(r);
      return;
    }
  }
}

void PlaybackClock::slower() {
  const std::vector<double> ladder = rates();
  const double now = rate();
  for (auto r = ladder.rbegin(); r != ladder.rend(); ++r) {
    if (*r < now * (1.0 - 1e-9)) {
      setRate(*r);
      return;
    }
  }
}

void PlaybackClock::step(double step_s) {
  playing_ = false;
  seek(t_s_ + step_s);
}

double PlaybackClock::advance(double wall_dt_s) {
  if (!playing_ || !(wall_dt_s > 0.0)) return t_s_;
  t_s_ += wall_dt_s * rate();
  if (t_s_ >= end_s_) {
    t_s_ = end_s_;
    playing_ = false;
  }
  return t_s_;
}

}  // namespace sharksim
