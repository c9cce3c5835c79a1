// The subcommands that draw the playback scene (render, video) need VTK and GDAL, whose ~190
// shared libraries take 0.3 s to load and relocate before main() (docs/performance.md). So
// sharksim-cli itself links only the core, and hands these commands, arguments unchanged, to
// sharksim-cli-render beside it, which is the same program with the scene linked in.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <utility>
#include <vector>

#include "Commands.h"

namespace sharksim::cli {

constexpr const char* kRenderHelp =
    "Render the playback scene to a PNG at one clock time (title, time stamp, scale bar, "
    "north arrow and legend), at any size; or time N frames of playback with --benchmark";
constexpr const char* kVideoHelp =
    "Write the playback scene as a video: MP4 (H.264) through ffmpeg, or OGV (Theora) "
    "through VTK when ffmpeg is missing or the name ends in .ogv";

using NamedRunners = std::vector<std::pair<std::string, Runner>>;

// render and video: in sharksim-cli-render the commands themselves (SceneCommands.cpp), in
// sharksim-cli a forward of the same arguments to it (SceneForward.cpp). `argv0` is what the
// forward passes on as the program's name.
NamedRunners addSceneCommands(CLI::App& app, const std::string& argv0);

}  // namespace sharksim::cli
