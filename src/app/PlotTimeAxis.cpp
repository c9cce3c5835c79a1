#include "PlotTimeAxis.h"

#include <QFontMetricsF>
#include <QStringList>
#include <QtCharts/QCategoryAxis>
#include <algorithm>
#include <cmath>

#include "core/util/TimeTicks.h"

using namespace QtCharts;

namespace sharksim::app {
namespace {

constexpr double kLabelGap_px = 12.0;

std::vector<TimeTick> ticksFor(double t0_s, double t1_s, const PlotTimeBase& base, double count) {
  if (!base.dates) return relativeTimeTicks(t0_s, t1_s, count, base.unit);
  std::vector<TimeTick> ticks =
      dateTicks(base.epoch_start_s + t0_s, base.epoch_start_s + t1_s, count);
  for (TimeTick& tick : ticks) tick.t_s -= base.epoch_start_s;
  return ticks;
}

}  // namespace

QString plotTimeTitle(const PlotTimeBase& base) {
  if (base.dates) return QObject::tr("date (UTC)");
  return QObject::tr("time since first fix (%1)").arg(QString::fromLatin1(base.unit.name));
}

void setPlotTimeTicks(QCategoryAxis* axis, double t0_s, double t1_s, const PlotTimeBase& base,
                      double width_px, double min_spacing_px) {
  const double lo = t0_s / base.unit.seconds, hi = t1_s / base.unit.seconds;
  const QFontMetricsF metrics(axis->labelsFont());
  // Fewer ticks until the widest label keeps clear of its neighbours ("5 Oct 14:00" needs more
  // room than "14:00"); the count only ever falls, so this ends.
  std::vector<TimeTick> ticks;
  for (double count = std::max(2.0, width_px / min_spacing_px); count >= 1.0; count -= 1.0) {
    ticks = ticksFor(t0_s, t1_s, base, count);
    double widest = 0.0;
    for (const TimeTick& tick : ticks)
      widest = std::max(widest, metrics.horizontalAdvance(QString::fromStdString(tick.label)));
    const double spacing_px =
        ticks.size() > 1 ? (ticks[1].t_s - ticks[0].t_s) / std::max(1e-12, t1_s - t0_s) * width_px
                         : width_px;
    if (spacing_px >= widest + kLabelGap_px) break;
  }
  for (const QString& label : axis->categoriesLabels()) axis->remove(label);
  // Qt first, so the categories' end values lie inside the range it checks them against.
  axis->setRange(lo, hi);
  axis->setStartValue(lo);
  QStringList used;
  for (const TimeTick& tick : ticks) {
    QString label = QString::fromStdString(tick.label);
    // QCategoryAxis keys categories by their label; a date axis repeats "06:00" on another
    // day. A zero-width space per repeat keeps them apart and draws nothing.
    while (used.contains(label)) label += QChar(0x200B);
    used << label;
    axis->append(label, tick.t_s / base.unit.seconds);
  }
}

}  // namespace sharksim::app
