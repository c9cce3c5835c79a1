#include "Exports.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "core/util/AtomicFile.h"
#include "render/OffscreenView.h"
#include "render/VideoEncoder.h"
#include "render/VideoFrames.h"

namespace sharksim::app {
namespace {

Simulation& requireSimulation(TrackSession& session) {
  if (!session.sim) throw std::runtime_error("no fix is used: there is no path to draw");
  return *session.sim;
}

render::PlaybackOptions playbackOptions(const TrackSession& session, const ExportView& view) {
  render::PlaybackOptions options;
  options.map = session.map;  // land and layers, as the window shows them
  options.title = view.title;
  options.colouring = view.colouring;
  // Free is the user's own camera, which an offscreen view does not have: follow instead.
  options.camera =
      view.camera == render::CameraMode::Free ? render::CameraMode::Follow : view.camera;
  return options;
}

}  // namespace

void exportScreenshot(TrackSession& session, const ExportView& view, const std::string& png_path) {
  Simulation& sim = requireSimulation(session);
  render::OffscreenView offscreen(view.width, view.height);
  render::PlaybackScene scene;
  scene.build(sim, session.table, offscreen.renderer(), playbackOptions(session, view));
  scene.setTime(view.t_s);
  offscreen.render();
  offscreen.writePng(png_path);
}

bool exportVideo(TrackSession& session, const ExportView& view, const VideoRange& range,
                 const std::string& video_path,
                 const std::function<bool(std::size_t, std::size_t)>& progress) {
  Simulation& sim = requireSimulation(session);
  if (render::videoFrameCount(range) == 0)
    throw std::invalid_argument("the video's end must be after its start");
  render::OffscreenView offscreen(view.width, view.height);
  render::PlaybackScene scene;
  scene.build(sim, session.table, offscreen.renderer(), playbackOptions(session, view));
  render::VideoEncoder encoder(video_path, render::videoOptionsFor(offscreen, range.fps));
  return render::writeVideoFrames(scene, offscreen, range, encoder, progress);
}

double defaultKinematicsStep_s(const TrackSession& session) {
  return session.sim ? sharksim::defaultKinematicsStep_s(*session.sim, session.table) : 0.0;
}

bool exportKinematicsCsv(const TrackSession& session, double dt_s, const std::string& csv_path,
                         const KinematicsProgress& progress) {
  if (!session.sim) throw std::runtime_error("no fix is used: there is no path to sample");
  const Simulation& sim = *session.sim;
  const std::vector<double> times = regularTimes(sim.startTime_s(), sim.endTime_s(), dt_s);
  AtomicFile output(csv_path, session.path);
  if (!writeKinematicsCsv(output.stream(), sim, session.table, times, progress))
    return false;  // the AtomicFile removes its temporary file
  output.commit();
  return true;
}

}  // namespace sharksim::app
