#include "core/sim/PlaybackClock.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace sharksim {
namespace {

constexpr std::size_t kRateCount = PlaybackClock::kRates.size();

}  // namespace

PlaybackClock::PlaybackClock(double start_s, double end_s)
    : start_s_(start_s), end_s_(std::max(start_s, end_s)), t_s_(start_s) {}

void PlaybackClock::setRange(double start_s, double end_s) {
  start_s_ = start_s;
  end_s_ = std::max(start_s, end_s);
  t_s_ = std::clamp(t_s_, start_s_, end_s_);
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
  rate_ = std::clamp(rate, kMinRate, kMaxRate);
}

void PlaybackClock::faster() {
  for (std::size_t k = 0; k < kRateCount; ++k) {
    if (kRates[k] > rate_ * (1.0 + 1e-9)) {
      rate_ = kRates[k];
      return;
    }
  }
}

void PlaybackClock::slower() {
  for (std::size_t k = kRateCount; k-- > 0;) {
    if (kRates[k] < rate_ * (1.0 - 1e-9)) {
      rate_ = kRates[k];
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
  t_s_ += wall_dt_s * rate_;
  if (t_s_ >= end_s_) {
    t_s_ = end_s_;
    playing_ = false;
  }
  return t_s_;
}

}  // namespace sharksim
