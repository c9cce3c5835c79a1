// File > Add map layer and Remove map layers: the user's own vector files and station lists
// under a lon/lat track, remembered per track (AppSettings::mapLayersFor).
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QStatusBar>

#include "AppSettings.h"
#include "MainWindow.h"
#include "TrackSession.h"
#include "core/map/MapLayerReader.h"
#include "core/map/MapProjection.h"
#include "render/PlaybackScene.h"
#include "ui_MainWindow.h"

namespace sharksim::app {
namespace {

const char* const kLayerFilter =
    "Map layers (*.shp *.gpkg *.geojson *.json *.kml *.kmz *.gml *.gpx *.csv);;"
    "Station lists (*.csv);;All files (*)";

QStringList toQStrings(const std::vector<std::string>& strings) {
  QStringList list;
  for (const std::string& s : strings) list << QString::fromStdString(s);
  return list;
}

}  // namespace

void MainWindow::buildMapLayerMenu() {
  QAction* add = ui_->actionAddMapLayer;
  QAction* remove = ui_->actionRemoveMapLayers;
  map_actions_ = {add, remove};
  connect(add, &QAction::triggered, this, [this] {
    if (!session_) return;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Add map layer"), QFileInfo(QString::fromStdString(session_->path)).path(),
        tr(kLayerFilter));
    if (!path.isEmpty()) addMapLayer(path);
  });
  connect(remove, &QAction::triggered, this, &MainWindow::removeMapLayers);
}

bool MainWindow::addMapLayer(const QString& path) {
  if (!session_ || !session_->sim || session_->table.coordinates != CoordinateKind::Geographic) {
    reportError(tr("Add map layer"),
                tr("Map layers go under lon/lat tracks: %1 is in local metres")
                    .arg(QString::fromStdString(session_ ? session_->path : "")));
    return false;
  }
  // Read and projected before anything changes: a bad file leaves the map as it was.
  PlaneLayer layer;
  try {
    const QcTable& table = session_->table;
    layer = projectLayer(readMapLayerFile(path.toStdString()), table.geo_frame, mapRegionOf(table));
  } catch (const std::exception& e) {
    reportError(tr("Add map layer"), QString::fromStdString(e.what()));
    return false;
  }
  auto map = std::make_shared<MapContext>(session_->map ? *session_->map : MapContext{});
  map->layers.push_back(std::move(layer));
  map->layer_errors.clear();
  session_->layer_files.push_back(QFileInfo(path).absoluteFilePath().toStdString());
  session_->map = map;
  AppSettings::setMapLayersFor(QString::fromStdString(session_->path),
                               toQStrings(session_->layer_files));
  scene_->setMap(session_->map);
  render();
  statusBar()->showMessage(tr("Added %1 (%2 features) under the track")
                               .arg(path)
                               .arg(map->layers.back().features.size()));
  return true;
}

void MainWindow::removeMapLayers() {
  if (!session_) return;
  session_->layer_files.clear();
  AppSettings::setMapLayersFor(QString::fromStdString(session_->path), {});
  if (session_->map) {
    auto map = std::make_shared<MapContext>(*session_->map);
    map->layers.clear();
    map->layer_errors.clear();
    session_->map = map;
    scene_->setMap(session_->map);
    render();
  }
  statusBar()->showMessage(tr("Map layers removed from this track"));
}

QString MainWindow::mapNote() const {
  if (!session_ || !session_->map || session_->map->land_note.empty()) return QString();
  return " - " + QString::fromStdString(session_->map->land_note);
}

void MainWindow::reportMapLayerErrors() {
  if (!session_ || !session_->map || session_->map->layer_errors.empty()) return;
  reportError(tr("Map layers"),
              tr("Left out of the map:\n") + toQStrings(session_->map->layer_errors).join("\n"));
}

}  // namespace sharksim::app
