// A QC table rendered offscreen to a PNG file: the same scene as the desktop view, for docs,
// reports and batch runs.
#pragma once

#include <string>

#include "core/track/QcTable.h"
#include "render/TrackScene.h"

namespace sharksim::render {

// Renders `table` at exactly width x height pixels and writes `png_path` atomically (a temporary
// file beside it, then a rename): the file appears whole or not at all. Throws
// std::invalid_argument for a non-positive size, std::runtime_error when it cannot render or
// write (the message names the path and the reason).
void renderTableToPng(const QcTable& table, const std::string& title, int width, int height,
                      const std::string& png_path, const SceneOptions& options = {});

}  // namespace sharksim::render
