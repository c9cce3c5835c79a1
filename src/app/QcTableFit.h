// Keeps the QC table within its dock at any width: no horizontal scrolling. Columns take the
// width their contents need (from the first 100 rows, as Qt's own sizing); the flags column
// takes what is left. When that is not enough, the columns whose text reads well cut short
// give way first (flags, then time, then severity, then the coordinates), down to a few
// characters each, elided, with the full text in their tool tips. t_s, x_m and y_m are hidden
// (the time column says when, as the playback bar does; selecting a row shows where); the
// header's context menu shows any column.
#pragma once

#include <QObject>
#include <vector>

class QTableView;

namespace sharksim::app {

// The widths of columns with `natural` widths in `available` pixels: all natural and the
// surplus to `stretch` when they fit; else cut from the columns of `give_way`, in order, down to
// their `minimum`, and beyond that from every column in proportion (never below 12 px).
// Hidden columns have natural and minimum 0. Pure, for tests.
std::vector<int> fitColumnWidths(const std::vector<int>& natural, const std::vector<int>& minimum,
                                 const std::vector<int>& give_way, int stretch, int available);

class QcTableFit : public QObject {
  Q_OBJECT

 public:
  // `view` shows a QcTableModel (through any proxy); the fit follows its resizes and resets.
  explicit QcTableFit(QTableView* view);

  // Sets every column's width for the view's current width and rows.
  void fit();

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void showColumnMenu(const QPoint& at);

  QTableView* view_;
  QObject* viewport_;  // the view's, compared with, never called
};

}  // namespace sharksim::app
