// What the window writes: an annotated screenshot and a video of the playback scene (offscreen,
// at any size), and the kinematics table; the same files `sharksim-cli render`, `video` and
// `kinematics` write, through the same render and core code. Plots and QC CSV are exported by
// their own widgets and QcCsv.
#pragma once

#include <functional>
#include <string>

#include "TrackSession.h"
#include "core/sim/KinematicsCsv.h"
#include "render/PlaybackScene.h"
#include "render/VideoFrames.h"

namespace sharksim::app {

struct ExportView {
  double t_s = 0.0;
  render::PathColouring colouring = render::PathColouring::Knots;
  render::CameraMode camera = render::CameraMode::Follow;
  std::string title;
  int width = 1920, height = 1080;
};

// Throws std::exception with a message naming the file on any failure; nothing is left behind.
void exportScreenshot(TrackSession& session, const ExportView& view, const std::string& png_path);

using render::videoFrameCount;
using render::VideoRange;
// Frames of the range (render::writeVideoFrames, as `sharksim-cli video`); `progress(done, total)`
// after each frame returns false to cancel, which removes the partial file and returns false.
// Throws on failure.
bool exportVideo(TrackSession& session, const ExportView& view, const VideoRange& range,
                 const std::string& video_path,
                 const std::function<bool(std::size_t, std::size_t)>& progress);

// The step offered for the kinematics table: the command line's default
// (defaultKinematicsStep_s over the path's time range); 0 when there is no path.
double defaultKinematicsStep_s(const TrackSession& session);
// Every dt_s over the path's time range, as `sharksim-cli kinematics --dt`. `progress` as
// writeKinematicsCsv's: when it says stop, nothing is written and this returns false. Throws
// on failure (nothing is left behind either). Reads the session only, so it may run on a worker
// while the window waits.
bool exportKinematicsCsv(const TrackSession& session, double dt_s, const std::string& csv_path,
                         const KinematicsProgress& progress = {});

}  // namespace sharksim::app
