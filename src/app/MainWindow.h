// The main window: the playback view of one track with its playback bar, the kinematics plots
// and the QC table in docks, the individual picker. Thin: loading, analysis and simulation are
// the core's, drawing is the render library's, the widgets only show and forward.
#pragma once

#include <QImage>
#include <QMainWindow>
#include <QSize>
#include <QString>
#include <QStringList>
#include <memory>
#include <optional>
#include <vector>

#include "AppSettings.h"
#include "core/sim/KinematicsSeries.h"
#include "core/track/QcTable.h"
#include "core/util/BackgroundRelease.h"

class QActionGroup;
class QComboBox;
class QSortFilterProxyModel;
class vtkRenderer;

namespace Ui {
class MainWindow;
}

namespace sharksim::render {
class PlaybackScene;
struct PlaybackPrep;
struct PlaybackOptions;
}  // namespace sharksim::render

namespace sharksim::app {

class KinematicsPlots;
class PlaybackBar;
class PlaybackView;
class QcTableModel;
class RecentFiles;
struct SessionUpdate;
struct TrackSession;

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  explicit MainWindow(QWidget* parent = nullptr);
  ~MainWindow() override;

  // What File > Open, Open Recent, drag and drop and the command line all call. Reads on a
  // worker thread behind a progress dialog while the window keeps handling events; returns when
  // done. On failure the window keeps the track it had, reports the error and returns false.
  bool openFile(const QString& path, const QString& individual = QString());
  // Re-analyses the file for another individual (index into individuals()).
  bool selectIndividual(int index);
  // Forces a fix onto or off the path (the QC table's check box); path, plots and view follow.
  bool setFixUsed(std::size_t fix_index, bool used);
  // Exports: the same files as sharksim-cli qc / kinematics / render.
  bool exportQcCsv(const QString& path);
  // Every dt_s (default: the command line's default step for the track) on a worker thread,
  // behind a progress dialog with Cancel; false when cancelled (nothing is written) or failed.
  bool exportKinematicsCsv(const QString& path, std::optional<double> dt_s = std::nullopt);
  // The playback scene at the current time, offscreen; an empty size means the view's size.
  bool saveScreenshot(const QString& path, QSize size = QSize());
  bool exportVideo(const QString& path, double from_s, double to_s, double fps, double speed,
                   QSize size);
  bool exportPlots(const QString& path);  // .png or .svg
  // File > Add map layer: a vector file or a station CSV drawn under the lon/lat track and
  // remembered for it; false (and the reader's message) for a bad file, the map unchanged.
  bool addMapLayer(const QString& path);
  void removeMapLayers();
  // The whole window as on screen, 3D view included (a plain grab() leaves the view blank): the
  // view's current frame, drawn and read back from VTK at the call, so it never lags a load.
  QImage grabWindow();

  // Off in tests and batch screenshots: errors go to lastError() and errorOccurred() only.
  void setDialogsEnabled(bool enabled) { dialogs_enabled_ = enabled; }
  QString lastError() const { return last_error_; }

  const QcTableModel* qcModel() const { return model_; }
  QcTableModel* qcModel() { return model_; }
  QSortFilterProxyModel* qcSortModel() const { return sorted_; }
  const QcTable* table() const;  // nullptr before the first successful open
  QStringList individuals() const;
  PlaybackView* trackView() const;
  vtkRenderer* renderer() const;
  KinematicsPlots* plots() const { return plots_; }
  PlaybackBar* playbackBar() const { return playback_; }
  render::PlaybackScene* scene() const { return scene_; }
  const AppSettings& settings() const { return settings_; }
  void applySettings(const AppSettings& settings);  // rebuilds the model if it changed
  bool rendererIsReady() const;

 signals:
  void trackLoaded(const QString& path);
  // The view has its OpenGL context and the scene's shaders are compiled (PlaybackView::warmUp):
  // a file opened from now on loads without that cost.
  void rendererReady();
  void errorOccurred(const QString& message);

 protected:
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dropEvent(QDropEvent* event) override;
  void closeEvent(QCloseEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  void connectTrackView();
  void redrawPaused();  // the current time again, unless playing (whose next frame will)
  void buildMenus();
  void buildMapLayerMenu();
  QString mapNote() const;      // " - no land: ..." for the status bar, or ""
  void reportMapLayerErrors();  // the layers a load left out, in one dialog
  void updateActions();         // exports enabled only with something to export
  void connectActions();
  void connectExports();
  void reportError(const QString& action, const QString& message);
  // Model, scene, picker and title from session_; `series_ready`: the plots already have it.
  void showSession(bool series_ready = false);
  // Model, scene and plots of session_'s table (after another individual, an override).
  void showTable(bool series_ready = false);
  void showTime(double t_s, double wall_dt_s);
  // The plots of session_'s table: its vmax, its dates, its title for exports.
  void plotSeries(KinematicsSeries series);
  // Swaps a worker's result into the session (MainWindowSession.cpp); true when it brought the
  // plots' series, which it has then plotted.
  bool applyUpdate(SessionUpdate update);
  void focusSelectedFix();
  void rebuildRecentMenu();
  void render();
  void setCameraMode(render::CameraMode mode);
  render::PlaybackOptions playbackOptions() const;

  std::unique_ptr<Ui::MainWindow> ui_;
  // A replaced track's table, path and file are freed on a worker: gigabytes for ten million
  // fixes, which took the window's thread 30-150 ms to give back.
  BackgroundRelease release_;
  std::unique_ptr<TrackSession> session_;
  render::PlaybackScene* scene_ = nullptr;                // the view's
  std::shared_ptr<render::PlaybackPrep> prepared_scene_;  // from the loading thread, once
  std::unique_ptr<RecentFiles> recent_;
  AppSettings settings_;
  QcTableModel* model_ = nullptr;
  QSortFilterProxyModel* sorted_ = nullptr;
  QComboBox* individual_picker_ = nullptr;
  PlaybackBar* playback_ = nullptr;
  KinematicsPlots* plots_ = nullptr;
  std::vector<QAction*> path_actions_;  // need a path: kinematics, video, plots, screenshot
  std::vector<QAction*> map_actions_;   // need a lon/lat track: add and remove map layers
  QActionGroup* colouring_group_ = nullptr;
  QActionGroup* camera_group_ = nullptr;
  bool dialogs_enabled_ = true;
  bool loading_ = false;
  bool true_size_ = false;  // View > True size: the animal never drawn enlarged
  bool docks_sized_ = false;
  QString last_error_;
};

}  // namespace sharksim::app
