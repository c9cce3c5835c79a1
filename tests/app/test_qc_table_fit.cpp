// The QC table fits its dock without horizontal scrolling: the width rule on its own, the
// compact flag families, and a real table view at the dock's narrowest and widest.
#include <gtest/gtest.h>

#include <QApplication>
#include <QHeaderView>
#include <QScrollBar>
#include <QTableView>
#include <numeric>

#include "QcTableFit.h"
#include "QcTableModel.h"
#include "core/sim/TrackLoader.h"
#include "core/track/QcFlags.h"

namespace sharksim::app {
namespace {

int sum(const std::vector<int>& v) {
  return std::accumulate(v.begin(), v.end(), 0);
}

TEST(QcTableFit, NaturalWidthsWithTheRestToTheStretchColumn) {
  const std::vector<int> natural = {40, 120, 60, 0, 90};  // the fourth is hidden
  const std::vector<int> widths = fitColumnWidths(natural, natural, {4, 1}, 4, 400);
  EXPECT_EQ(widths, (std::vector<int>{40, 120, 60, 0, 180}));
}

TEST(QcTableFit, ColumnsGiveWayInOrderDownToTheirMinimum) {
  const std::vector<int> natural = {40, 120, 60, 90}, minimum = {40, 70, 60, 50};
  // 310 wanted, 250 available: the flags (3) give 40, then the time (1) 20.
  EXPECT_EQ(fitColumnWidths(natural, minimum, {3, 1}, 3, 250), (std::vector<int>{40, 100, 60, 50}));
  // Narrower than every minimum (220 of 250 needed): every column in proportion, never more
  // than the width available.
  const std::vector<int> tight = fitColumnWidths(natural, minimum, {3, 1}, 3, 150);
  EXPECT_LE(sum(tight), 150);
  for (int w : tight) EXPECT_GE(w, 12);
}

TEST(QcTableFit, FlagsReadAsTheViewsFamilies) {
  EXPECT_EQ(flagFamiliesText(kExactDuplicate | kDuplicateTime), "duplicate");
  EXPECT_EQ(flagFamiliesText(kSpeed | kSpike), "speed, spike");
  EXPECT_EQ(flagFamiliesText(kInvalid), "invalid");
  EXPECT_EQ(flagFamiliesText(0), "");
}

// The seal file's first animal: 2,304 flagged rows with ISO dates, in a table as narrow as the
// dock allows and as wide as a 1600 px window's.
TEST(QcTableFit, TheSealTableNeedsNoHorizontalScrolling) {
  const AnalysisOptions options;
  const QcTable table = analyseIndividual(
      loadTrackFile(std::string(SHARKSIM_DATA_DIR) + "/bearded_seal_argos_alaska.csv", options), 0,
      options);
  QcTableModel model;
  model.setTable(&table);
  EXPECT_EQ(model.data(model.index(0, QcTableModel::kUsedColumn)).toString(), "");  // a check box
  QTableView view;
  view.setModel(&model);
  auto* fit = new QcTableFit(&view);
  for (int width : {290, 540}) {
    view.resize(width, 400);
    view.show();
    QApplication::processEvents();
    fit->fit();
    int total = 0;
    for (int c = 0; c < model.columnCount(); ++c)
      total += view.isColumnHidden(c) ? 0 : view.columnWidth(c);
    EXPECT_LE(total, view.viewport()->width()) << width;
    EXPECT_EQ(view.horizontalScrollBar()->maximum(), 0) << width;
    EXPECT_TRUE(view.isColumnHidden(QcTableModel::kXColumn));
    // The flags keep their icon and a few letters; the row numbers stay whole.
    EXPECT_GE(view.columnWidth(QcTableModel::kFlagsColumn), view.iconSize().width() + 30) << width;
    const QAbstractItemView* items = &view;
    EXPECT_GE(view.columnWidth(QcTableModel::kRowColumn),
              items->sizeHintForColumn(QcTableModel::kRowColumn) - 1)
        << width;
  }
  // Wide enough: every column at its natural width, the flags whole ("duplicate").
  EXPECT_GE(view.columnWidth(QcTableModel::kFlagsColumn),
            view.fontMetrics().horizontalAdvance("duplicate") + view.iconSize().width());
}

}  // namespace
}  // namespace sharksim::app
