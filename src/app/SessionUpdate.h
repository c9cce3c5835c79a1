// What a worker thread hands the window after opening a file, switching individual or putting a
// fix on or off the path: the table, its simulation, the map, the plots' series and the scene's
// geometry, all built off the GUI thread (for a million fixes each takes seconds). No widgets
// here: the window only swaps the result in (MainWindow::applyUpdate).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "core/map/MapContext.h"
#include "core/sim/KinematicsSeries.h"
#include "core/sim/Simulation.h"
#include "core/sim/TrackLoader.h"
#include "render/PlaybackScene.h"

namespace sharksim::app {

// What the plots and the 3D view draw of a simulation; both null without one.
struct SessionViews {
  std::unique_ptr<KinematicsSeries> series;
  std::shared_ptr<render::PlaybackPrep> scene;
};
SessionViews prepareViews(const Simulation* sim, const QcTable& table,
                          const render::PlaybackOptions& scene_options);

struct SessionUpdate {
  QcTable table;
  std::unique_ptr<Simulation> sim;        // null when no fix is used
  std::shared_ptr<const MapContext> map;  // null: the session keeps its map
  SessionViews views;
};

// Individual `index` of `file`, analysed as `options` say, with its map (the land and
// `layer_files`), simulation and views. Throws like TrackSession::analyse.
SessionUpdate individualUpdate(const TrackFile& file, std::size_t index,
                               const AnalysisOptions& options, const SimulationOptions& model,
                               const std::vector<std::string>& layer_files,
                               render::PlaybackOptions scene_options);

// `table` with fix `fix_index` forced on or off the path, and its simulation and views; the map
// stays. Never throws but for memory.
SessionUpdate overrideUpdate(QcTable table, std::size_t fix_index, UseOverride override_to,
                             const SimulationOptions& model,
                             const render::PlaybackOptions& scene_options);

}  // namespace sharksim::app
