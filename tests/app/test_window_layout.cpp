// The window's layout at the sizes users run it: the plots' legend, their repaint after a
// resize, the QC table without horizontal scrolling.
#include <gtest/gtest.h>

#include <QActionGroup>
#include <QApplication>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QScrollBar>
#include <QTableView>
#include <QTest>
#include <QtCharts/QChartView>

#include <vtkRenderer.h>

#include "KinematicsPlots.h"
#include "PlaybackBar.h"
#include "QcTableModel.h"
#include "WindowTestSupport.h"
#include "core/track/QcFlags.h"
#include "render/Overlay2D.h"
#include "render/PlaybackScene.h"
#include "render/TrackScene.h"

namespace sharksim::app {
namespace {

using namespace window_test;

// The speed outlier with the highest speed, put back on the path: the path goes faster than
// vmax and the plots' legend gains "faster than vmax".
std::size_t fastestOutlier(const QcTable& table) {
  std::size_t best = table.size();
  for (std::size_t i = 0; i < table.size(); ++i) {
    if ((table.fixes[i].flags & kSpeed) && !table.used[i] &&
        (best == table.size() || table.speed_m_s[i] > table.speed_m_s[best]))
      best = i;
  }
  return best;
}

// The user's steps: at 1024x700, put the fastest speed outlier back on the path. The plots'
// legend gains "faster than vmax" without overlapping its other entries.
TEST_F(MainWindowTest, ALegendEntryAddedByAQcToggleTakesItsOwnPlace) {
  window_->resize(1024, 700);
  ASSERT_TRUE(window_->openFile(kSample));
  QLabel* legend = window_->plots()->legend();
  EXPECT_FALSE(legend->text().contains("faster than vmax"));
  ASSERT_TRUE(window_->setFixUsed(fastestOutlier(*window_->table()), true));
  QApplication::processEvents();
  EXPECT_TRUE(legend->text().contains("faster than vmax"));
  EXPECT_GE(legend->height(), legend->heightForWidth(legend->width()));
  EXPECT_LE(legend->geometry().bottom(), window_->plots()->speedView()->geometry().top());
  window_->grabWindow().save(outputPath("window_1024_after_toggle.png"));
}

// Enlarging the window repaints the plots to their new edge (a grey band stayed on the right).
TEST_F(MainWindowTest, PlotsArePaintedToTheirEdgeAfterTheWindowGrows) {
  window_->resize(1024, 700);
  ASSERT_TRUE(window_->openFile(kSample));
  QApplication::processEvents();
  window_->resize(1600, 1000);
  QTest::qWait(100);
  QWidget* view = window_->plots()->speedView();
  ASSERT_GT(view->width(), 1500);
  const QImage image = view->grab().toImage().convertToFormat(QImage::Format_RGB32);
  int unpainted = 0;
  for (int x = image.width() * 3 / 4; x < image.width(); ++x) {
    for (int y = 1; y < 8; ++y) unpainted += image.pixel(x, y) != qRgb(255, 255, 255);
  }
  EXPECT_EQ(unpainted, 0);
  window_->grabWindow().save(outputPath("window_grown_to_1600.png"));
}

// The QC table's flag columns needed horizontal scrolling at every size; now every column fits
// the dock, in a 1024x700 window and a 1600x1000 one, and with the dock at its narrowest.
TEST_F(MainWindowTest, TheQcTableFitsItsDockWithoutScrolling) {
  ASSERT_TRUE(window_->openFile(kSeals));
  auto* table = window_->findChild<QTableView*>("qcTableView");
  ASSERT_NE(table, nullptr);
  auto* dock = window_->findChild<QDockWidget*>("qcDock");
  ASSERT_NE(dock, nullptr);
  for (const QSize size : {QSize(1024, 700), QSize(1600, 1000), QSize(1024, 700)}) {
    window_->resize(size);
    if (size.width() == 1024 && table->width() > 400)  // the second 1024: the narrowest dock
      window_->resizeDocks({dock}, {dock->minimumWidth()}, Qt::Horizontal);
    QTest::qWait(50);
    EXPECT_EQ(table->horizontalScrollBar()->maximum(), 0)
        << size.width() << "x" << size.height() << ", table " << table->width() << " px";
    int total = 0;
    for (int c = 0; c < table->model()->columnCount(); ++c)
      total += table->isColumnHidden(c) ? 0 : table->columnWidth(c);
    EXPECT_LE(total, table->viewport()->width());
    EXPECT_GT(table->columnWidth(QcTableModel::kFlagsColumn), 40);
  }
  window_->grabWindow().save(outputPath("window_qc_table_narrowest.png"));
}

// At 1024x700 the view's legend covered the scene's title: the title now keeps clear of it.
TEST_F(MainWindowTest, At1024x700TheLegendLeavesTheTitleClear) {
  window_->resize(1024, 700);
  QApplication::processEvents();
  for (const QString& file : {kSeals, kSample}) {
    ASSERT_TRUE(window_->openFile(file));
    QApplication::processEvents();
    window_->playbackBar()->seek(60.0);
    render::TrackScene& track = window_->scene()->track();
    const int view_px = window_->renderer()->GetSize()[0];
    // At the view's overlay scale (a narrow view is compact: a smaller legend and text).
    const int view_h = window_->renderer()->GetSize()[1];
    const double s = render::overlayScale(view_px, view_h);
    render::OverlayFont title_font;
    title_font.size_px = render::scaledFontPx(18, s);
    title_font.bold = true;
    const int title_right = 12 * s + render::textWidthPx(track.shownTitle(), title_font);
    EXPECT_LT(title_right, view_px - 10 * s - track.legendWidthPx()) << track.shownTitle();
    window_->grabWindow().save(
        outputPath(QString("window_1024_title_%1.png").arg(QFileInfo(file).baseName())));
  }
}

// The menus come from ui/MainWindow.ui; the code gives them meaning. What a user finds there:
TEST_F(MainWindowTest, TheMenusHoldEveryActionWithItsShortcut) {
  QStringList menus;
  for (QAction* menu : window_->menuBar()->actions()) menus << menu->text();
  EXPECT_EQ(menus, (QStringList{"&File", "&View", "&Playback", "&Help"}));
  auto shortcutOf = [&](const char* name) {
    auto* action = window_->findChild<QAction*>(name);
    return action ? action->shortcut().toString() : QString("(missing)");
  };
  EXPECT_EQ(shortcutOf("actionPlayPause"), "Space");
  EXPECT_EQ(shortcutOf("actionStepForward"), "Ctrl+Right");
  EXPECT_EQ(shortcutOf("actionStepBack"), "Ctrl+Left");
  EXPECT_EQ(shortcutOf("actionCameraFollow"), "F");
  EXPECT_EQ(shortcutOf("actionCameraOverview"), "T");
  EXPECT_EQ(shortcutOf("actionTrueSize"), "S");
  // One colouring and one camera at a time, each naming what it sets.
  auto* colourings = window_->findChild<QActionGroup*>("colouringGroup");
  auto* cameras = window_->findChild<QActionGroup*>("cameraGroup");
  ASSERT_NE(colourings, nullptr);
  ASSERT_NE(cameras, nullptr);
  EXPECT_TRUE(colourings->isExclusive());
  EXPECT_EQ(colourings->actions().size(), 4);
  EXPECT_EQ(cameras->actions().size(), 5);
  QStringList modes;
  for (QAction* a : cameras->actions()) modes << a->data().toString();
  EXPECT_EQ(modes, (QStringList{"follow", "orbit", "top", "overview", "free"}));
  int checked = 0;
  for (QAction* a : colourings->actions()) checked += a->isChecked();
  EXPECT_EQ(checked, 1);
}

}  // namespace
}  // namespace sharksim::app
