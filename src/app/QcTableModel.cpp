#include "QcTableModel.h"

#include <QBrush>
#include <QColor>
#include <QIcon>
#include <QPainter>
#include <QPixmap>
#include <cmath>
#include <map>

#include "core/track/QcCsv.h"
#include "core/track/QcFlags.h"
#include "render/FlagStyle.h"

namespace sharksim::app {
namespace {

// The same colour and shape the 3D view marks the fix with: a ring when it is not used.
QIcon glyphIcon(render::FlagFamily family, bool used) {
  static std::map<std::pair<int, bool>, QIcon> cache;
  const auto key = std::make_pair(static_cast<int>(family), used);
  auto found = cache.find(key);
  if (found != cache.end()) return found->second;
  const auto& rgb = render::flagFamilyStyle(family).colour;
  QPixmap pixmap(14, 14);
  pixmap.fill(Qt::transparent);
  QPainter painter(&pixmap);
  painter.setRenderHint(QPainter::Antialiasing);
  const QColor colour(rgb[0], rgb[1], rgb[2]);
  if (used) {
    painter.setPen(QPen(QColor(30, 30, 30), 1.2));
    painter.setBrush(colour);
    painter.drawEllipse(QRectF(1.5, 1.5, 11, 11));
  } else {
    painter.setPen(QPen(colour, 2.6));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(QRectF(2.5, 2.5, 9, 9));
  }
  painter.end();
  return cache.emplace(key, QIcon(pixmap)).first->second;
}

QString number(double value, int decimals) {
  return std::isfinite(value) ? QString::number(value, 'f', decimals) : QString();
}

}  // namespace

QcTableModel::QcTableModel(QObject* parent) : QAbstractTableModel(parent) {}

void QcTableModel::setTable(const QcTable* table) {
  beginResetModel();
  table_ = table;
  rebuildRows();
  endResetModel();
}

void QcTableModel::setFlaggedOnly(bool flagged_only) {
  if (flagged_only == flagged_only_) return;
  beginResetModel();
  flagged_only_ = flagged_only;
  rebuildRows();
  endResetModel();
}

void QcTableModel::rebuildRows() {
  rows_.clear();
  if (!table_) return;
  rows_.reserve(flagged_only_ ? table_->summary.flagged : table_->size());
  for (std::size_t i = 0; i < table_->size(); ++i) {
    if (!flagged_only_ || table_->fixes[i].flags != 0) rows_.push_back(i);
  }
}

int QcTableModel::rowOfFix(std::size_t fix_index) const {
  const auto it = std::lower_bound(rows_.begin(), rows_.end(), fix_index);
  return it != rows_.end() && *it == fix_index ? static_cast<int>(it - rows_.begin()) : -1;
}

int QcTableModel::rowCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : static_cast<int>(rows_.size());
}

int QcTableModel::columnCount(const QModelIndex& parent) const {
  return parent.isValid() ? 0 : kColumnCount;
}

