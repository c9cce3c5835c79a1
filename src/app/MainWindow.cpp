#include "MainWindow.h"

#include <QVTKOpenGLNativeWidget.h>
#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QHelpEvent>
#include <QInputDialog>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMessageBox>
#include <QMimeData>
#include <QTimer>
#include <QToolTip>
#include <exception>

#include "AboutText.h"
#include "QcTableModel.h"
#include "RecentFiles.h"
#include "TrackSession.h"
#include "core/track/QcCsv.h"
#include "core/util/AtomicFile.h"
#include "render/Screenshot.h"
#include "render/TrackScene.h"
#include "ui_MainWindow.h"

// Q_INIT_RESOURCE must be called from the global namespace: the resources live in a static
// library, which the linker would otherwise drop.
static void initResources() {
  Q_INIT_RESOURCE(resources);
}

namespace sharksim::app {
namespace {

const char* const kFileFilter =
    "Track files (*.csv *.txt *.tsv *.mat);;CSV files (*.csv *.txt *.tsv);;MATLAB files (*.mat);;"
    "All files (*)";

}  // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent),
      ui_(std::make_unique<Ui::MainWindow>()),
      scene_(std::make_unique<render::TrackScene>()),
      recent_(std::make_unique<RecentFiles>()) {
  initResources();
  ui_->setupUi(this);
  QIcon icon(":/icons/sharksim.png");
  icon.addFile(":/icons/sharksim-64.png");
  setWindowIcon(icon);

  vtkNew<vtkGenericOpenGLRenderWindow> window;
  ui_->trackView->setRenderWindow(window);
  render_window_ = window;
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  renderer_ = renderer;
  vtkNew<vtkInteractorStyleTrackballCamera> style;
  ui_->trackView->interactor()->SetInteractorStyle(style);
  ui_->trackView->installEventFilter(this);  // tool tips over the legend

  model_ = new QcTableModel(this);
  ui_->qcTableView->setModel(model_);
  ui_->qcTableView->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
  ui_->qcTableView->horizontalHeader()->setStretchLastSection(false);
  ui_->qcTableView->verticalHeader()->setDefaultSectionSize(fontMetrics().height() + 6);
  ui_->qcDock->setMinimumWidth(360);
  resizeDocks({ui_->qcDock}, {560}, Qt::Horizontal);

  ui_->mainToolBar->addWidget(new QLabel(tr(" Individual: "), this));
  individual_picker_ = new QComboBox(this);
  individual_picker_->setMinimumContentsLength(14);
  individual_picker_->setSizeAdjustPolicy(QComboBox::AdjustToContents);
  individual_picker_->setToolTip(tr("Animal to show, for files with several individuals"));
  individual_picker_->setEnabled(false);
  ui_->mainToolBar->addWidget(individual_picker_);

  scene_->showMessage(renderer_,
                      tr("Open a track file: File > Open, or drop it here.").toStdString());
  connectActions();
  rebuildRecentMenu();
  statusBar()->showMessage(tr("Open a track file (File > Open, or drop it on the window)."));
}

MainWindow::~MainWindow() {
  // The members go before the QWidget base, which hides the table view while it dies, and the
  // view then asks the model for its rows: the model must not point into the session any more.
  model_->setTable(nullptr);
}

void MainWindow::connectActions() {
  connect(ui_->actionOpen, &QAction::triggered, this, [this] {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open track"), QString(), kFileFilter);
    if (!path.isEmpty()) openFile(path);
  });
  connect(ui_->actionExportQc, &QAction::triggered, this, [this] {
    const QString suggestion =
        QFileInfo(QString::fromStdString(session_->path)).completeBaseName() + "_qc.csv";
    const QString path = QFileDialog::getSaveFileName(this, tr("Export QC flags"), suggestion,
                                                      tr("CSV files (*.csv)"));
    if (!path.isEmpty() && exportQcCsv(path)) statusBar()->showMessage(tr("Wrote %1").arg(path));
  });
  connect(ui_->actionSaveScreenshot, &QAction::triggered, this, [this] {
    const QSize view = ui_->trackView->size() * ui_->trackView->devicePixelRatioF();
    bool ok = false;
    const QString text = QInputDialog::getText(
        this, tr("Save screenshot"), tr("Size in pixels (width x height):"), QLineEdit::Normal,
        QString("%1x%2").arg(view.width()).arg(view.height()), &ok);
    if (!ok) return;
    const QStringList parts = text.toLower().split('x');
    const int width = parts.size() == 2 ? parts[0].trimmed().toInt() : 0;
    const int height = parts.size() == 2 ? parts[1].trimmed().toInt() : 0;
    if (width <= 0 || height <= 0) {
      reportError(tr("Save screenshot"), tr("'%1' is not a size like 1920x1080.").arg(text));
      return;
    }
    const QString path = QFileDialog::getSaveFileName(this, tr("Save screenshot"), "sharksim.png",
                                                      tr("PNG images (*.png)"));
    if (!path.isEmpty() && saveScreenshot(path, QSize(width, height))) {
      statusBar()->showMessage(tr("Wrote %1").arg(path));
    }
  });
  connect(ui_->actionQuit, &QAction::triggered, this, &QWidget::close);
  connect(ui_->actionResetView, &QAction::triggered, this, [this] {
    scene_->resetCamera();
    camera_fitted_ = true;
    render();
  });
  connect(ui_->actionAbout, &QAction::triggered, this,
          [this] { QMessageBox::about(this, tr("About SharkSim"), aboutHtml()); });
  connect(ui_->flaggedOnlyCheck, &QCheckBox::toggled, this, [this](bool only) {
    model_->setFlaggedOnly(only);
    scene_->highlightFix(std::nullopt);
    render();
  });
  connect(ui_->qcTableView->selectionModel(), &QItemSelectionModel::selectionChanged, this,
          [this] { focusSelectedFix(); });
  connect(individual_picker_, qOverload<int>(&QComboBox::activated), this,
          [this](int index) { selectIndividual(index); });
}

bool MainWindow::openFile(const QString& path, const QString& individual) {
  std::unique_ptr<TrackSession> fresh;
  try {
    fresh = TrackSession::open(path.toStdString(), individual.toStdString());
  } catch (const std::exception& e) {
    // ReadError's message names the file, line and column, exactly as sharksim-cli prints it.
    reportError(tr("Open track"), QString::fromStdString(e.what()));
    return false;
  }
  // Nothing visible changed until here: the old track stays whole if anything above failed.
  model_->setTable(&fresh->table);
  session_ = std::move(fresh);
  showSession();
  recent_->add(path);
  rebuildRecentMenu();
  statusBar()->showMessage(tr("Opened %1: %2 fixes, %3 individual(s)")
                               .arg(path)
                               .arg(session_->file.rows_read)
                               .arg(session_->file.individuals.size()));
  emit trackLoaded(path);
  return true;
}

bool MainWindow::selectIndividual(int index) {
  if (!session_ || index < 0 || index >= static_cast<int>(session_->file.individuals.size())) {
    return false;
  }
  if (static_cast<std::size_t>(index) == session_->individual) return true;
  QcTable table;
  try {
    table = session_->analyse(static_cast<std::size_t>(index));
  } catch (const std::exception& e) {
    reportError(tr("Select individual"), QString::fromStdString(e.what()));
    individual_picker_->setCurrentIndex(static_cast<int>(session_->individual));
    return false;
  }
  model_->setTable(nullptr);  // the model must not look at the table while it is replaced
  session_->table = std::move(table);
  session_->individual = static_cast<std::size_t>(index);
  individual_picker_->setCurrentIndex(index);
  showTable();
  return true;
}

void MainWindow::showSession() {
  individual_picker_->clear();
  for (const std::string& id : session_->individualIds()) {
    individual_picker_->addItem(id.empty() ? tr("(no id)") : QString::fromStdString(id));
  }
  individual_picker_->setCurrentIndex(static_cast<int>(session_->individual));
  individual_picker_->setEnabled(session_->file.individuals.size() > 1);
  ui_->actionExportQc->setEnabled(true);
  ui_->actionSaveScreenshot->setEnabled(true);
  ui_->actionResetView->setEnabled(true);
  showTable();
}

void MainWindow::showTable() {
  model_->setTable(&session_->table);
  ui_->flagCountsLabel->setText(flagCountsText(session_->table));
  ui_->flagCountsLabel->setToolTip(flagCountsToolTip(session_->table));
  setWindowTitle(QString::fromStdString(session_->title()) + " - SharkSim");
  scene_->build(session_->table, renderer_, session_->title());
  camera_fitted_ = true;
  render();
}

void MainWindow::focusSelectedFix() {
  const QModelIndexList rows = ui_->qcTableView->selectionModel()->selectedRows();
  if (rows.isEmpty() || !model_->table()) {
    scene_->highlightFix(std::nullopt);
  } else {
    const std::size_t fix = model_->fixIndex(rows.first().row());
    camera_fitted_ = !scene_->focusOnFix(fix) && camera_fitted_;
    scene_->highlightFix(fix);
  }
  render();
}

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

bool MainWindow::saveScreenshot(const QString& path, QSize size) {
  if (!session_) return false;
  if (size.isEmpty()) size = ui_->trackView->size() * ui_->trackView->devicePixelRatioF();
  try {
    render::renderTableToPng(session_->table, session_->title(), size.width(), size.height(),
                             path.toStdString());
  } catch (const std::exception& e) {
    reportError(tr("Save screenshot"), QString::fromStdString(e.what()));
    return false;
  }
  render();  // the offscreen window took the GL context; draw the view again
  return true;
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

QVTKOpenGLNativeWidget* MainWindow::trackView() const {
  return ui_->trackView;
}
vtkRenderer* MainWindow::renderer() const {
  return renderer_;
}

void MainWindow::reportError(const QString& action, const QString& message) {
  last_error_ = message;
  emit errorOccurred(message);
  statusBar()->showMessage(action + ": " + message);
  if (dialogs_enabled_) QMessageBox::critical(this, action, message);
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

void MainWindow::render() {
  render_window_->Render();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (!urls.isEmpty() && urls.first().isLocalFile()) event->acceptProposedAction();
}

void MainWindow::dropEvent(QDropEvent* event) {
  const QList<QUrl> urls = event->mimeData()->urls();
  if (urls.isEmpty() || !urls.first().isLocalFile()) return;
  event->acceptProposedAction();
  openFile(urls.first().toLocalFile());
}

bool MainWindow::eventFilter(QObject* watched, QEvent* event) {
  if (watched != ui_->trackView) return QMainWindow::eventFilter(watched, event);
  switch (event->type()) {
    case QEvent::MouseButtonPress:
    case QEvent::Wheel:
    case QEvent::KeyPress:
      camera_fitted_ = false;  // the user moves the camera from here on: leave it alone
      break;
    case QEvent::Resize:
      // Until the user moves the camera, keep the track fitted to the view (the dock settles
      // its width after the first fit). Deferred: the render window learns its new size later.
      if (camera_fitted_ && !scene_->empty()) {
        QTimer::singleShot(0, this, [this] {
          if (!camera_fitted_) return;
          scene_->resetCamera();
          render();
        });
      }
      break;
    default:
      break;
  }
  if (event->type() == QEvent::ToolTip) {
    auto* help = static_cast<QHelpEvent*>(event);
    // VTK counts pixels from the bottom-left corner, in device pixels.
    const double ratio = ui_->trackView->devicePixelRatioF();
    const int x = static_cast<int>(help->pos().x() * ratio);
    const int y = static_cast<int>((ui_->trackView->height() - help->pos().y()) * ratio);
    if (const auto family = scene_->legendFamilyAt(x, y)) {
      QToolTip::showText(help->globalPos(), flagDescriptions(render::flagFamilyStyle(*family).bits),
                         ui_->trackView);
    } else {
      QToolTip::hideText();
    }
    return true;
  }
  return QMainWindow::eventFilter(watched, event);
}

}  // namespace sharksim::app
