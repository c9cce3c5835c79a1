#include "KinematicsPlots.h"

#include "core/util/NiceStep.h"

#include <QCoreApplication>
#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsScene>
#include <QLabel>
#include <QMouseEvent>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtCharts/QAreaSeries>
#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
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
constexpr double kValueTickSpacing_px = 36.0;
constexpr double kWheelZoomPerNotch = 0.8;
constexpr double kMinSpan_s = 1.0;
constexpr int kFixDot_px = 4;

// Value axes round out to whole steps with fixed ticks, so both ends are labelled (Qt's dynamic
// ticks can drop the last label to rounding).
void setValueTicks(QValueAxis* axis, double lo, double hi, double count) {
  const double step = niceStep(hi - lo, count);
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  axis->setLabelFormat(QString("%.%1f").arg(decimals));
  lo = std::floor(lo / step + 1e-9) * step;
  hi = std::max(lo + step, std::ceil(hi / step - 1e-9) * step);
  axis->setTickType(QValueAxis::TicksFixed);
  axis->setRange(lo, hi);
  axis->setTickCount(static_cast<int>(std::lround((hi - lo) / step)) + 1);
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

// A legend entry: a coloured glyph drawn like the series (line, dot, dashes, shading) and its name.
QString legendEntry(const QColor& colour, const QString& glyph, const QString& name) {
  return QString("<span style=\"color:%1\">%2</span>&nbsp;%3")
      .arg(colour.name(QColor::HexRgb), glyph, name.toHtmlEscaped());
}

const QColor kPathSpeedColour(31, 96, 168), kFixColour(40, 40, 40), kVmaxColour(200, 30, 30);
const QColor kIllegalColour(230, 60, 60, 70), kIllegalLegendColour(240, 170, 170);
}  // namespace

KinematicsPlots::Plot KinematicsPlots::makePlot(const QString& y_title, bool time_labels) {
  Plot plot;
  plot.chart = new QChart;
  plot.chart->setMargins(QMargins());
  plot.chart->setBackgroundRoundness(0);
  plot.chart->layout()->setContentsMargins(0, 0, 0, 0);  // no grey frame between the plots
  plot.chart->setAnimationOptions(QChart::NoAnimation);
  // The view paints the white behind the chart: with a fixed plot area the chart's own background
  // would keep its first size (see the header).
  plot.chart->setBackgroundVisible(false);
  plot.chart->legend()->hide();
  plot.x = new QCategoryAxis;
  plot.x->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
  plot.y = new QValueAxis;
  plot.chart->addAxis(plot.x, Qt::AlignBottom);
  plot.chart->addAxis(plot.y, Qt::AlignLeft);
  for (QValueAxis* axis : {static_cast<QValueAxis*>(plot.x), plot.y})
    axis->setGridLineColor(QColor(220, 220, 220));
  plot.x->setLabelsVisible(time_labels);  // the lowest plot labels the shared time axis
  plot.y->setTitleText(y_title);
  plot.view = new QChartView(plot.chart, this);
  plot.view->setBackgroundBrush(Qt::white);
  plot.view->setRenderHint(QPainter::Antialiasing);
  plot.view->setFrameShape(QFrame::NoFrame);
  plot.view->setMinimumHeight(120);
  // Thousands of fix glyphs move on every range change; a BSP index would be rebuilt each time.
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
  illegal_upper_ = new QLineSeries;
  illegal_ = add(speed_, new QAreaSeries(illegal_upper_));
  illegal_upper_->setParent(illegal_);
  illegal_->setName(tr("faster than vmax"));
  illegal_->setBrush(kIllegalColour);
  illegal_->setPen(Qt::NoPen);
  path_speed_ = add(speed_, line(tr("path speed"), kPathSpeedColour, 1.5));
  fix_speed_ = add(speed_, new QScatterSeries);
  fix_speed_->setName(tr("speed between fixes"));
  fix_speed_->setMarkerShape(QScatterSeries::MarkerShapeCircle);
  fix_speed_->setMarkerSize(kFixDot_px + 0.5);
  fix_speed_->setColor(kFixColour);
  fix_speed_->setBorderColor(Qt::transparent);
  vmax_line_ = add(speed_, line("vmax", kVmaxColour, 1.5, Qt::DashLine));
  const QColor cursor_colour(230, 120, 0);  // the cursors go last, so they are drawn on top
  speed_.cursor = add(speed_, line(QString(), cursor_colour, 2.0));

  tail_ = makePlot(tr("Hz"), true);  // short: the lower plot is ~110 px tall; the dock names it
  tail_.x->setTitleText(timeAxisTitle());
  tail_beat_ = add(tail_, line(tr("tail-beat frequency"), QColor(0, 128, 96), 1.5));
  tail_.cursor = add(tail_, line(QString(), cursor_colour, 2.0));

  // A widget laid out by Qt's widget layouts, so it wraps at any width and follows every change
  // of its entries (see the header for why not the chart's legend).
  legend_ = new QLabel(this);
  legend_->setObjectName("plotsLegend");
  legend_->setAlignment(Qt::AlignCenter);
  legend_->setWordWrap(true);
  legend_->setContentsMargins(6, 3, 6, 0);
  legend_->setStyleSheet("background: white;");
  title_label_ = new QLabel(this);
  title_label_->setObjectName("plotsTitle");
  title_label_->setAlignment(Qt::AlignCenter);
  title_label_->setStyleSheet("background: white; font-weight: bold;");
  title_label_->setContentsMargins(6, 6, 6, 2);
  title_label_->hide();

  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);
  layout->addWidget(title_label_);
  layout->addWidget(legend_);
  layout->addWidget(speed_.view, 3);
  layout->addWidget(tail_.view, 2);
  updateLegend();
}

