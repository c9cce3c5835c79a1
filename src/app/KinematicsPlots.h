// Speed and tail-beat frequency against clock time, stacked on one time axis: the path speed with
// the speeds between fixes as dots, stretches faster than vmax shaded, vmax dashed; below it the
// tail-beat frequency. A cursor marks the clock; click or drag asks to seek, the wheel zooms time.
// Series are min/max-decimated to the plot's pixel width on every range change, so a
// million-sample track draws about two points per pixel column. The time axis reads dates for
// absolute data (PlotTimeAxis.h).
//
// Both plot areas are set by hand (setPlotArea) so the two time axes line up pixel for pixel
// (Qt's own layout of a 110 px chart also elides its axis labels). Qt Charts then stops laying
// out the rest of the chart while the plot area is fixed: its legend kept its first place and
// overlapped itself when an entry appeared, and its white background kept its first size when
// the window grew. So the legend is a label above the plots, which wraps when narrow, and the
// white is the view's own background.
#pragma once

#include <QSize>
#include <QString>
#include <QWidget>
#include <QtCharts/QChartGlobal>

#include <memory>
#include <utility>

#include "PlotTimeAxis.h"
#include "core/sim/KinematicsSeries.h"
#include "core/util/BackgroundRelease.h"

class QLabel;

QT_CHARTS_BEGIN_NAMESPACE
class QAreaSeries;
class QCategoryAxis;
class QChart;
class QChartView;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
QT_CHARTS_END_NAMESPACE

namespace sharksim::app {

class KinematicsPlots : public QWidget {
  Q_OBJECT

 public:
  explicit KinematicsPlots(QWidget* parent = nullptr);

  // Shows the whole track. Pass an rvalue to keep a million-fix series from being copied.
  // `dates`: label the time axis with UTC dates, clock time 0 being `epoch_start_s`.
  void setSeries(KinematicsSeries series, double vmax_m_s, bool dates = false,
                 double epoch_start_s = 0.0);
  // The file and individual, written above the plots in exported pictures.
  void setTitle(const QString& title) { title_ = title; }
  QString title() const { return title_; }
  bool hasSeries() const { return series_ != nullptr; }

  // Moves the cursor only (two 2-point series), and only when it moves a quarter pixel: every
  // repaint of it repaints the plot items under it.
  void setCursorTime(double t_s);
  double cursorTime() const { return cursor_t_s_; }

  // Clamped to the track; both plots show the same range. Emits visibleRangeChanged.
  void setVisibleRange(double t0_s, double t1_s);
  void resetZoom();
  std::pair<double, double> visibleRange() const { return {t0_s_, t1_s_}; }
  // Zooms by `factor` (< 1 narrows) keeping the time under the pointer where it is.
  void zoomAround(double t_s, double factor);

  // Clock time under an x coordinate of this widget (not clamped to the track), and back.
  double timeAtX(int x_px) const;
  int xAtTime(double t_s) const;
  int plotWidth_px() const;

  // The plots re-laid out at `size` (PNG) or at the widget's size (SVG); written to a temporary
  // file beside `path` and renamed over it. On failure returns false and says why in `error`.
  bool exportPng(const QString& path, QSize size, QString* error = nullptr) const;
  bool exportSvg(const QString& path, QString* error = nullptr) const;

  // For tests and the main window.
  QtCharts::QChartView* speedView() const { return speed_.view; }
  QtCharts::QChartView* tailBeatView() const { return tail_.view; }
  QtCharts::QLineSeries* pathSpeedSeries() const { return path_speed_; }
  QtCharts::QScatterSeries* fixSpeedSeries() const { return fix_speed_; }
  QtCharts::QLineSeries* tailBeatSeries() const { return tail_beat_; }
  QtCharts::QAreaSeries* illegalShading() const { return illegal_; }
  QtCharts::QCategoryAxis* speedTimeAxis() const { return speed_.x; }
  QtCharts::QCategoryAxis* tailBeatTimeAxis() const { return tail_.x; }
  QLabel* legend() const { return legend_; }
  QString timeAxisTitle() const { return plotTimeTitle(time_base_); }

 signals:
  void seekRequested(double t_s);
  void visibleRangeChanged(double t0_s, double t1_s);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  // One of the stacked plots: chart, view, axes and the cursor line drawn over its series.
  struct Plot {
    QtCharts::QChart* chart = nullptr;
    QtCharts::QChartView* view = nullptr;
    QtCharts::QCategoryAxis* x = nullptr;
    QtCharts::QValueAxis* y = nullptr;
    QtCharts::QLineSeries* cursor = nullptr;
  };
  Plot makePlot(const QString& y_title, bool time_labels);
  template <typename Series>
  Series* add(const Plot& plot, Series* series);
  void layoutPlotArea(const Plot& plot, bool time_labels);
  void redecimate();
  void updateTimeAxes();
  void updateShading();
  void updateCursor();
  double cursorPx() const;
  void adopt(std::shared_ptr<const KinematicsSeries> series, double vmax_m_s,
             const PlotTimeBase& base);
  void updateLegend();
  std::unique_ptr<KinematicsPlots> offscreenCopy(QSize size) const;
  double toAxis(double t_s) const { return t_s / time_base_.unit.seconds; }

  std::shared_ptr<const KinematicsSeries> series_;
  BackgroundRelease release_;  // a replaced series: 400 MB for ten million fixes
  double vmax_m_s_ = 0.0;
  double t0_s_ = 0.0, t1_s_ = 1.0;
  double cursor_t_s_ = 0.0;
  double cursor_drawn_px_ = -1e9;  // from the plot area's left edge
  PlotTimeBase time_base_;         // the axis unit by the track's duration, dates or not
  bool dragging_ = false;
  QString title_;
  QLabel* legend_ = nullptr;
  QLabel* title_label_ = nullptr;  // shown in exported pictures only

  Plot speed_, tail_;
  QtCharts::QAreaSeries* illegal_ = nullptr;
  QtCharts::QLineSeries* illegal_upper_ = nullptr;
  QtCharts::QLineSeries* path_speed_ = nullptr;
  QtCharts::QScatterSeries* fix_speed_ = nullptr;
  QtCharts::QLineSeries* vmax_line_ = nullptr;
  QtCharts::QLineSeries* tail_beat_ = nullptr;
};

}  // namespace sharksim::app
