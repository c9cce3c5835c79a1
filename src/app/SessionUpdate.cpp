#include "SessionUpdate.h"

#include "TrackSession.h"

namespace sharksim::app {

SessionViews prepareViews(const Simulation* sim, const QcTable& table,
                          const render::PlaybackOptions& scene_options) {
  SessionViews views;
  if (sim == nullptr) return views;
  views.series = std::make_unique<KinematicsSeries>(computeKinematicsSeries(*sim, table));
  views.scene = render::preparePlaybackScene(*sim, table, scene_options);
  return views;
}

SessionUpdate individualUpdate(const TrackFile& file, std::size_t index,
                               const AnalysisOptions& options, const SimulationOptions& model,
                               const std::vector<std::string>& layer_files,
                               render::PlaybackOptions scene_options) {
  SessionUpdate update;
  update.table = sharksim::analyseIndividual(file, index, options);
  update.map = TrackSession::buildMap(update.table, layer_files);  // this animal's region
  update.sim = TrackSession::simulate(update.table, model);
  scene_options.map = update.map;
  update.views = prepareViews(update.sim.get(), update.table, scene_options);
  return update;
}

SessionUpdate overrideUpdate(QcTable table, std::size_t fix_index, UseOverride override_to,
                             const SimulationOptions& model,
                             const render::PlaybackOptions& scene_options) {
  SessionUpdate update;
  update.table = std::move(table);
  update.table.setOverride(fix_index, override_to);
  update.sim = TrackSession::simulate(update.table, model);
  update.views = prepareViews(update.sim.get(), update.table, scene_options);
  return update;
}

}  // namespace sharksim::app