void KinematicsPlots::setSeries(KinematicsSeries series, double vmax_m_s, bool dates,
                                double epoch_start_s) {
  PlotTimeBase base;
  base.dates = dates;
  base.epoch_start_s = epoch_start_s;
  base.unit = chooseSpanUnit(series.end_s - series.start_s);
  adopt(std::make_shared<const KinematicsSeries>(std::move(series)), vmax_m_s, base);
  resetZoom();
}

void KinematicsPlots::adopt(std::shared_ptr<const KinematicsSeries> series, double vmax_m_s,
                            const PlotTimeBase& base) {
  release_.release(std::exchange(series_, std::move(series)));
  vmax_m_s_ = vmax_m_s;
  time_base_ = base;
  tail_.x->setTitleText(timeAxisTitle());
  vmax_line_->setName(tr("vmax %1 m/s").arg(vmax_m_s, 0, 'g', 3));
  updateLegend();
}

void KinematicsPlots::updateLegend() {
  QStringList entries;
  if (series_ && !series_->illegal.empty())
    entries << legendEntry(kIllegalLegendColour, "&#9608;&#9608;", illegal_->name());
  entries << legendEntry(kPathSpeedColour, "&#9472;&#9472;", path_speed_->name())
          << legendEntry(kFixColour, "&#9679;", fix_speed_->name())
          << legendEntry(kVmaxColour, "&#8211; &#8211;", vmax_line_->name());
  legend_->setText(entries.join("&nbsp;&nbsp;&nbsp; "));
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
  const double left_px =
      title_px + QFontMetricsF(plot.y->labelsFont()).horizontalAdvance("00.00") + 16.0;
  const double top_px = kPlainMargin_px;
  const double bottom_px = time_labels ? labels_px + title_px + 16.0 : kPlainMargin_px;
  const QRectF area(left_px, top_px, size.width() - left_px - kRightMargin_px,
                    size.height() - top_px - bottom_px);
  if (area.width() <= 0.0 || area.height() <= 0.0 || area == plot.chart->plotArea()) return;
  plot.chart->setPlotArea(area);
  updateTimeAxes();
  redecimate();
}

void KinematicsPlots::updateTimeAxes() {
  for (QCategoryAxis* axis : {speed_.x, tail_.x})
    setPlotTimeTicks(axis, t0_s_, t1_s_, time_base_, plotWidth_px());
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
  const double unit_s = time_base_.unit.seconds;
  path_speed_->replace(toPoints(speed, unit_s));
  fix_speed_->replace(toPoints(fixes, unit_s));
  tail_beat_->replace(toPoints(tail, unit_s));

  // The value axes fit what is visible: the decimated points keep every column's extremes.
  double top_m_s = vmax_m_s_;
  for (const DecimatedSeries* d : {&speed, &fixes}) {
    for (double v : d->values) top_m_s = std::max(top_m_s, v);
  }
  setValueTicks(speed_.y, 0.0, top_m_s > 0.0 ? 1.05 * top_m_s : 1.0,
                std::max(2.0, speed_.chart->plotArea().height() / kValueTickSpacing_px));
  const auto [lo, hi] = std::minmax_element(tail.values.begin(), tail.values.end());
  const double lo_hz = tail.values.empty() ? 0.0 : *lo, hi_hz = tail.values.empty() ? 1.0 : *hi;
  const double pad_hz = std::max(0.02, 0.03 * (hi_hz - lo_hz));
  setValueTicks(tail_.y, std::max(0.0, lo_hz - pad_hz), hi_hz + pad_hz,
                std::max(2.0, tail_.chart->plotArea().height() / kValueTickSpacing_px));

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

}  // namespace sharksim::app
