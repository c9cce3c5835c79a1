#include "KinematicsPlots.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QImage>
#include <QMouseEvent>
#include <QPainter>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <algorithm>
#include <cmath>

using namespace QtCharts;

namespace sharksim::app {
namespace {

// Both plot areas get the same margins, from the fonts rather than from Qt Charts' own layout,
// so the two time axes line up pixel for pixel however wide each plot's y labels are.
constexpr int kRightMargin_px = 20;
constexpr int kPlainMargin_px = 10;
constexpr double kTimeTickSpacing_px = 90.0;
constexpr double kValueTickSpacing_px = 36.0;
constexpr double kWheelZoomPerNotch = 0.8;
constexpr double kMinSpan_s = 1.0;
constexpr int kFixDot_px = 4;

// 1, 2 or 5 times a power of ten, near span / count: ticks people read at a glance.
double niceStep(double span, double count) {
  const double raw = span / std::max(1.0, count);
  if (!(raw > 0.0)) return 1.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  const double m = raw / power;
  return (m <= 1.000001 ? 1.0 : m <= 2.000001 ? 2.0 : m <= 5.000001 ? 5.0 : 10.0) * power;
}

// Value axes round out to whole steps with fixed ticks, so both ends are labelled (Qt's dynamic
// ticks can drop the last label to rounding); time axes keep their exact range.
void setTicks(QValueAxis* axis, double lo, double hi, double count, bool round_out) {
  const double step = niceStep(hi - lo, count);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  axis->setLabelFormat(QString("%.%1f").arg(decimals));
  if (round_out) {
    lo = std::floor(lo / step + 1e-9) * step;
    hi = std::max(lo + step, std::ceil(hi / step - 1e-9) * step);
    axis->setTickType(QValueAxis::TicksFixed);
    axis->setRange(lo, hi);
    axis->setTickCount(static_cast<int>(std::lround((hi - lo) / step)) + 1);
    return;
  }
  // Qt Charts makes a label item per tick at once: neither the old range with the new step nor
  // the new range with the old one may be allowed to ask for thousands of ticks.
  axis->setTickType(QValueAxis::TicksDynamic);
  axis->setTickAnchor(0.0);
  axis->setTickInterval(std::max(step, axis->tickInterval()));
  axis->setRange(lo, hi);
  axis->setTickInterval(step);
}

QVector<QPointF> toPoints(const DecimatedSeries& d, double unit_s) {
  QVector<QPointF> points;
  points.reserve(static_cast<int>(d.t_s.size()));
  for (std::size_t i = 0; i < d.t_s.size(); ++i) points << QPointF(d.t_s[i] / unit_s, d.values[i]);
  return points;
}

QLineSeries* line(const QString& name, const QColor& colour, double width,
                  Qt::PenStyle style = Qt::SolidLine) {
  auto* series = new QLineSeries;
  series->setName(name);
  QPen pen(colour, width, style);
  pen.setCosmetic(true);
  series->setPen(pen);
  return series;
}

void showInLegend(QChart* chart, QAbstractSeries* series, bool shown) {
  for (QLegendMarker* marker : chart->legend()->markers(series)) marker->setVisible(shown);
}

bool fail(QString* error, const QString& message) {
  if (error != nullptr) *error = message;
  return false;
}

// QSaveFile writes beside the target and renames on commit: the file appears whole or not at all.
template <typename Write>
bool saveAtomically(const QString& path, QString* error, Write write) {
  QSaveFile file(path);
  if (file.open(QIODevice::WriteOnly) && write(file) && file.commit()) return true;
  const QString why =
      file.errorString().isEmpty() ? QObject::tr("cannot encode the drawing") : file.errorString();
  file.cancelWriting();
  return fail(error, QObject::tr("cannot write %1: %2").arg(path, why));
}

}  // namespace

KinematicsPlots::Plot KinematicsPlots::makePlot(const QString& y_title, bool time_labels) {
  Plot plot;
  plot.chart = new QChart;
  plot.chart->setMargins(QMargins());
  plot.chart->setBackgroundRoundness(0);
  plot.chart->layout()->setContentsMargins(0, 0, 0, 0);  // no grey frame between the plots
  plot.chart->setAnimationOptions(QChart::NoAnimation);
  for (QValueAxis** axis : {&plot.x, &plot.y}) {
    *axis = new QValueAxis;
    (*axis)->setGridLineColor(QColor(220, 220, 220));
    plot.chart->addAxis(*axis, axis == &plot.x ? Qt::AlignBottom : Qt::AlignLeft);
  }
  plot.x->setLabelsVisible(time_labels);  // the lowest plot labels the shared time axis
  plot.y->setTitleText(y_title);
  plot.view = new QChartView(plot.chart, this);
  plot.view->setRenderHint(QPainter::Antialiasing);
  plot.view->setFrameShape(QFrame::NoFrame);
  plot.view->setMinimumHeight(120);
  // Thousands of fix markers move on every range change; a BSP index would be rebuilt each time.
  plot.view->scene()->setItemIndexMethod(QGraphicsScene::NoIndex);
  plot.view->viewport()->setCursor(Qt::CrossCursor);
  plot.view->viewport()->installEventFilter(this);
  connect(plot.chart, &QChart::geometryChanged, this,
          [this, plot, time_labels] { layoutPlotArea(plot, time_labels); });
  return plot;
}

template <typename Series>
Series* KinematicsPlots::add(const Plot& plot, Series* series) {
  plot.chart->addSeries(series);
  series->attachAxis(plot.x);
  series->attachAxis(plot.y);
  return series;
}

KinematicsPlots::KinematicsPlots(QWidget* parent) : QWidget(parent) {
  speed_ = makePlot(tr("speed (m/s)"), false);
  speed_.chart->legend()->setAlignment(Qt::AlignTop);
  illegal_upper_ = new QLineSeries;
  illegal_ = add(speed_, new QAreaSeries(illegal_upper_));
  illegal_upper_->setParent(illegal_);
  illegal_->setName(tr("faster than vmax"));
  illegal_->setBrush(QColor(230, 60, 60, 70));
  illegal_->setPen(Qt::NoPen);
  path_speed_ = add(speed_, line(tr("path speed"), QColor(31, 96, 168), 1.5));
  fix_speed_ = add(speed_, new QScatterSeries);
  fix_speed_->setName(tr("speed between fixes"));
  fix_speed_->setMarkerShape(QScatterSeries::MarkerShapeCircle);
  fix_speed_->setMarkerSize(kFixDot_px + 0.5);
  fix_speed_->setColor(QColor(40, 40, 40));
  fix_speed_->setBorderColor(Qt::transparent);
  vmax_line_ = add(speed_, line("vmax", QColor(200, 30, 30), 1.5, Qt::DashLine));
  const QColor cursor_colour(230, 120, 0);  // the cursors go last, so they are drawn on top
  speed_.cursor = add(speed_, line(QString(), cursor_colour, 2.0));
  showInLegend(speed_.chart, speed_.cursor, false);

  tail_ = makePlot(tr("Hz"), true);  // short: the lower plot is ~110 px tall; the dock names it
  tail_.chart->legend()->hide();
  tail_.x->setTitleText(timeAxisTitle());
  tail_beat_ = add(tail_, line(tr("tail-beat frequency"), QColor(0, 128, 96), 1.5));
  tail_.cursor = add(tail_, line(QString(), cursor_colour, 2.0));

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(speed_.view, 3);
  layout->addWidget(tail_.view, 2);
}

void KinematicsPlots::setSeries(KinematicsSeries series, double vmax_m_s) {
  adopt(std::make_shared<const KinematicsSeries>(std::move(series)), vmax_m_s);
  resetZoom();
}

void KinematicsPlots::adopt(std::shared_ptr<const KinematicsSeries> series, double vmax_m_s) {
  series_ = std::move(series);
  vmax_m_s_ = vmax_m_s;
  const double duration_s = series_->end_s - series_->start_s;
  unit_s_ = duration_s <= 1200.0 ? 1.0 : duration_s <= 36000.0 ? 60.0 : 3600.0;
  tail_.x->setTitleText(timeAxisTitle());
  vmax_line_->setName(tr("vmax %1 m/s").arg(vmax_m_s, 0, 'g', 3));
  showInLegend(speed_.chart, illegal_, !series_->illegal.empty());
}

QString KinematicsPlots::timeAxisTitle() const {
  const char* unit = unit_s_ == 1.0 ? "s" : unit_s_ == 60.0 ? "min" : "h";
  return tr("time since first fix (%1)").arg(unit);
}

void KinematicsPlots::resetZoom() {
  if (series_) setVisibleRange(series_->start_s, series_->end_s);
}

void KinematicsPlots::setVisibleRange(double t0_s, double t1_s) {
  if (!series_) return;
  if (t1_s < t0_s) std::swap(t0_s, t1_s);
  const double start_s = series_->start_s, end_s = series_->end_s;
  const double duration_s = end_s - start_s;
  if (duration_s > 0.0) {
    const double span_s = std::clamp(t1_s - t0_s, std::min(kMinSpan_s, duration_s), duration_s);
    t0_s = std::clamp(t0_s, start_s, end_s - span_s);
    t1_s = t0_s + span_s;
  } else {  // one fix: a second around it, so the axis has a range
    t0_s = start_s - 0.5 * kMinSpan_s;
    t1_s = start_s + 0.5 * kMinSpan_s;
  }
  const bool changed = t0_s != t0_s_ || t1_s != t1_s_;
  t0_s_ = t0_s;
  t1_s_ = t1_s;
  updateTimeAxes();
  redecimate();
  if (changed) emit visibleRangeChanged(t0_s_, t1_s_);
}

void KinematicsPlots::zoomAround(double t_s, double factor) {
  const double t0_s = t_s - (t_s - t0_s_) * factor;
  setVisibleRange(t0_s, t0_s + (t1_s_ - t0_s_) * factor);
}

int KinematicsPlots::plotWidth_px() const {
  return static_cast<int>(std::lround(speed_.chart->plotArea().width()));
}

double KinematicsPlots::timeAtX(int x_px) const {
  const QRectF area = speed_.chart->plotArea();
  if (!(area.width() > 0.0)) return t0_s_;
  const double left_px = speed_.view->x() + area.left();
  return t0_s_ + (x_px - left_px) / area.width() * (t1_s_ - t0_s_);
}

int KinematicsPlots::xAtTime(double t_s) const {
  const QRectF area = speed_.chart->plotArea();
  const double left_px = speed_.view->x() + area.left();
  return static_cast<int>(std::lround(left_px + (t_s - t0_s_) / (t1_s_ - t0_s_) * area.width()));
}

void KinematicsPlots::layoutPlotArea(const Plot& plot, bool time_labels) {
  const QSizeF size = plot.chart->size();
  const double labels_px = QFontMetricsF(plot.x->labelsFont()).height();
  const double title_px = QFontMetricsF(plot.x->titleFont()).height();
  const double legend_px = QFontMetricsF(plot.chart->legend()->font()).height() + 12.0;
  const double left_px =
      title_px + QFontMetricsF(plot.y->labelsFont()).horizontalAdvance("00.00") + 16.0;
  const double top_px = time_labels ? kPlainMargin_px : legend_px;
  const double bottom_px = time_labels ? labels_px + title_px + 16.0 : kPlainMargin_px;
  const QRectF area(left_px, top_px, size.width() - left_px - kRightMargin_px,
                    size.height() - top_px - bottom_px);
  if (area.width() <= 0.0 || area.height() <= 0.0 || area == plot.chart->plotArea()) return;
  plot.chart->setPlotArea(area);
  updateTimeAxes();
  redecimate();
}

void KinematicsPlots::updateTimeAxes() {
  const double ticks = std::max(2.0, plotWidth_px() / kTimeTickSpacing_px);
  for (QValueAxis* axis : {speed_.x, tail_.x})
    setTicks(axis, toAxis(t0_s_), toAxis(t1_s_), ticks, false);
}

void KinematicsPlots::redecimate() {
  if (!series_) return;
  const KinematicsSeries& s = *series_;
  const auto buckets = static_cast<std::size_t>(std::max(1, plotWidth_px()));
  const DecimatedSeries speed = decimateMinMax(s.grid_t_s, s.path_speed_m_s, t0_s_, t1_s_, buckets);
  // One bucket per dot width keeps every visible extreme with fewer scene items (one per dot).
  const DecimatedSeries fixes = decimateMinMax(s.fix_t_s, s.fix_speed_m_s, t0_s_, t1_s_,
                                               std::max<std::size_t>(1, buckets / kFixDot_px));
  const DecimatedSeries tail = decimateMinMax(s.grid_t_s, s.tail_beat_hz, t0_s_, t1_s_, buckets);
  path_speed_->replace(toPoints(speed, unit_s_));
  fix_speed_->replace(toPoints(fixes, unit_s_));
  tail_beat_->replace(toPoints(tail, unit_s_));

  // The value axes fit what is visible: the decimated points keep every column's extremes.
  double top_m_s = vmax_m_s_;
  for (const DecimatedSeries* d : {&speed, &fixes}) {
    for (double v : d->values) top_m_s = std::max(top_m_s, v);
  }
  setTicks(speed_.y, 0.0, top_m_s > 0.0 ? 1.05 * top_m_s : 1.0,
           std::max(2.0, speed_.chart->plotArea().height() / kValueTickSpacing_px), true);
  const auto [lo, hi] = std::minmax_element(tail.values.begin(), tail.values.end());
  const double lo_hz = tail.values.empty() ? 0.0 : *lo, hi_hz = tail.values.empty() ? 1.0 : *hi;
  const double pad_hz = std::max(0.02, 0.03 * (hi_hz - lo_hz));
  setTicks(tail_.y, std::max(0.0, lo_hz - pad_hz), hi_hz + pad_hz,
           std::max(2.0, tail_.chart->plotArea().height() / kValueTickSpacing_px), true);

  vmax_line_->replace(
      QVector<QPointF>{QPointF(toAxis(t0_s_), vmax_m_s_), QPointF(toAxis(t1_s_), vmax_m_s_)});
  updateShading();
  updateCursor();
}

void KinematicsPlots::updateShading() {
  const double y_top = speed_.y->max();
  // Stretches closer than a pixel merge and narrower ones widen to one, so none vanishes.
  const double pixel_s = (t1_s_ - t0_s_) / std::max(1, plotWidth_px());
  std::vector<TimeInterval> visible;
  for (const TimeInterval& interval : series_->illegal) {
    if (interval.t1_s < t0_s_ || interval.t0_s > t1_s_) continue;
    TimeInterval clipped{std::max(t0_s_, interval.t0_s), std::min(t1_s_, interval.t1_s)};
    clipped.t1_s = std::max(clipped.t1_s, clipped.t0_s + pixel_s);
    visible.push_back(clipped);
  }
  QVector<QPointF> upper;
  for (const TimeInterval& interval : mergeIntervals(std::move(visible), pixel_s)) {
    const double a = toAxis(interval.t0_s), b = toAxis(interval.t1_s);
    upper << QPointF(a, 0.0) << QPointF(a, y_top) << QPointF(b, y_top) << QPointF(b, 0.0);
  }
  illegal_upper_->replace(upper);
}

void KinematicsPlots::setCursorTime(double t_s) {
  cursor_t_s_ = t_s;
  // Playing, the cursor mostly moves less than a pixel a frame (a 19,900-fix track is 1 px per
  // 54 s of track time in a 1,300 px plot); each repaint of it cost 1.7 ms of every frame.
  if (std::abs(cursorPx() - cursor_drawn_px_) < 0.25) return;
  updateCursor();
}

double KinematicsPlots::cursorPx() const {
  const double span_s = t1_s_ - t0_s_;
  return span_s > 0.0 ? (cursor_t_s_ - t0_s_) / span_s * speed_.chart->plotArea().width() : 0.0;
}

void KinematicsPlots::updateCursor() {
  cursor_drawn_px_ = cursorPx();
  const double x = toAxis(cursor_t_s_);
  for (const Plot* plot : {&speed_, &tail_}) {
    plot->cursor->replace(QVector<QPointF>{QPointF(x, plot->y->min()), QPointF(x, plot->y->max())});
  }
}

bool KinematicsPlots::eventFilter(QObject* watched, QEvent* event) {
  auto* viewport = qobject_cast<QWidget*>(watched);
  if (!series_ || viewport == nullptr ||
      (viewport != speed_.view->viewport() && viewport != tail_.view->viewport())) {
    return QWidget::eventFilter(watched, event);
  }
  const QEvent::Type type = event->type();
  if (type == QEvent::MouseButtonPress || type == QEvent::MouseMove) {
    auto* mouse = static_cast<QMouseEvent*>(event);
    const bool press = type == QEvent::MouseButtonPress && mouse->button() == Qt::LeftButton;
    const bool drag = type == QEvent::MouseMove && dragging_ && (mouse->buttons() & Qt::LeftButton);
    if (!press && !drag) return false;
    dragging_ = true;
    const double t_s = timeAtX(viewport->mapTo(this, mouse->pos()).x());
    emit seekRequested(std::clamp(t_s, series_->start_s, series_->end_s));
  } else if (type == QEvent::MouseButtonRelease) {
    dragging_ = false;
  } else if (type == QEvent::MouseButtonDblClick) {
    resetZoom();
  } else if (type == QEvent::Wheel) {
    auto* wheel = static_cast<QWheelEvent*>(event);
    const int x_px = viewport->mapTo(this, wheel->position().toPoint()).x();
    zoomAround(timeAtX(x_px), std::pow(kWheelZoomPerNotch, wheel->angleDelta().y() / 120.0));
  } else {
    return false;
  }
  return true;
}

std::unique_ptr<KinematicsPlots> KinematicsPlots::offscreenCopy(QSize size) const {
  // A second widget laid out at the asked size, so fonts stay their size instead of scaling,
  // and this one (in the window) neither flickers nor changes size.
  auto copy = std::make_unique<KinematicsPlots>();
  copy->setAttribute(Qt::WA_DontShowOnScreen);
  copy->resize(size);
  copy->adopt(series_, vmax_m_s_);
  copy->cursor_t_s_ = cursor_t_s_;
  copy->t0_s_ = t0_s_;
  copy->t1_s_ = t1_s_;
  copy->show();
  // Qt Charts lays out axes on posted layout requests; user input stays queued meanwhile.
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  return copy;
}

bool KinematicsPlots::exportPng(const QString& path, QSize size, QString* error) const {
  if (!series_) return fail(error, tr("no track to plot"));
  if (size.isEmpty()) return fail(error, tr("%1: empty image size").arg(path));
  QImage image(size, QImage::Format_RGB32);
  image.fill(Qt::white);
  offscreenCopy(size)->render(&image);
  return saveAtomically(path, error, [&](QSaveFile& file) { return image.save(&file, "PNG"); });
}

bool KinematicsPlots::exportSvg(const QString& path, QString* error) const {
  if (!series_) return fail(error, tr("no track to plot"));
  const QSize size = width() >= 200 && height() >= 150 ? this->size() : QSize(1200, 600);
  const std::unique_ptr<KinematicsPlots> copy = offscreenCopy(size);
  return saveAtomically(path, error, [&](QSaveFile& file) {
    QSvgGenerator generator;
    generator.setOutputDevice(&file);
    generator.setSize(size);
    generator.setViewBox(QRect(QPoint(0, 0), size));
    generator.setTitle(tr("SharkSim kinematics"));
    QPainter painter;
    if (!painter.begin(&generator)) return false;
    copy->render(&painter);
    return painter.end();
  });
}

}  // namespace sharksim::app