QVariant QcTableModel::data(const QModelIndex& index, int role) const {
  if (!table_ || !index.isValid() || index.row() >= static_cast<int>(rows_.size())) return {};
  const std::size_t i = rows_[static_cast<std::size_t>(index.row())];
  const Fix& fix = table_->fixes[i];
  const bool has_position = (fix.flags & kInvalid) == 0;
  const bool used = table_->used[i] != 0;
  switch (role) {
    case Qt::DisplayRole:
      switch (index.column()) {
        case kRowColumn:
          return static_cast<qulonglong>(fix.row);
        case kTimeColumn:
          return QString::fromStdString(
              formatTrackTime(fix.time_s, table_->time_kind, table_->time_decimals));
        case kStationColumn:
          return table_->hasStations() ? QString::fromStdString(table_->stationOf(i)) : QString();
        case kTSecondsColumn:
          return number(table_->t_s(i), secondsDecimals(table_->time_decimals));
        case kXColumn:
          return has_position ? number(fix.x_m, 2) : QString();
        case kYColumn:
          return has_position ? number(fix.y_m, 2) : QString();
        case kSpeedColumn:
          return number(table_->speed_m_s[i], 3);
        case kSeverityColumn:
          return qcSeverityText(qcSeverity(*table_, i));
        case kFlagsColumn:
          return flagFamiliesText(fix.flags);
        case kUsedColumn:
          return {};  // the check box says it
      }
      return {};
    case kSortRole:
      switch (index.column()) {
        case kRowColumn:
          return static_cast<qulonglong>(fix.row);
        case kTimeColumn:
        case kTSecondsColumn:
          return table_->t_s(i);
        case kStationColumn:
          return table_->hasStations() ? QString::fromStdString(table_->stationOf(i)) : QString();
        case kXColumn:
          return fix.x_m;
        case kYColumn:
          return fix.y_m;
        case kSpeedColumn:
          return std::isfinite(table_->speed_m_s[i]) ? table_->speed_m_s[i] : -1.0;
        case kSeverityColumn:
          return static_cast<int>(qcSeverity(*table_, i));
        case kFlagsColumn:
          return QString::fromStdString(qcFlagList(fix.flags));
        case kUsedColumn:
          return used ? 1 : 0;
      }
      return {};
    case Qt::CheckStateRole:
      if (index.column() == kUsedColumn) return used ? Qt::Checked : Qt::Unchecked;
      return {};
    case Qt::DecorationRole:
      if (index.column() == kFlagsColumn) {
        if (const auto family = render::glyphFamily(fix.flags)) {
          return glyphIcon(*family, used || *family == render::FlagFamily::Invalid);
        }
      }
      return {};
    case Qt::ToolTipRole:
      if (index.column() == kFlagsColumn && fix.flags != 0) return flagDescriptions(fix.flags);
      // The column may be narrower than a date: the whole of it.
      if (index.column() == kTimeColumn)
        return QString::fromStdString(
            formatTrackTime(fix.time_s, table_->time_kind, table_->time_decimals));
      if (index.column() == kUsedColumn) {
        return used ? tr("The path goes through this fix. Untick to exclude it.")
                    : tr("The path skips this fix (an excluding flag, or excluded by hand). "
                         "Tick to use it anyway.");
      }
      return {};
    case Qt::TextAlignmentRole:
      return index.column() == kFlagsColumn || index.column() == kTimeColumn ||
                     index.column() == kStationColumn
                 ? QVariant(Qt::AlignLeft | Qt::AlignVCenter)
                 : QVariant(Qt::AlignRight | Qt::AlignVCenter);
    case Qt::ForegroundRole:
      if (!used) return QBrush(QColor(120, 120, 120));
      return {};
  }
  return {};
}

QVariant QcTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
  if (orientation != Qt::Horizontal) return {};
  static const char* const names[kColumnCount] = {"row", "time",  "station",  "t_s",   "x_m",
                                                  "y_m", "speed", "severity", "flags", "used"};
  static const char* const severity_tip =
      "excluded: a flag keeps the fix off the path; check: used against such a flag (by "
      "hand); note: a flag that only informs (gap, time reversal)";
  static const char* const flags_tip =
      "Quality-control flags, by family as in the view's legend; hover a cell for each flag and "
      "what it means";
  static const char* const tips[kColumnCount] = {
      "Line in the file (the header is line 1)",
      "Time stamp as in the file: ISO 8601 UTC, or seconds",
      "Receiver (station) that heard this acoustic detection",
      "Seconds since the individual's first fix",
      "East of the origin (the first fix), metres",
      "North of the origin, metres",
      "Speed from the previous used fix, m/s (the QC CSV's speed_m_s)",
      severity_tip,
      flags_tip,
      "Whether the path goes through this fix; tick or untick to override the flags"};
  if (section < 0 || section >= kColumnCount) return {};
  if (role == Qt::DisplayRole) return QString::fromLatin1(names[section]);
  if (role == Qt::ToolTipRole)
    return tr(tips[section]) + "\n" + tr("Right-click the header to show or hide columns");
  return {};
}

