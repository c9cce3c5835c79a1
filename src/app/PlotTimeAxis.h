// The plots' shared time axis: round ticks from the core (TimeTicks.h), as many as fit the
// plot's width with their labels apart, on a Qt Charts QCategoryAxis (labels on the values).
// Times since the first fix for data in seconds ("time since first fix (min)"), UTC dates for
// absolute data ("Oct 2011, Nov, ..."), whatever the zoom.
#pragma once

#include <QString>
#include <QtCharts/QChartGlobal>

#include "core/util/TimeText.h"

QT_CHARTS_BEGIN_NAMESPACE
class QCategoryAxis;
QT_CHARTS_END_NAMESPACE

namespace sharksim::app {

// How the plots' clock times (seconds since the first fix) map to what the axis says.
struct PlotTimeBase {
  bool dates = false;          // absolute (UTC) data: label dates
  double epoch_start_s = 0.0;  // the UTC time of clock time 0, seconds since 1970
  SpanUnit unit;               // the axis values' unit (chooseSpanUnit of the track's duration)
};

// "time since first fix (min)", or "date (UTC)".
QString plotTimeTitle(const PlotTimeBase& base);

// Sets `axis` to [t0_s, t1_s] (clock seconds, shown in base.unit) with ticks no closer than
// `min_spacing_px` between label centres, nor so close that the widest label would touch its
// neighbour, in a plot `width_px` wide.
void setPlotTimeTicks(QtCharts::QCategoryAxis* axis, double t0_s, double t1_s,
                      const PlotTimeBase& base, double width_px, double min_spacing_px = 90.0);

}  // namespace sharksim::app
