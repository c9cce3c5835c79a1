#include "PlaybackBar.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <algorithm>
#include <cmath>

#include "render/Hud.h"

namespace sharksim::app {
namespace {

constexpr int kSliderSteps = 10000;

}  // namespace

PlaybackBar::PlaybackBar(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(6, 2, 6, 2);
  auto button = [this, layout](QStyle::StandardPixmap icon, const QString& tip) {
    auto* b = new QToolButton(this);
    b->setIcon(style()->standardIcon(icon));
    b->setToolTip(tip);
    b->setAutoRaise(true);
    layout->addWidget(b);
    return b;
  };
  back_ = button(QStyle::SP_MediaSeekBackward, tr("Step back (Ctrl+Left)"));
  play_ = button(QStyle::SP_MediaPlay, tr("Play / pause (Space)"));
  forward_ = button(QStyle::SP_MediaSeekForward, tr("Step forward (Ctrl+Right)"));
  rate_ = new QComboBox(this);
  for (double r : PlaybackClock::kRates) rate_->addItem(QString("x%1").arg(r), r);
  rate_->setCurrentIndex(2);
  rate_->setToolTip(tr("Playback speed: clock seconds per real second ([ slower, ] faster)"));
  layout->addWidget(rate_);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  slider_->setToolTip(tr("Timeline: drag to scrub"));
  layout->addWidget(slider_, 1);
  time_ = new QLabel(this);
  time_->setMinimumWidth(fontMetrics().horizontalAdvance("0000-00-00 00:00:00 UTC  ") + 8);
  time_->setToolTip(tr("Clock time, in the data's own time"));
  layout->addWidget(time_);

  connect(play_, &QToolButton::clicked, this, &PlaybackBar::togglePlay);
  connect(back_, &QToolButton::clicked, this, &PlaybackBar::stepBack);
  connect(forward_, &QToolButton::clicked, this, &PlaybackBar::stepForward);
  connect(rate_, qOverload<int>(&QComboBox::activated), this,
          [this](int i) { setRate(rate_->itemData(i).toDouble()); });
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (!has_track_) return;
    seek(clock_.start_s() + (clock_.end_s() - clock_.start_s()) * value / kSliderSteps);
  });
  timer_.setInterval(15);  // ~60 frames/s; the render decides the real rate
  connect(&timer_, &QTimer::timeout, this, &PlaybackBar::tick);
  clearTrack();
}

void PlaybackBar::setTrack(double start_s, double end_s, TimeKind kind, double epoch_start_s) {
  clock_ = PlaybackClock(start_s, end_s);
  clock_.setRate(rate_->currentData().toDouble());
  time_kind_ = kind;
  epoch_start_s_ = epoch_start_s;
  has_track_ = true;
  timer_.stop();
  setEnabled(true);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  showTime();
}

void PlaybackBar::clearTrack() {
  has_track_ = false;
  timer_.stop();
  time_->setText(tr("no track"));
  setEnabled(false);
}

void PlaybackBar::togglePlay() {
  if (!has_track_) return;
  clock_.toggle();
  if (clock_.playing()) {
    wall_.start();
    timer_.start();
  } else {
    timer_.stop();
  }
  play_->setIcon(
      style()->standardIcon(clock_.playing() ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
  emit playingChanged(clock_.playing());
  if (clock_.playing()) emit timeChanged(clock_.time_s(), 0.0);  // may have restarted
}

void PlaybackBar::seek(double t_s) {
  if (!has_track_) return;
  clock_.seek(t_s);
  showTime();
  emit timeChanged(clock_.time_s(), 0.0);
}

double PlaybackBar::stepSize_s() const {
  return std::max(1.0, (clock_.end_s() - clock_.start_s()) / 100.0);
}

void PlaybackBar::stepForward() {
  if (!has_track_) return;
  clock_.step(stepSize_s());
  timer_.stop();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  showTime();
  emit timeChanged(clock_.time_s(), 0.0);
}

void PlaybackBar::stepBack() {
  if (!has_track_) return;
  clock_.step(-stepSize_s());
  timer_.stop();
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  showTime();
  emit timeChanged(clock_.time_s(), 0.0);
}

void PlaybackBar::setRate(double rate) {
  clock_.setRate(rate);
  const int index = rate_->findData(clock_.rate());
  if (index >= 0) rate_->setCurrentIndex(index);
  emit rateChanged(clock_.rate());
}

void PlaybackBar::faster() {
  clock_.faster();
  setRate(clock_.rate());
}

void PlaybackBar::slower() {
  clock_.slower();
  setRate(clock_.rate());
}

void PlaybackBar::tick() {
  const double wall_dt_s = static_cast<double>(wall_.restart()) / 1000.0;
  clock_.advance(wall_dt_s);
  if (!clock_.playing()) {
    timer_.stop();
    play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    emit playingChanged(false);
  }
  showTime();
  emit timeChanged(clock_.time_s(), wall_dt_s);
}

void PlaybackBar::showTime() {
  const double span = clock_.end_s() - clock_.start_s();
  const QSignalBlocker block(slider_);
  slider_->setValue(span > 0 ? static_cast<int>(std::lround((clock_.time_s() - clock_.start_s()) /
                                                            span * kSliderSteps))
                             : 0);
  time_->setText(
      QString::fromStdString(render::formatHudTime(time_kind_, epoch_start_s_ + clock_.time_s())));
}

}  // namespace sharksim::app