Qt::ItemFlags QcTableModel::flags(const QModelIndex& index) const {
  Qt::ItemFlags f = QAbstractTableModel::flags(index);
  if (index.column() == kUsedColumn && table_) {
    const std::size_t i = rows_[static_cast<std::size_t>(index.row())];
    if ((table_->fixes[i].flags & kInvalid) == 0) f |= Qt::ItemIsUserCheckable;
  }
  return f;
}

bool QcTableModel::setData(const QModelIndex& index, const QVariant& value, int role) {
  if (!table_ || role != Qt::CheckStateRole || index.column() != kUsedColumn) return false;
  const std::size_t i = rows_[static_cast<std::size_t>(index.row())];
  emit useToggled(i, value.toInt() == Qt::Checked);
  return true;
}

void QcTableModel::refresh() {
  if (rows_.empty()) return;
  emit dataChanged(index(0, 0), index(static_cast<int>(rows_.size()) - 1, kColumnCount - 1));
}

QString qcSeverityText(QcSeverity severity) {
  return QObject::tr(qcSeverityName(severity));
}

QString flagFamiliesText(std::uint32_t flags) {
  QStringList families;
  for (const render::FlagFamilyStyle& style : render::flagFamilyStyles()) {
    if ((flags & style.bits) == 0) continue;
    // The legend's "invalid (not drawn)" is plain "invalid" in a table of fixes.
    const QString label =
        QString::fromLatin1(style.label.data(), static_cast<int>(style.label.size()));
    families << label.left(label.indexOf(" (")).trimmed();
  }
  return families.join(", ");
}

QString flagDescriptions(std::uint32_t flags) {
  QStringList lines;
  for (QcFlag flag : allQcFlags()) {
    if ((flags & flag) == 0) continue;
    lines << QString::fromLatin1(qcFlagName(flag).data(),
                                 static_cast<int>(qcFlagName(flag).size())) +
                 ": " +
                 QString::fromUtf8(qcFlagDescription(flag).data(),
                                   static_cast<int>(qcFlagDescription(flag).size()));
  }
  return lines.join('\n');
}

QString flagCountsText(const QcTable& table) {
  const std::size_t flagged = table.summary.flagged;
  QStringList counts;
  for (QcFlag flag : allQcFlags()) {
    const std::string name(qcFlagName(flag));
    const auto it = table.summary.flag_counts.find(name);
    if (it != table.summary.flag_counts.end() && it->second > 0) {
      counts << QString("%1 %2").arg(QString::fromStdString(name)).arg(it->second);
    }
  }
  QString text = QObject::tr("%1 of %2 fixes flagged, %3 used")
                     .arg(flagged)
                     .arg(table.size())
                     .arg(table.summary.used);
  if (!counts.isEmpty()) text += ": " + counts.join(", ");
  return text;
}

QString flagCountsToolTip(const QcTable& table) {
  QString html = "<table>";
  for (QcFlag flag : allQcFlags()) {
    const std::string name(qcFlagName(flag));
    const auto it = table.summary.flag_counts.find(name);
    const std::size_t count = it == table.summary.flag_counts.end() ? 0 : it->second;
    html += QString("<tr><td><b>%1</b></td><td align=right>&nbsp;%2&nbsp;</td><td>%3</td></tr>")
                .arg(QString::fromStdString(name))
                .arg(count)
                .arg(QString::fromUtf8(qcFlagDescription(flag).data(),
                                       static_cast<int>(qcFlagDescription(flag).size()))
                         .toHtmlEscaped());
  }
  return html + "</table>";
}

}  // namespace sharksim::app
