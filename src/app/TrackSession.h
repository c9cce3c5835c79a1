// The file the window shows: everything read from it, the QC table of the chosen individual and
// the simulation built on it. Built whole or not at all (on a worker thread), so the window never
// holds a half-loaded track.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/map/MapContext.h"
#include "core/sim/Simulation.h"
#include "core/sim/TrackLoader.h"

namespace sharksim::app {

struct TrackSession {
  std::string path;
  AnalysisOptions options;  // the CLI's defaults unless the settings say otherwise
  SimulationOptions model;
  // Read once and never changed: a worker analysing another individual holds it while the
  // window may already have moved on to another file.
  std::shared_ptr<const TrackFile> file;
  std::size_t individual = 0;
  QcTable table;
  // Of `table`; null when no fix is used (the user excluded them all).
  std::unique_ptr<Simulation> sim;
  // Lon/lat tracks: the land and the layer files under the track (empty for local metres).
  std::vector<std::string> layer_files;
  std::shared_ptr<const MapContext> map;

  // Stages as they start ("Reading", "Quality control", "Path and shark"), for a progress
  // dialog; called on the loading thread.
  using Progress = std::function<void(const char* stage)>;

  // Reads, analyses and models `path`; "" picks the first individual. Throws ReadError,
  // std::invalid_argument (unknown individual) or another std::exception.
  static std::unique_ptr<TrackSession> open(const std::string& path,
                                            const std::string& individual_id,
                                            const AnalysisOptions& options,
                                            const SimulationOptions& model,
                                            const Progress& progress = {});

  // The QC table of another individual of the same file. Throws like open().
  QcTable analyse(std::size_t individual_index) const;
  // After the table's overrides or the model changed. Never throws: no used fix gives no sim.
  void rebuildSimulation();
  // The simulation of `table`, or null when no fix with a position is used. Never throws.
  static std::unique_ptr<Simulation> simulate(const QcTable& table, const SimulationOptions& model);

  // The map of `table` with `layer_files`: bad files are left out and named in
  // map->layer_errors. Never throws.
  static std::shared_ptr<const MapContext> buildMap(const QcTable& table,
                                                    const std::vector<std::string>& layer_files);
  void rebuildMap() { map = buildMap(table, layer_files); }

  std::vector<std::string> individualIds() const;
  // "file.csv" or "file.csv - ID": the scene's and the screenshot's title.
  std::string title() const;
};

}  // namespace sharksim::app
