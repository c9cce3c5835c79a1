// What a lon/lat track's map shows under it, ready to draw: the land of its region and the
// user's layer files, all projected into the track's plane. Built once per track, off the GUI
// thread; the scene only makes actors of it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/map/MapLayer.h"
#include "core/track/QcTable.h"

namespace sharksim {

struct MapContext {
  PlaneLayer land;
  std::string land_note;  // why there is no land ("" when there is): shown to the user
  std::vector<PlaneLayer> layers;
  // With MapContextOptions::skip_bad_layers: each bad file's message; its layer is left out.
  std::vector<std::string> layer_errors;
};

struct MapContextOptions {
  bool land = true;
  std::vector<std::string> layer_files;  // drawn in this order, each its own colour
  bool skip_bad_layers = false;          // the window: say so and show the rest
};

// Empty for local-metre tracks (there is no map to put them on). Throws MapLayerError for a bad
// layer file (unless skip_bad_layers): the caller says so and keeps the track.
std::shared_ptr<const MapContext> buildMapContext(const QcTable& table,
                                                  const MapContextOptions& options);

}  // namespace sharksim
