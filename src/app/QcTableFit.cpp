#include "QcTableFit.h"

#include <QAbstractItemModel>
#include <QEvent>
#include <QHeaderView>
#include <QMenu>
#include <QScrollBar>
#include <QTableView>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "QcTableModel.h"

namespace sharksim::app {
namespace {

constexpr int kFloor_px = 12;

// Characters a column keeps when it gives way: enough to recognise what it says.
int minimumChars(int column) {
  switch (column) {
    case QcTableModel::kFlagsColumn:
      return 8;  // after the glyph icon: "speed", "duplicate"
    case QcTableModel::kTimeColumn:
      return 10;  // "2011-06-16" or "1031.100"
    case QcTableModel::kSeverityColumn:
      return 4;
    default:
      return 6;
  }
}

}  // namespace

std::vector<int> fitColumnWidths(const std::vector<int>& natural, const std::vector<int>& minimum,
                                 const std::vector<int>& give_way, int stretch, int available) {
  std::vector<int> widths = natural;
  int excess = std::accumulate(natural.begin(), natural.end(), 0) - available;
  if (excess <= 0) {
    if (stretch >= 0 && stretch < static_cast<int>(widths.size())) widths[stretch] -= excess;
    return widths;
  }
  for (int c : give_way) {
    const int cut = std::clamp(widths[c] - minimum[c], 0, excess);
    widths[c] -= cut;
    excess -= cut;
  }
  // Narrower than every minimum: each visible column gives way in proportion to its width.
  int room = 0;
  for (int w : widths) room += std::max(0, w - kFloor_px);
  if (excess > 0 && room > 0) {
    const double share = std::min(1.0, static_cast<double>(excess) / room);
    for (int& w : widths) {
      if (w > kFloor_px) w -= static_cast<int>(std::ceil((w - kFloor_px) * share));
    }
  }
  return widths;
}

QcTableFit::QcTableFit(QTableView* view) : QObject(view), view_(view), viewport_(view->viewport()) {
  QHeaderView* header = view->horizontalHeader();
  header->setSectionResizeMode(QHeaderView::Fixed);  // widths are ours (fit)
  header->setStretchLastSection(false);
  header->setMinimumSectionSize(kFloor_px);
  // Column widths from the first 100 rows, not 1,000 (Qt's default): a million-fix track's
  // thousands of flagged rows otherwise cost every fit tens of milliseconds.
  header->setResizeContentsPrecision(100);
  header->setContextMenuPolicy(Qt::CustomContextMenu);
  connect(header, &QHeaderView::customContextMenuRequested, this, &QcTableFit::showColumnMenu);
  view->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // the columns always fit
  view->setTextElideMode(Qt::ElideRight);
  // What a review needs at a glance; the position is in the view, which selecting a row moves
  // to, and the header's menu brings any column back.
  for (int c : {QcTableModel::kTSecondsColumn, QcTableModel::kXColumn, QcTableModel::kYColumn})
    view->setColumnHidden(c, true);
  view->viewport()->installEventFilter(this);
  QAbstractItemModel* model = view->model();
  connect(model, &QAbstractItemModel::modelReset, this, &QcTableFit::fit);
  connect(model, &QAbstractItemModel::layoutChanged, this, &QcTableFit::fit);
  connect(model, &QAbstractItemModel::dataChanged, this, &QcTableFit::fit);
}

void QcTableFit::fit() {
  const QAbstractItemModel* model = view_->model();
  const int columns = model ? model->columnCount() : 0;
  if (columns == 0) return;
  const QHeaderView* header = view_->horizontalHeader();
  const int char_px = view_->fontMetrics().averageCharWidth();
  std::vector<int> natural(columns, 0), minimum(columns, 0);
  for (int c = 0; c < columns; ++c) {
    if (view_->isColumnHidden(c)) continue;
    // QTableView's override is protected; QAbstractItemView's public entry calls it.
    const QAbstractItemView* items = view_;
    // Qt's header hint keeps room for a sort arrow in every section; only the sorted one has it.
    const QString label = view_->model()->headerData(c, Qt::Horizontal).toString();
    const int arrow_px = header->sortIndicatorSection() == c ? 16 : 0;
    const int header_px = header->fontMetrics().horizontalAdvance(label) + 14 + arrow_px;
    natural[c] = std::max(items->sizeHintForColumn(c), header_px);
    const int icon_px = c == QcTableModel::kFlagsColumn ? view_->iconSize().width() + 8 : 0;
    minimum[c] = std::min(natural[c], icon_px + minimumChars(c) * char_px + 8);
  }
  // The severity reads from the glyph icon too (a ring: excluded), so it goes before the time.
  const std::vector<int> give_way = {QcTableModel::kFlagsColumn, QcTableModel::kSeverityColumn,
                                     QcTableModel::kTimeColumn,  QcTableModel::kYColumn,
                                     QcTableModel::kXColumn,     QcTableModel::kTSecondsColumn};
  const std::vector<int> widths = fitColumnWidths(
      natural, minimum, give_way, QcTableModel::kFlagsColumn, view_->viewport()->width());
  for (int c = 0; c < columns; ++c) {
    if (!view_->isColumnHidden(c) && view_->columnWidth(c) != widths[c])
      view_->setColumnWidth(c, widths[c]);
  }
}

bool QcTableFit::eventFilter(QObject* watched, QEvent* event) {
  // The viewport as it was given: while the view is being destroyed it is no longer a scroll
  // area, and asking it for its viewport is undefined (UBSan found it).
  if (watched == viewport_ && event->type() == QEvent::Resize) fit();
  return QObject::eventFilter(watched, event);
}

void QcTableFit::showColumnMenu(const QPoint& at) {
  const QAbstractItemModel* model = view_->model();
  QMenu menu;
  for (int c = 0; c < model->columnCount(); ++c) {
    QAction* action = menu.addAction(model->headerData(c, Qt::Horizontal).toString());
    action->setCheckable(true);
    action->setChecked(!view_->isColumnHidden(c));
    connect(action, &QAction::toggled, this, [this, c](bool shown) {
      view_->setColumnHidden(c, !shown);
      fit();
    });
  }
  menu.exec(view_->horizontalHeader()->mapToGlobal(at));
}

}  // namespace sharksim::app
