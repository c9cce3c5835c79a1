// The window's three ways to a new track state: open a file, switch individual, put a fix on or
// off the path. Each runs its work on a worker behind a progress dialog (SessionUpdate.h), and
// the window swaps the result in only when it is whole: a failure or a cancel leaves the track
// as it was.
#include <QComboBox>
#include <QCoreApplication>
#include <QFileInfo>
#include <QStatusBar>
#include <exception>
#include <future>

#include "BackgroundTask.h"
#include "MainWindow.h"
#include "PlaybackBar.h"
#include "QcTableModel.h"
#include "RecentFiles.h"
#include "SessionUpdate.h"
#include "TrackSession.h"
#include "core/track/QcWarnings.h"

namespace sharksim::app {
namespace {

// What the loading thread hands back: a whole session, or the reason there is none.
struct LoadResult {
  std::unique_ptr<TrackSession> session;
  SessionViews views;
  QString error;
};

// A switch of individual: the update, or the reason there is none.
struct SwitchResult {
  SessionUpdate update;
  QString error;
};

}  // namespace

bool MainWindow::openFile(const QString& path, const QString& individual) {
  if (loading_) return false;
  loading_ = true;
  const AnalysisOptions analysis = settings_.analysis();
  const SimulationOptions model = settings_.simulation();
  const std::string file = path.toStdString(), id = individual.toStdString();
  // Only copies cross to the worker: if the user cancels, the window forgets the load and the
  // worker finishes on its own.
  const render::PlaybackOptions scene_options = playbackOptions();
  std::vector<std::string> layers;
  for (const QString& layer : AppSettings::mapLayersFor(path))
    layers.push_back(layer.toStdString());
  std::shared_ptr<LoadResult> result = runWithProgress<LoadResult>(
      this, tr("Open track"), tr("Reading %1 ...").arg(QFileInfo(path).fileName()),
      [file, id, analysis, model, scene_options, layers] {
        auto result = std::make_shared<LoadResult>();
        try {
          result->session = TrackSession::open(file, id, analysis, model);
          // The land under a lon/lat track and the layers added to it before.
          result->session->layer_files = layers;
          result->session->rebuildMap();
          render::PlaybackOptions options = scene_options;
          options.map = result->session->map;
          result->views = prepareViews(result->session->sim.get(), result->session->table, options);
        } catch (const std::exception& e) {
          result->error = QString::fromStdString(e.what());
        }
        return result;
      });
  loading_ = false;
  if (!result) {
    statusBar()->showMessage(tr("Opening %1 cancelled").arg(path));
    return false;
  }
  if (!result->session) {
    // ReadError's message names the file, line and column, exactly as sharksim-cli prints it.
    reportError(tr("Open track"), result->error);
    return false;
  }
  // Nothing visible changed until here: the old track stays whole if anything above failed.
  model_->setTable(nullptr);
  scene_->clear();
  release_.release(std::shared_ptr<TrackSession>(std::move(session_)));
  session_ = std::move(result->session);
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  const bool series_ready = result->views.series != nullptr;
  if (series_ready) plotSeries(std::move(*result->views.series));
  // The window stays responsive between the steps left to the GUI thread (plots, scene actors,
  // the first frame): each is under 100 ms even for a million fixes, but not all three together.
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  prepared_scene_ = std::move(result->views.scene);
  showSession(series_ready);
  recent_->add(path);
  rebuildRecentMenu();
  statusBar()->showMessage(tr("Opened %1: %2 fixes, %3 individual(s)")
                               .arg(path)
                               .arg(session_->file->rows_read)
                               .arg(session_->file->individuals.size()) +
                           mapNote() +
                           (qcWarnings(session_->table).empty()
                                ? QString()
                                : tr(" - the QC preset does not fit this track (see the flag "
                                     "counts)")) +
                           (session_->file->times_without_zone
                                ? tr(" - its times carry no time zone and were read as UTC")
                                : QString()));
  reportMapLayerErrors();
  emit trackLoaded(path);
  return true;
}

bool MainWindow::selectIndividual(int index) {
  if (!session_ || loading_ || index < 0 ||
      index >= static_cast<int>(session_->file->individuals.size())) {
    return false;
  }
  if (static_cast<std::size_t>(index) == session_->individual) return true;
  loading_ = true;
  // The worker holds the file itself, so a cancel may leave it running while the window opens
  // another one.
  const std::shared_ptr<const TrackFile> file = session_->file;
  const AnalysisOptions analysis = session_->options;
  const SimulationOptions model = session_->model;
  const std::vector<std::string> layers = session_->layer_files;
  const render::PlaybackOptions scene_options = playbackOptions();
  std::shared_ptr<SwitchResult> result = runWithProgress<SwitchResult>(
      this, tr("Select individual"), tr("Analysing the individual ..."),
      [file, index, analysis, model, layers, scene_options] {
        auto result = std::make_shared<SwitchResult>();
        try {
          result->update = individualUpdate(*file, static_cast<std::size_t>(index), analysis, model,
                                            layers, scene_options);
        } catch (const std::exception& e) {
          result->error = QString::fromStdString(e.what());
        }
        return result;
      });
  loading_ = false;
  if (!result || !result->error.isEmpty()) {
    if (result) reportError(tr("Select individual"), result->error);
    individual_picker_->setCurrentIndex(static_cast<int>(session_->individual));
    return false;
  }
  session_->individual = static_cast<std::size_t>(index);
  const bool series_ready = applyUpdate(std::move(result->update));
  individual_picker_->setCurrentIndex(index);
  showTable(series_ready);
  return true;
}

bool MainWindow::setFixUsed(std::size_t fix_index, bool used) {
  if (!session_ || fix_index >= session_->table.size() || loading_) return false;
  loading_ = true;
  const double t_s = playback_->clock().time_s();
  // The path, plots and scene geometry are rebuilt on a worker from a copy of the table (a
  // million fixes take seconds, the copy alone 150 ms); the window keeps showing and playing the
  // old ones meanwhile. Nothing changes session_->table while loading_ is set, and the copy is
  // waited for below even after a cancel, so the worker may read it.
  const QcTable* source = &session_->table;
  auto copied = std::make_shared<std::promise<void>>();
  const std::shared_future<void> copy_done = copied->get_future().share();
  const UseOverride override_to = used ? UseOverride::ForceUse : UseOverride::ForceExclude;
  const SimulationOptions model = session_->model;
  const render::PlaybackOptions scene_options = playbackOptions();
  std::shared_ptr<SessionUpdate> result = runWithProgress<SessionUpdate>(
      this, tr("Rebuild path"), tr("Rebuilding the path ..."),
      [source, copied, fix_index, override_to, model, scene_options] {
        QcTable table;
        try {
          table = *source;
        } catch (...) {
          copied->set_value();
          throw;
        }
        copied->set_value();
        return std::make_shared<SessionUpdate>(
            overrideUpdate(std::move(table), fix_index, override_to, model, scene_options));
      });
  copy_done.wait();
  loading_ = false;
  if (!result) return false;  // cancelled: the track stays as it was
  showTable(applyUpdate(std::move(*result)));
  playback_->seek(t_s);
  statusBar()->showMessage(tr("Line %1 %2 the path; %3 fixes used")
                               .arg(session_->table.fixes[fix_index].row)
                               .arg(used ? tr("put on") : tr("taken off"))
                               .arg(session_->table.summary.used));
  return true;
}

bool MainWindow::applyUpdate(SessionUpdate update) {
  model_->setTable(nullptr);  // the model and the scene point into the table being replaced
  scene_->clear();
  release_.release(std::make_shared<QcTable>(std::move(session_->table)));
  release_.release(std::shared_ptr<Simulation>(std::move(session_->sim)));
  session_->table = std::move(update.table);
  session_->sim = std::move(update.sim);
  if (update.map) session_->map = std::move(update.map);
  prepared_scene_ = std::move(update.views.scene);
  // As when opening, the steps left to this thread (this much, the plots, the table's model,
  // the scene) are each under 100 ms for ten million fixes, but not back to back.
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  const bool series_ready = update.views.series != nullptr;
  if (series_ready) plotSeries(std::move(*update.views.series));
  QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
  return series_ready;
}

}  // namespace sharksim::app
