#include "PlaybackBar.h"

#include <QComboBox>
#include <QCursor>
#include <QHBoxLayout>
#include <QHelpEvent>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolButton>
#include <QToolTip>
#include <algorithm>
#include <cmath>

#include "core/util/TimeText.h"

namespace sharksim::app {
namespace {

constexpr int kSliderSteps = 10000;
constexpr double kFitItem = -1.0;  // the rate picker's data for "fit"

QString text(const std::string& s) {
  return QString::fromStdString(s);
}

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
  rate_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  rate_->setToolTip(
      tr("Playback speed: clock seconds per real second ([ slower, ] faster); fit plays the "
         "whole track in %1 s")
          .arg(PlaybackClock::kFitWall_s));
  layout->addWidget(rate_);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  slider_->installEventFilter(this);  // its tool tip names the date under the pointer
  layout->addWidget(slider_, 1);
  time_ = new QLabel(this);
  time_->setMinimumWidth(fontMetrics().horizontalAdvance("0000-00-00 00:00:00 UTC  ") + 8);
  time_->setToolTip(tr("Clock time, in the data's own time"));
  layout->addWidget(time_);

  connect(play_, &QToolButton::clicked, this, &PlaybackBar::togglePlay);
  connect(back_, &QToolButton::clicked, this, &PlaybackBar::stepBack);
  connect(forward_, &QToolButton::clicked, this, &PlaybackBar::stepForward);
  connect(rate_, qOverload<int>(&QComboBox::activated), this, [this](int i) {
    const double rate = rate_->itemData(i).toDouble();
    if (rate == kFitItem)
      setFit();
    else
      setRate(rate);
    emit rateChosen(clock_.rate(), clock_.fitting());
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int value) {
    if (!has_track_) return;
    seek(timeAtSlider(value));
  });
  connect(slider_, &QSlider::sliderMoved, this,
          [this](int value) { QToolTip::showText(QCursor::pos(), sliderText(value), slider_); });
  timer_.setInterval(15);  // ~60 frames/s; the render decides the real rate
  connect(&timer_, &QTimer::timeout, this, &PlaybackBar::tick);
  fillRates();
  clearTrack();
}

void PlaybackBar::setTrack(double start_s, double end_s, TimeKind kind, double epoch_start_s) {
  const bool fit = clock_.fitting();
  const double rate = clock_.rate();
  clock_ = PlaybackClock(start_s, end_s);
  if (fit)
    clock_.setFit();
  else
    clock_.setRate(rate);
  time_kind_ = kind;
  epoch_start_s_ = epoch_start_s;
  has_track_ = true;
  timer_.stop();
  setEnabled(true);
  play_->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
  fillRates();
  showTime();
}

void PlaybackBar::clearTrack() {
  has_track_ = false;
  timer_.stop();
  time_->setText(tr("no track"));
  setEnabled(false);
}

void PlaybackBar::fillRates() {
  const QSignalBlocker block(rate_);
  // Sized to its contents, the picker would lay the window out again at every item (40 ms for
  // a seal's two dozen rates, on every load and QC toggle): once at the end instead.
  rate_->setSizeAdjustPolicy(QComboBox::AdjustToContentsOnFirstShow);
  rate_->clear();
  rate_->addItem(QString(), kFitItem);
  rate_->setItemData(
      0, tr("The whole track in %1 s, whatever its length").arg(PlaybackClock::kFitWall_s),
      Qt::ToolTipRole);
  rate_->insertSeparator(1);
  for (double r : clock_.rates()) {
    rate_->addItem(text(formatRate(r)), r);
    // What a second of play covers: "1 s = 23 days of track".
    rate_->setItemData(rate_->count() - 1, tr("1 s of play = %1 of track").arg(text(formatSpan(r))),
                       Qt::ToolTipRole);
  }
  showRate();
  rate_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
}

void PlaybackBar::showRate() {
  const QSignalBlocker block(rate_);
  rate_->setItemText(
      0, tr("fit (%1)").arg(text(formatRate(PlaybackClock::fitRate(clock_.duration_s())))));
  if (clock_.fitting()) {
    rate_->setCurrentIndex(0);
    return;
  }
  const int index = rate_->findData(clock_.rate());
  if (index >= 0) rate_->setCurrentIndex(index);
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
  return std::max(1.0, clock_.duration_s() / 100.0);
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
  // A remembered rate off the ladder (an older setting) snaps to the nearest rung, so the
  // picker always shows what plays.
  const std::vector<double> ladder = clock_.rates();
  const auto nearest = std::min_element(ladder.begin(), ladder.end(), [rate](double a, double b) {
    return std::abs(std::log(a / rate)) < std::abs(std::log(b / rate));
  });
  clock_.setRate(rate > 0.0 && nearest != ladder.end() ? *nearest : rate);
  showRate();
  emit rateChanged(clock_.rate());
}

void PlaybackBar::setFit() {
  clock_.setFit();
  showRate();
  emit rateChanged(clock_.rate());
}

void PlaybackBar::faster() {
  clock_.faster();
  setRate(clock_.rate());
  emit rateChosen(clock_.rate(), false);
}

void PlaybackBar::slower() {
  clock_.slower();
  setRate(clock_.rate());
  emit rateChosen(clock_.rate(), false);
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

double PlaybackBar::timeAtSlider(int value) const {
  return clock_.start_s() + clock_.duration_s() * value / kSliderSteps;
}

QString PlaybackBar::timeText(double t_s) const {
  const double span_s = clock_.duration_s();
  QString shown =
      text(formatClockTime(time_kind_, epoch_start_s_ + t_s, dateDetailForSpan(span_s)));
  // Past an hour, seconds alone are hard to read: "t = 259200.0 s (3.0 days)".
  if (time_kind_ == TimeKind::Seconds && span_s >= 3600.0)
    shown += " (" + text(formatSpan(t_s - clock_.start_s())) + ")";
  return shown;
}

QString PlaybackBar::sliderText(int value) const {
  if (!has_track_) return tr("Timeline: drag to scrub");
  const double t_s = timeAtSlider(value);
  const QString when = text(formatClockTime(time_kind_, epoch_start_s_ + t_s, DateDetail::Minute));
  return tr("%1, %2 after the first fix (of %3)")
      .arg(when, text(formatSpan(t_s - clock_.start_s())), text(formatSpan(clock_.duration_s())));
}

bool PlaybackBar::eventFilter(QObject* watched, QEvent* event) {
  if (watched == slider_ && event->type() == QEvent::ToolTip) {
    // The value under the pointer, the way the slider's style maps positions.
    const auto* help = static_cast<QHelpEvent*>(event);
    const int handle_px = style()->pixelMetric(QStyle::PM_SliderLength, nullptr, slider_);
    const int value = QStyle::sliderValueFromPosition(slider_->minimum(), slider_->maximum(),
                                                      help->pos().x() - handle_px / 2,
                                                      std::max(1, slider_->width() - handle_px));
    QToolTip::showText(help->globalPos(), sliderText(value), slider_);
    return true;
  }
  return QWidget::eventFilter(watched, event);
}

void PlaybackBar::showTime() {
  const double span = clock_.duration_s();
  const QSignalBlocker block(slider_);
  slider_->setValue(span > 0 ? static_cast<int>(std::lround((clock_.time_s() - clock_.start_s()) /
                                                            span * kSliderSteps))
                             : 0);
  time_->setText(timeText(clock_.time_s()));
}

}  // namespace sharksim::app
