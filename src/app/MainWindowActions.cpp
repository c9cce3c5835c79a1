// The main window's menus, shortcuts and exports: each action forwards to the session, the
// playback bar, the scene or Exports.h, and reports errors the way the CLI prints them.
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
#include "DialogInput.h"
#include "Exports.h"
#include "KinematicsPlots.h"
#include "KinematicsStepDialog.h"
#include "MainWindow.h"
#include "PlaybackBar.h"
#include "QcTableModel.h"
#include "RecentFiles.h"
#include "SettingsDialog.h"
#include "TrackSession.h"
#include "core/track/QcCsv.h"
#include "core/util/AtomicFile.h"
#include "render/PlaybackScene.h"
#include "ui_MainWindow.h"

namespace sharksim::app {
namespace {

const char* const kFileFilter =
    "Track files (*.csv *.txt *.tsv *.mat);;CSV files (*.csv *.txt *.tsv);;MATLAB files (*.mat);;"
    "All files (*)";

}  // namespace

void MainWindow::buildMenus() {
  // The menus, their actions and shortcuts are ui/MainWindow.ui's; here only what they mean.
  colouring_group_ = ui_->colouringGroup;
  const std::pair<QAction*, render::PathColouring> colourings[] = {
      {ui_->actionColourKnots, render::PathColouring::Knots},
      {ui_->actionColourTime, render::PathColouring::Time},
      {ui_->actionColourSpeed, render::PathColouring::Speed},
      {ui_->actionColourQc, render::PathColouring::Qc}};
  for (const auto& [a, colouring] : colourings) {
    a->setChecked(colouring == settings_.pathColouring());
    a->setData(QString::fromLatin1(render::pathColouringName(colouring)));
  }
  camera_group_ = ui_->cameraGroup;
  const std::pair<QAction*, render::CameraMode> cameras[] = {
      {ui_->actionCameraFollow, render::CameraMode::Follow},
      {ui_->actionCameraOrbit, render::CameraMode::Orbit},
      {ui_->actionCameraTop, render::CameraMode::Top},
      {ui_->actionCameraOverview, render::CameraMode::Overview},
      {ui_->actionCameraFree, render::CameraMode::Free}};
  for (const auto& [a, mode] : cameras) {
    a->setChecked(mode == settings_.cameraMode());
    a->setData(QString::fromLatin1(render::cameraModeName(mode)));
  }
  // Off by default: an animal shorter than 32 px is drawn enlarged, as a map symbol, and the
  // HUD says by how much.
  connect(ui_->actionTrueSize, &QAction::toggled, this, [this](bool on) {
    true_size_ = on;
    if (scene_->empty()) return;
    scene_->setTrueSize(on);
    render();
  });
  connect(ui_->actionPlayPause, &QAction::triggered, playback_, &PlaybackBar::togglePlay);
  connect(ui_->actionStepForward, &QAction::triggered, playback_, &PlaybackBar::stepForward);
  connect(ui_->actionStepBack, &QAction::triggered, playback_, &PlaybackBar::stepBack);
  connect(ui_->actionFaster, &QAction::triggered, playback_, &PlaybackBar::faster);
  connect(ui_->actionSlower, &QAction::triggered, playback_, &PlaybackBar::slower);

  QAction* kinematics = ui_->actionExportKinematics;
  QAction* video = ui_->actionExportVideo;
  QAction* plots = ui_->actionExportPlots;
  QAction* preferences = ui_->actionPreferences;
  path_actions_ = {kinematics, video, plots, ui_->actionSaveScreenshot, ui_->actionResetView};
  buildMapLayerMenu();
  connect(kinematics, &QAction::triggered, this, [this] {
    if (!session_ || !session_->sim) return;
    KinematicsStepDialog dialog(session_->sim->startTime_s(), session_->sim->endTime_s(),
                                session_->table.summary.median_interval_s,
                                app::defaultKinematicsStep_s(*session_), this);
    if (dialog.exec() != QDialog::Accepted || !dialog.step_s()) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export kinematics"),
                                                      baseName(session_->path) + "_kinematics.csv",
                                                      tr("CSV files (*.csv)"));
    if (!path.isEmpty() && exportKinematicsCsv(path, dialog.step_s()))
      statusBar()->showMessage(
          tr("Wrote %1 (%2 rows)").arg(path, QLocale().toString(qulonglong(dialog.rows()))));
  });
  connect(video, &QAction::triggered, this, [this] {
    if (!session_ || !session_->sim) return;
    bool ok = false;
    const QString size =
        QInputDialog::getText(this, tr("Export video"), tr("Size in pixels (width x height):"),
                              QLineEdit::Normal, "1280x720", &ok);
    if (!ok) return;
    const double span = session_->sim->endTime_s() - session_->sim->startTime_s();
    const double speed = QInputDialog::getDouble(
        this, tr("Export video"), tr("Playback speed (clock seconds per video second):"),
        std::max(1.0, span / 60.0), 0.01, 1e7, 2, &ok);
    if (!ok) return;
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Export video"), baseName(session_->path) + ".mp4",
                                     tr("MP4 video (*.mp4);;Ogg Theora video (*.ogv)"));
    if (path.isEmpty()) return;
    if (exportVideo(path, session_->sim->startTime_s(), session_->sim->endTime_s(), 30.0, speed,
                    parseSize(size)))
      statusBar()->showMessage(tr("Wrote %1").arg(path));
  });
  connect(plots, &QAction::triggered, this, [this] {
    if (!session_) return;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export plots"),
                                                      baseName(session_->path) + "_plots.svg",
                                                      tr("SVG drawing (*.svg);;PNG image (*.png)"));
    if (!path.isEmpty() && exportPlots(path)) statusBar()->showMessage(tr("Wrote %1").arg(path));
  });
  connect(preferences, &QAction::triggered, this, [this] {
    SettingsDialog dialog(settings_, this);
    if (dialog.exec() == QDialog::Accepted) applySettings(dialog.settings());
  });
}

