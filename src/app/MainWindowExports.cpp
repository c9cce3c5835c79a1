// The main window's exports: each writes the same file as the matching sharksim-cli command,
// through Exports.h, and reports failures with the core's messages.
#include <QActionGroup>
#include <QApplication>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QLocale>
#include <QMessageBox>
#include <QProgressDialog>
#include <QSortFilterProxyModel>
#include <QTimer>

#include "AboutText.h"
#include "BackgroundTask.h"
#include "DialogInput.h"
#include "Exports.h"
#include "KinematicsPlots.h"
#include "MainWindow.h"
#include "PlaybackBar.h"
#include "PlaybackView.h"
#include "QcTableModel.h"
#include "RecentFiles.h"
#include "SettingsDialog.h"
#include "TrackSession.h"
#include "core/sim/KinematicsTimes.h"
#include "core/track/QcCsv.h"
#include "core/util/AtomicFile.h"
#include "render/PlaybackScene.h"
#include "ui_MainWindow.h"

namespace sharksim::app {
namespace {}  // namespace

bool MainWindow::exportQcCsv(const QString& path) {
  if (!session_) return false;
  try {
    AtomicFile output(path.toStdString(), session_->path);
    writeQcCsvHeader(output.stream());
    writeQcCsvRows(output.stream(), session_->table);
    output.commit();
  } catch (const std::exception& e) {
    reportError(tr("Export QC flags"), QString::fromStdString(e.what()));
    return false;
  }
  return true;
}

bool MainWindow::exportKinematicsCsv(const QString& path, std::optional<double> dt_s) {
  if (!session_ || loading_) return false;
  if (!session_->sim) {
    reportError(tr("Export kinematics"), tr("no fix is used: there is no path to sample"));
    return false;
  }
  const double step_s = dt_s.value_or(app::defaultKinematicsStep_s(*session_));
  const std::size_t rows =
      regularRowCount(session_->sim->startTime_s(), session_->sim->endTime_s(), step_s);
  if (rows == 0 || rows > kMaxKinematicsRows) {
    // In the window's words: the core's message names the command line's --dt.
    reportError(tr("Export kinematics"),
                tr("a time step of %1 s gives %2 rows; choose a step with at most 50 million")
                    .arg(QString::number(step_s, 'g', 12))
                    .arg(QLocale().toString(static_cast<qulonglong>(rows))));
    return false;
  }
  struct Outcome {
    bool written = false;
    QString error;
  };
  // The worker reads the session where it is; nothing may replace it until the worker is done,
  // which runCancellable waits for even after a Cancel.
  loading_ = true;
  const TrackSession* session = session_.get();
  const std::string file = path.toStdString();
  const std::shared_ptr<Outcome> outcome = runCancellable<Outcome>(
      this, tr("Export kinematics"),
      tr("Writing %1 rows to %2 ...")
          .arg(QLocale().toString(static_cast<qulonglong>(rows)), QFileInfo(path).fileName()),
      [session, step_s, file](TaskProgress& progress) {
        auto outcome = std::make_shared<Outcome>();
        try {
          outcome->written = app::exportKinematicsCsv(
              *session, step_s, file, [&progress](std::size_t done, std::size_t total) {
                return progress.report(done, total);
              });
        } catch (const std::exception& e) {
          outcome->error = QString::fromStdString(e.what());
        }
        return outcome;
      });
  loading_ = false;
  if (!outcome->error.isEmpty()) {
    reportError(tr("Export kinematics"), outcome->error);
    return false;
  }
  if (!outcome->written) statusBar()->showMessage(tr("Export cancelled; nothing was written"));
  return outcome->written;
}

bool MainWindow::saveScreenshot(const QString& path, QSize size) {
  if (!session_) return false;
  if (size.isEmpty()) size = ui_->trackView->pixelSize();
  ExportView view{playback_->clock().time_s(),
                  settings_.pathColouring(),
                  settings_.cameraMode(),
                  session_->title(),
                  size.width(),
                  size.height()};
  try {
    exportScreenshot(*session_, view, path.toStdString());
  } catch (const std::exception& e) {
    reportError(tr("Save screenshot"), QString::fromStdString(e.what()));
    return false;
  }
  showTime(playback_->clock().time_s(), 0.0);  // the offscreen frame posed the shared shark
  return true;
}

bool MainWindow::exportVideo(const QString& path, double from_s, double to_s, double fps,
                             double speed, QSize size) {
  if (!session_) return false;
  if (size.isEmpty()) {
    reportError(tr("Export video"), tr("the size must look like 1280x720"));
    return false;
  }
  ExportView view{from_s,
                  settings_.pathColouring(),
                  settings_.cameraMode(),
                  session_->title(),
                  size.width(),
                  size.height()};
  const VideoRange range{from_s, to_s, fps, speed};
  QProgressDialog progress(tr("Writing %1 ...").arg(QFileInfo(path).fileName()), tr("Cancel"), 0,
                           static_cast<int>(videoFrameCount(range)), this);
  progress.setWindowModality(Qt::WindowModal);
  progress.setMinimumDuration(300);
  bool done = false;
  try {
    done = app::exportVideo(*session_, view, range, path.toStdString(),
                            [&progress](std::size_t k, std::size_t) {
                              progress.setValue(static_cast<int>(k));
                              QApplication::processEvents();
                              return !progress.wasCanceled();
                            });
  } catch (const std::exception& e) {
    reportError(tr("Export video"), QString::fromStdString(e.what()));
    return false;
  }
  showTime(playback_->clock().time_s(), 0.0);
  if (!done) statusBar()->showMessage(tr("Video cancelled; nothing was written"));
  return done;
}

bool MainWindow::exportPlots(const QString& path) {
  QString error;
  const bool ok = path.endsWith(".svg", Qt::CaseInsensitive)
                      ? plots_->exportSvg(path, &error)
                      : plots_->exportPng(path, QSize(1600, 700), &error);
  if (!ok) reportError(tr("Export plots"), error);
  return ok;
}

void MainWindow::connectExports() {
  connect(ui_->actionExportQc, &QAction::triggered, this, [this] {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export QC flags"), baseName(session_->path) + "_qc.csv", tr("CSV files (*.csv)"));
    if (!path.isEmpty() && exportQcCsv(path)) statusBar()->showMessage(tr("Wrote %1").arg(path));
  });
  connect(ui_->actionSaveScreenshot, &QAction::triggered, this, [this] {
    const QSize view = ui_->trackView->pixelSize();
    bool ok = false;
    const QString text = QInputDialog::getText(
        this, tr("Save screenshot"), tr("Size in pixels (width x height):"), QLineEdit::Normal,
        QString("%1x%2").arg(view.width()).arg(view.height()), &ok);
    if (!ok) return;
    const QSize size = parseSize(text);
    if (size.isEmpty()) {
      reportError(tr("Save screenshot"), tr("'%1' is not a size like 1920x1080.").arg(text));
      return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "sharksim.png",
                                                      tr("PNG images (*.png)"));
    if (!path.isEmpty() && saveScreenshot(path, size))
      statusBar()->showMessage(tr("Wrote %1").arg(path));
  });
}

}  // namespace sharksim::app
