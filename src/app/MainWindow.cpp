#include "MainWindow.h"

#include <QActionGroup>
#include <QCloseEvent>
#include <QComboBox>
#include <QCoreApplication>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMessageBox>
#include <QSortFilterProxyModel>
#include <QTimer>
#include <algorithm>
#include <iterator>

#include "KinematicsPlots.h"
#include "PlaybackBar.h"
#include "PlaybackView.h"
#include "QcTableFit.h"
#include "QcTableModel.h"
#include "RecentFiles.h"
#include "TrackSession.h"
#include "core/sim/KinematicsSeries.h"
#include "core/track/QcFlags.h"
#include "core/track/QcWarnings.h"
#include "render/PlaybackScene.h"
#include "render/ViewDefaults.h"
#include "ui_MainWindow.h"

// Q_INIT_RESOURCE must be called from the global namespace: the resources live in a static
// library, which the linker would otherwise drop.
static void initResources() {
  Q_INIT_RESOURCE(resources);
}

namespace sharksim::app {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      ui_(std::make_unique<Ui::MainWindow>()),
      recent_(std::make_unique<RecentFiles>()),
      settings_(AppSettings::load()) {
  initResources();
  ui_->setupUi(this);
  QIcon icon(":/icons/sharksim.png");
  icon.addFile(":/icons/sharksim-64.png");
  setWindowIcon(icon);

  scene_ = &ui_->trackView->scene();

  playback_ = new PlaybackBar(this);
  ui_->centralLayout->addWidget(playback_);
  ui_->centralLayout->setStretch(0, 1);

  model_ = new QcTableModel(this);
  sorted_ = new QSortFilterProxyModel(this);
  sorted_->setSourceModel(model_);
  sorted_->setSortRole(QcTableModel::kSortRole);
  ui_->qcTableView->setModel(sorted_);
  ui_->qcTableView->setSortingEnabled(true);
  ui_->qcTableView->sortByColumn(QcTableModel::kRowColumn, Qt::AscendingOrder);
  ui_->qcTableView->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  new QcTableFit(ui_->qcTableView);  // owned by the view
  ui_->qcDock->setMinimumWidth(300);

  plots_ = ui_->plots;
  resizeDocks({ui_->plotsDock}, {300}, Qt::Vertical);

  ui_->mainToolBar->addWidget(new QLabel(tr(" Individual: "), this));
  individual_picker_ = new QComboBox(this);
  individual_picker_->setObjectName("individualPicker");
  individual_picker_->setMinimumContentsLength(14);
  individual_picker_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  individual_picker_->setToolTip(tr("Animal to show, for files with several individuals"));
  individual_picker_->setEnabled(false);
  ui_->mainToolBar->addWidget(individual_picker_);

  ui_->trackView->showMessage(tr("Open a track file: File > Open, or drop it here."));
  buildMenus();
  updateActions();
  connectActions();
  connectExports();
  connectTrackView();
  rebuildRecentMenu();
  statusBar()->showMessage(tr("Open a track file (File > Open, or drop it on the window)."));
}

MainWindow::~MainWindow() {
  // The members go before the QWidget base, which hides the table view while it dies, and the
  // view then asks the model for its rows: the model must not point into the session any more.
  model_->setTable(nullptr);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  settings_.save();
  QMainWindow::closeEvent(event);
}

void MainWindow::showSession(bool series_ready) {
  individual_picker_->clear();
  for (const std::string& id : session_->individualIds()) {
    individual_picker_->addItem(id.empty() ? tr("(no id)") : QString::fromStdString(id));
  }
  individual_picker_->setCurrentIndex(static_cast<int>(session_->individual));
  individual_picker_->setEnabled(session_->file->individuals.size() > 1);
  // A track opens in the view its scale calls for (docs/app.md): the chase camera when fixes
  // are a body length or two apart, the map when they are far apart. The user's choice holds
  // until the next file or animal.
  setCameraMode(render::chooseViewDefaults(session_->table, session_->model.body_length_m).mode);
  showTable(series_ready);
}

void MainWindow::showTable(bool series_ready) {
  model_->setTable(&session_->table);
  ui_->qcTableView->setColumnHidden(QcTableModel::kStationColumn, !session_->table.hasStations());
  QString counts = flagCountsText(session_->table);
  // A preset that flags an implausible share of the track says so where the counts are.
  for (const QcWarning& w : qcWarnings(session_->table))
    counts += "\n" + tr("Warning: %1").arg(QString::fromStdString(w.message));
  ui_->flagCountsLabel->setWordWrap(true);
  ui_->flagCountsLabel->setText(counts);
  ui_->flagCountsLabel->setToolTip(flagCountsToolTip(session_->table));
  setWindowTitle(QString::fromStdString(session_->title()) + " - SharkSim");
  ui_->trackView->clearMessage();
  updateActions();
  // The model takes 20-25 ms for ten million fixes and the scene 45-85: not back to back.
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  if (!session_->sim) {
    playback_->clearTrack();
    ui_->trackView->showMessage(tr("No fix is used: tick some in the QC table."));
    render();
    return;
  }
  scene_->build(*session_->sim, session_->table, renderer(), playbackOptions(),
                std::move(prepared_scene_));
  playback_->setTrack(session_->sim->startTime_s(), session_->sim->endTime_s(),
                      session_->table.time_kind, session_->table.summary.start_time_s);
  // The rate the user last picked, or fit for a track that would play for hours at it (a
  // 290-day seal at x1); an automatic fit is not remembered (docs/app.md).
  const double duration_s = session_->sim->endTime_s() - session_->sim->startTime_s();
  {
    // The frame drawn below shows the rate: a redraw for its change now would draw the new
    // scene twice (a new scene's first frame uploads all its buffers).
    const QSignalBlocker quiet(playback_);
    if (settings_.playback_fit || PlaybackClock::opensAtFit(duration_s, settings_.playback_rate))
      playback_->setFit();
    else
      playback_->setRate(settings_.playback_rate);
  }
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  if (series_ready) {
    series_ready = false;  // computed by the loading thread
  } else {
    plotSeries(computeKinematicsSeries(*session_->sim, session_->table));
  }
  showTime(session_->sim->startTime_s(), 0.0);
}

void MainWindow::plotSeries(KinematicsSeries series) {
  const QcTable& table = session_->table;
  plots_->setTitle(QString::fromStdString(session_->title()));
  plots_->setSeries(std::move(series), table.options.vmax_m_s,
                    table.time_kind == TimeKind::UtcDateTime, table.summary.start_time_s);
}

render::PlaybackOptions MainWindow::playbackOptions() const {
  render::PlaybackOptions options;
  options.title = session_ ? session_->title() : std::string();
  options.colouring = settings_.pathColouring();
  options.camera = settings_.cameraMode();
  options.true_size = true_size_;
  if (session_) options.map = session_->map;
  return options;
}

void MainWindow::showTime(double t_s, double wall_dt_s) {
  if (!session_ || !session_->sim || scene_->empty()) return;
  scene_->setPlaybackRate(playback_->clock().rate());  // for the tail beat it draws
  scene_->setTime(t_s, wall_dt_s);
  plots_->setCursorTime(t_s);
  render();
}

void MainWindow::focusSelectedFix() {
  const QModelIndexList rows = ui_->qcTableView->selectionModel()->selectedRows();
  if (rows.isEmpty() || !model_->table() || scene_->empty()) {
    scene_->highlightFix(std::nullopt);
    render();
    return;
  }
  const std::size_t fix = model_->fixIndex(sorted_->mapToSource(rows.first()).row());
  scene_->highlightFix(fix);
  // The animation jumps to the fix's time: the camera, following the shark, goes with it.
  playback_->seek(session_->table.t_s(fix));
}

const QcTable* MainWindow::table() const {
  return session_ ? &session_->table : nullptr;
}

QStringList MainWindow::individuals() const {
  QStringList ids;
  if (session_) {
    for (const std::string& id : session_->individualIds()) ids << QString::fromStdString(id);
  }
  return ids;
}

void MainWindow::reportError(const QString& action, const QString& message) {
  last_error_ = message;
  emit errorOccurred(message);
  statusBar()->showMessage(action + ": " + message);
  if (dialogs_enabled_) QMessageBox::critical(this, action, message);
}

void MainWindow::render() {
  ui_->trackView->render();
}

}  // namespace sharksim::app