void MainWindow::connectActions() {
  connect(ui_->actionOpen, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open track"), QString(), kFileFilter);
    if (!path.isEmpty()) openFile(path);
  });
  connect(ui_->actionQuit, &QAction::triggered, this, &QWidget::close);
  connect(ui_->actionResetView, &QAction::triggered, this,
          [this] { setCameraMode(render::CameraMode::Overview); });
  connect(ui_->actionAbout, &QAction::triggered, this,
          [this] { QMessageBox::about(this, tr("About SharkSim"), aboutHtml()); });
  connect(ui_->flaggedOnlyCheck, &QCheckBox::toggled, this, [this](bool only) {
    model_->setFlaggedOnly(only);
    scene_->highlightFix(std::nullopt);
    render();
  });
  connect(ui_->qcTableView->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          [this] { focusSelectedFix(); });
  connect(model_, &QcTableModel::useToggled, this,
          [this](std::size_t fix, bool used) { setFixUsed(fix, used); });
  connect(individual_picker_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { selectIndividual(index); });
  connect(playback_, &PlaybackBar::timeChanged, this, &MainWindow::showTime);
  connect(playback_, &PlaybackBar::rateChosen, this, [this](double rate, bool fit) {
    settings_.playback_rate = rate;
    settings_.playback_fit = fit;
  });
  // The tail beat and its read-out depend on the rate: redraw a paused view.
  connect(playback_, &PlaybackBar::rateChanged, this, [this] {
    if (!playback_->clock().playing()) showTime(playback_->clock().time_s(), 0.0);
  });
  connect(plots_, &KinematicsPlots::seekRequested, playback_, &PlaybackBar::seek);
  connect(colouring_group_, &QActionGroup::triggered, this, [this](QAction* a) {
    settings_.colouring = a->data().toString();
    if (!scene_->empty()) {
      scene_->setColouring(settings_.pathColouring());
      render();
    }
  });
  connect(camera_group_, &QActionGroup::triggered, this, [this](QAction* a) {
    setCameraMode(render::cameraModeFromName(a->data().toString().toStdString()));
  });
}

void MainWindow::updateActions() {
  // Nothing to export before a track is loaded (nor after a failed load with none); the QC
  // table exists once a file is read, the path, plots and pictures only while a fix is used.
  ui_->actionExportQc->setEnabled(session_ != nullptr);
  const bool path = session_ && session_->sim;
  for (QAction* action : path_actions_) action->setEnabled(path);
  const bool map = path && session_->table.coordinates == CoordinateKind::Geographic;
  for (QAction* action : map_actions_) action->setEnabled(map);
}

void MainWindow::setCameraMode(render::CameraMode mode) {
  settings_.camera = QString::fromLatin1(render::cameraModeName(mode));
  for (QAction* a : camera_group_->actions()) a->setChecked(a->data() == settings_.camera);
  if (scene_->empty()) return;
  scene_->setCameraMode(mode);
  // A blend to the new mode needs frames even while paused.
  for (int k = 1; k <= 12; ++k) {
    QTimer::singleShot(k * 50, this, [this] {
      if (!playback_->clock().playing()) showTime(playback_->clock().time_s(), 0.05);
    });
  }
}

void MainWindow::applySettings(const AppSettings& settings) {
  const bool reanalyse =
      settings.preset != settings_.preset || settings.vmax_m_s != settings_.vmax_m_s ||
      settings.speed_filter != settings_.speed_filter ||
      settings.body_length_m != settings_.body_length_m ||
      settings.harmonics != settings_.harmonics || settings.spline != settings_.spline;
  settings_ = settings;
  settings_.save();
  if (reanalyse && session_) {
    const QString path = QString::fromStdString(session_->path);
    const QString id = QString::fromStdString(session_->table.individual);
    openFile(path, id);
  }
}

void MainWindow::rebuildRecentMenu() {
  ui_->menuRecent->clear();
  const QStringList files = recent_->list();
  for (const QString& file : files) {
    QAction* action = ui_->menuRecent->addAction(QFileInfo(file).fileName());
    action->setToolTip(file);
    action->setStatusTip(file);
    connect(action, &QAction::triggered, this, [this, file] { openFile(file); });
  }
  if (!files.isEmpty()) {
    ui_->menuRecent->addSeparator();
    connect(ui_->menuRecent->addAction(tr("Clear list")), &QAction::triggered, this, [this] {
      recent_->clear();
      rebuildRecentMenu();
    });
  }
  ui_->menuRecent->setEnabled(!files.isEmpty());
}

}  // namespace sharksim::app
