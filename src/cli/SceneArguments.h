// What render and video share: the image size, view, colouring and title of the playback
// scene, and building that scene offscreen for one individual.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "CommonOptions.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"

namespace sharksim::cli {

struct SceneArguments {
  TrackArguments track;
  ModelArguments model;
  std::string size = "1280x720";
  std::string view = "auto";
  std::string colour = "knots";
  std::string title;  // default: file name and individual
  bool no_legend = false;
  bool true_size = false;
  std::string model_file;           // a rigged glTF shark instead of the generated one
  std::vector<std::string> layers;  // map layer files, drawn under lon/lat tracks in this order
  bool no_land = false;
  bool no_graticule = false;
  int width = 0, height = 0;  // parsed from size
};

// A subcommand of app that draws the playback scene, with the track, QC, model and scene options
// into args; the caller adds its own.
CLI::App* addSceneCommand(CLI::App& app, const std::string& name, const std::string& description,
                          SceneArguments& args);
// Parses --size; throws UsageError.
void finishSceneArguments(SceneArguments& args);

// Everything a render or video needs, built in the order the scene references it.
struct OffscreenPlayback {
  QcTable table;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<render::OffscreenView> view;
  render::PlaybackScene scene;
};

// Loads, QCs and models the track, and builds the scene offscreen at the requested size.
std::unique_ptr<OffscreenPlayback> buildOffscreenPlayback(SceneArguments& args);

// "WxH" -> width, height; throws UsageError naming the option.
void parseSize(const std::string& text, const std::string& option, int& width, int& height);

}  // namespace sharksim::cli
