#include "TrackSession.h"

#include "core/util/AtomicFile.h"

namespace sharksim::app {

std::unique_ptr<TrackSession> TrackSession::open(const std::string& path,
                                                 const std::string& individual_id,
                                                 const AnalysisOptions& options,
                                                 const SimulationOptions& model,
                                                 const Progress& progress) {
  auto report = [&](const char* stage) {
    if (progress) progress(stage);
  };
  auto session = std::make_unique<TrackSession>();
  session->path = path;
  session->options = options;
  session->model = model;
  report("Reading");
  protectInputFile(path);  // no export of this window may replace a track it opened
  session->file = std::make_shared<const TrackFile>(loadTrackFile(path, session->options));
  session->individual = selectIndividual(*session->file, individual_id);
  report("Quality control");
  session->table = session->analyse(session->individual);
  report("Path and shark");
  session->rebuildSimulation();
  return session;
}

QcTable TrackSession::analyse(std::size_t individual_index) const {
  return analyseIndividual(*file, individual_index, options);
}

std::shared_ptr<const MapContext> TrackSession::buildMap(
    const QcTable& table, const std::vector<std::string>& layer_files) {
  MapContextOptions options;
  options.layer_files = layer_files;
  options.skip_bad_layers = true;
  try {
    return buildMapContext(table, options);
  } catch (const std::exception& e) {
    // Not a layer's fault (they are skipped): say it and draw no map rather than fail the track.
    auto none = std::make_shared<MapContext>();
    none->land_note = std::string("no map: ") + e.what();
    return none;
  }
}

void TrackSession::rebuildSimulation() {
  sim.reset();
  sim = simulate(table, model);
}

std::unique_ptr<Simulation> TrackSession::simulate(const QcTable& table,
                                                   const SimulationOptions& model) {
  if (table.summary.used == 0) return nullptr;
  try {
    return std::make_unique<Simulation>(table, model);
  } catch (const std::invalid_argument&) {
    return nullptr;  // no used fix with a position
  }
}

std::vector<std::string> TrackSession::individualIds() const {
  std::vector<std::string> ids;
  for (const Track& track : file->individuals) ids.push_back(track.individual);
  return ids;
}

std::string TrackSession::title() const {
  return trackTitle(path, table.individual);
}

}  // namespace sharksim::app
