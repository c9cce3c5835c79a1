// Smoke tests of the main window: open, errors, individuals, export, selection, recent files.

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include <QAction>
#include <QApplication>
#include <QCursor>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QItemSelectionModel>
#include <QMimeData>
#include <QMouseEvent>
#include <QProcess>
#include <QSet>
#include <QSettings>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTemporaryDir>
#include <QToolTip>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include "PlaybackView.h"

#include <QTest>
#include <QtCharts/QChartView>

#include "KinematicsPlots.h"
#include "MainWindow.h"
#include "PlaybackBar.h"
#include "QcTableModel.h"
#include "WindowTestSupport.h"
#include "core/sim/TrackLoader.h"
#include "core/track/QcFlags.h"
#include "render/FlagStyle.h"
#include "render/PlaybackScene.h"
#include "render/SharkActor.h"
#include "render/TrackScene.h"

namespace sharksim::app {
namespace {

using namespace window_test;

TEST_F(MainWindowTest, OpeningTheSampleListsItsFlaggedFixes) {
  ASSERT_TRUE(window_->openFile(kSample)) << window_->lastError().toStdString();
  ASSERT_NE(window_->table(), nullptr);
  EXPECT_EQ(window_->table()->size(), 678u);
  // 3 exact and 3 time duplicates, 2 gaps, 3 speed outliers (data/*.truth.json).
  EXPECT_EQ(flaggedFixes(*window_->table()), 11u);
  EXPECT_EQ(window_->qcModel()->rowCount(), 11);
  window_->qcModel()->setFlaggedOnly(false);
  EXPECT_EQ(window_->qcModel()->rowCount(), 678);
  EXPECT_EQ(window_->individuals().size(), 1);
}

// The 3D view is a window of its own: a file dropped on it must still reach the main window.
TEST_F(MainWindowTest, AFileDroppedOnTheViewOpens) {
  QWindow* view = window_->trackView()->embeddedOpenGLWindow();
  ASSERT_NE(view, nullptr);
  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(kSample)});
  QDragEnterEvent enter(QPoint(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view, &enter);
  EXPECT_TRUE(enter.isAccepted());
  QDropEvent drop(QPointF(50, 50), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(view, &drop);
  ASSERT_NE(window_->table(), nullptr) << window_->lastError().toStdString();
  EXPECT_EQ(window_->table()->size(), 678u);
}

// Resting the pointer on a legend entry of the view explains its flags (the view's own window
// gets no tool-tip events from Qt: the main window times the hover itself).
TEST_F(MainWindowTest, HoveringALegendEntryExplainsItsFlags) {
  ASSERT_TRUE(window_->openFile(kSample));
  QApplication::processEvents();
  QVTKOpenGLStereoWidget* view = window_->trackView();
  const int height = view->height();
  // A point of the legend's speed entry, found through the scene (VTK counts from the bottom).
  std::optional<QPoint> entry;
  for (int y = 0; y < height && !entry; y += 2) {
    for (int x = 0; x < view->width() && !entry; x += 4) {
      if (window_->scene()->track().legendFamilyAt(x, height - y) == render::FlagFamily::Speed)
        entry = QPoint(x, y);
    }
  }
  ASSERT_TRUE(entry.has_value()) << "no speed entry in the legend";
  // The real pointer goes there too: where it is decides the enter and leave events the view's
  // window gets (a leave hides the tip).
  QCursor::setPos(view->mapToGlobal(*entry));
  QApplication::processEvents();
  QMouseEvent move(QEvent::MouseMove, *entry, view->mapToGlobal(*entry), Qt::NoButton, Qt::NoButton,
                   Qt::NoModifier);
  QApplication::sendEvent(view->embeddedOpenGLWindow(), &move);
  QElapsedTimer waited;
  waited.start();
  while (!QToolTip::isVisible() && waited.elapsed() < 3000) QApplication::processEvents();
  ASSERT_TRUE(QToolTip::isVisible());
  EXPECT_EQ(QToolTip::text(),
            flagDescriptions(render::flagFamilyStyle(render::FlagFamily::Speed).bits));
  EXPECT_TRUE(QToolTip::text().contains("speed", Qt::CaseInsensitive))
      << QToolTip::text().toStdString();
}

TEST_F(MainWindowTest, ABadFileReportsTheReadersMessageAndKeepsTheTrack) {
  ASSERT_TRUE(window_->openFile(kSample));
  QTemporaryDir dir;
  const QString bad = dir.filePath("bad.csv");
  {
    std::ofstream out(bad.toStdString());
    out << "t,x\n1,2\n";
  }
  std::string expected;
  try {
    loadTrackFile(bad.toStdString(), AnalysisOptions{});
  } catch (const std::exception& e) {
    expected = e.what();
  }
  ASSERT_FALSE(expected.empty()) << "the core accepted a file without y";

  QStringList errors;
  QObject::connect(window_.get(), &MainWindow::errorOccurred,
                   [&](const QString& message) { errors << message; });
  EXPECT_FALSE(window_->openFile(bad));
  ASSERT_EQ(errors.size(), 1);
  EXPECT_EQ(errors.first().toStdString(), expected);
  EXPECT_EQ(window_->lastError().toStdString(), expected);
  // Still the sample, whole.
  ASSERT_NE(window_->table(), nullptr);
  EXPECT_EQ(window_->table()->size(), 678u);
  EXPECT_EQ(window_->qcModel()->rowCount(), 11);
}

TEST_F(MainWindowTest, AMissingFileIsAnErrorNamingIt) {
  EXPECT_FALSE(window_->openFile("/no/such/track.csv"));
  EXPECT_TRUE(window_->lastError().contains("/no/such/track.csv"))
      << window_->lastError().toStdString();
  EXPECT_EQ(window_->table(), nullptr);
  EXPECT_EQ(window_->qcModel()->rowCount(), 0);
}

// Nothing can be exported before a track is loaded, nor after a failed load with none; once a
// track is loaded a failed load keeps it and its exports.
TEST_F(MainWindowTest, ExportsAreEnabledOnlyWithATrack) {
  const QStringList names = {"actionExportQc",    "actionSaveScreenshot", "actionExportKinematics",
                             "actionExportVideo", "actionExportPlots",    "actionResetView"};
  auto enabled = [&] {
    QStringList on;
    for (const QString& name : names) {
      QAction* action = window_->findChild<QAction*>(name);
      EXPECT_NE(action, nullptr) << name.toStdString();
      if (action && action->isEnabled()) on << name;
    }
    return on.join(", ").toStdString();  // readable when it fails
  };
  const std::string all = names.join(", ").toStdString();
  EXPECT_EQ(enabled(), "");
  EXPECT_FALSE(window_->openFile("/no/such/track.csv"));
  EXPECT_EQ(enabled(), "");
  ASSERT_TRUE(window_->openFile(kSample));
  EXPECT_EQ(enabled(), all);
  EXPECT_FALSE(window_->openFile("/no/such/track.csv"));
  EXPECT_EQ(enabled(), all);  // the sample is still loaded
}

TEST_F(MainWindowTest, TheSealFileOffersThreeIndividuals) {
  ASSERT_TRUE(window_->openFile(kSeals, "EB2011_3001"));
  EXPECT_EQ(window_->individuals(), (QStringList{"EB2011_3000", "EB2011_3001", "EB2011_3002"}));
  EXPECT_EQ(window_->table()->individual, "EB2011_3001");
  ASSERT_TRUE(window_->selectIndividual(2));
  EXPECT_EQ(window_->table()->individual, "EB2011_3002");
  EXPECT_EQ(window_->table()->size(), 10265u);
  EXPECT_EQ(static_cast<std::size_t>(window_->qcModel()->rowCount()),
            flaggedFixes(*window_->table()));
  EXPECT_FALSE(window_->selectIndividual(3));
  EXPECT_FALSE(window_->openFile(kSeals, "EB2011_9999"));
  EXPECT_TRUE(window_->lastError().contains("EB2011_3000")) << window_->lastError().toStdString();
  EXPECT_EQ(window_->table()->individual, "EB2011_3002");
}

TEST_F(MainWindowTest, ExportedQcCsvIsWhatTheCommandLineWrites) {
  ASSERT_TRUE(window_->openFile(kSeals, "EB2011_3002"));
  const QString gui = outputPath("seal3002_gui_qc.csv");
  const QString cli = outputPath("seal3002_cli_qc.csv");
  QFile::remove(gui);
  QFile::remove(cli);
  ASSERT_TRUE(window_->exportQcCsv(gui)) << window_->lastError().toStdString();
  const int status =
      QProcess::execute(SHARKSIM_CLI, {"qc", kSeals, "--individual", "EB2011_3002", "--out", cli});
  ASSERT_EQ(status, 0);
  const QByteArray expected = readAll(cli);
  EXPECT_GT(expected.size(), 100000);
  EXPECT_TRUE(readAll(gui) == expected) << "GUI export differs from sharksim-cli qc";
  // The input is never overwritten.
  EXPECT_FALSE(window_->exportQcCsv(kSeals));
}

TEST_F(MainWindowTest, SelectingAFixJumpsTheAnimationThere) {
  ASSERT_TRUE(window_->openFile(kSample));
  auto* view = window_->findChild<QTableView*>("qcTableView");
  ASSERT_NE(view, nullptr);
  const int row = 5;
  view->selectionModel()->select(window_->qcSortModel()->index(row, 0),
                                 QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  const std::size_t fix = window_->qcModel()->fixIndex(
      window_->qcSortModel()->mapToSource(window_->qcSortModel()->index(row, 0)).row());
  EXPECT_NEAR(window_->playbackBar()->clock().time_s(), window_->table()->t_s(fix), 1e-9);
  EXPECT_NEAR(window_->scene()->frame().t_s, window_->table()->t_s(fix), 1e-9);
}

// The smoke test: a real file, play, seek by clicking a plot, select a QC row, toggle a
// fix, export a screenshot and look at it.
TEST_F(MainWindowTest, SmokeOpenPlaySeekSelectToggleExport) {
  ASSERT_TRUE(window_->openFile(kSample)) << window_->lastError().toStdString();
  PlaybackBar* bar = window_->playbackBar();
  bar->setRate(20.0);
  bar->togglePlay();
  // Played by the timer until the clock passes 5 s: a condition, not a wall-clock duration
  // compared with what the clock did (which a loaded machine broke).
  QElapsedTimer waited;
  waited.start();
  while (bar->clock().time_s() <= 5.0 && waited.elapsed() < 20000) QTest::qWait(10);
  bar->togglePlay();
  const double played_to = bar->clock().time_s();
  EXPECT_GT(played_to, 5.0);
  EXPECT_NEAR(window_->scene()->frame().t_s, played_to, 1e-9);
  // Steps of the simulated clock: a second each, or a hundredth of a long track (the sample's
  // 2,097 s: 20.97 s), and the scene follows each exactly.
  const double step_s = std::max(1.0, bar->clock().duration_s() / 100.0);
  for (int k = 1; k <= 3; ++k) {
    bar->stepForward();
    EXPECT_NEAR(bar->clock().time_s(), played_to + k * step_s, 1e-9);
    EXPECT_NEAR(window_->scene()->frame().t_s, played_to + k * step_s, 1e-9);
  }

  KinematicsPlots* plots = window_->plots();
  QWidget* viewport = plots->speedView()->viewport();
  const int x = plots->xAtTime(1200.0);
  QTest::mouseClick(viewport, Qt::LeftButton, Qt::NoModifier, QPoint(x, viewport->height() / 2));
  EXPECT_NEAR(bar->clock().time_s(), plots->timeAtX(x), 1e-6);
  EXPECT_NEAR(bar->clock().time_s(), 1200.0, 10.0);
  EXPECT_NEAR(plots->cursorTime(), bar->clock().time_s(), 1e-9);

  auto* view = window_->findChild<QTableView*>("qcTableView");
  view->selectionModel()->select(window_->qcSortModel()->index(2, 0),
                                 QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
  const std::size_t fix = window_->qcModel()->fixIndex(
      window_->qcSortModel()->mapToSource(window_->qcSortModel()->index(2, 0)).row());
  EXPECT_NEAR(bar->clock().time_s(), window_->table()->t_s(fix), 1e-9);

  // A speed outlier, excluded by QC: the user puts it back on the path.
  std::size_t outlier = window_->table()->size();
  for (std::size_t i = 0; i < window_->table()->size(); ++i) {
    if ((window_->table()->fixes[i].flags & kSpeed) && !window_->table()->used[i]) outlier = i;
  }
  ASSERT_LT(outlier, window_->table()->size());
  const std::size_t used_before = window_->table()->summary.used;
  const int model_row = window_->qcModel()->rowOfFix(outlier);
  ASSERT_GE(model_row, 0);
  const QModelIndex used_cell = window_->qcModel()->index(model_row, QcTableModel::kUsedColumn);
  EXPECT_TRUE(window_->qcModel()->flags(used_cell) & Qt::ItemIsUserCheckable);
  ASSERT_TRUE(window_->qcModel()->setData(used_cell, Qt::Checked, Qt::CheckStateRole));
  EXPECT_EQ(window_->table()->summary.used, used_before + 1);
  EXPECT_TRUE(window_->table()->used[outlier]);
  EXPECT_EQ(window_->qcModel()->data(used_cell, Qt::CheckStateRole).toInt(), Qt::Checked);
  EXPECT_EQ(window_->qcModel()
                ->data(window_->qcModel()->index(model_row, QcTableModel::kSeverityColumn))
                .toString(),
            "check");
  EXPECT_FALSE(window_->scene()->empty());

  const QString path = outputPath("smoke_screenshot.png");
  ASSERT_TRUE(window_->saveScreenshot(path, QSize(640, 360))) << window_->lastError().toStdString();
  const QImage image = QImage(path).convertToFormat(QImage::Format_RGB32);
  ASSERT_EQ(image.size(), QSize(640, 360));
  int passed_red = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int xx = 0; xx < image.width(); ++xx) {
      const QRgb p = image.pixel(xx, y);
      passed_red += qRed(p) > 190 && qGreen(p) < 60 && qBlue(p) < 60;
    }
  }
  EXPECT_GT(passed_red, 30) << "the path already swum (red) is missing from " << path.toStdString();
}

TEST_F(MainWindowTest, OpenedFilesGoToTheFrontOfTheRecentList) {
  ASSERT_TRUE(window_->openFile(kSample));
  ASSERT_TRUE(window_->openFile(kSeals));
  const QStringList recent = QSettings().value("recentFiles").toStringList();
  ASSERT_GE(recent.size(), 2);
  EXPECT_EQ(recent[0], QFileInfo(kSeals).absoluteFilePath());
  EXPECT_EQ(recent[1], QFileInfo(kSample).absoluteFilePath());
}
}  // namespace
}  // namespace sharksim::app
