#include "SceneArguments.h"

#include <charconv>
#include <iostream>

#include "core/map/MapLayerReader.h"
#include "core/util/AtomicFile.h"
#include "core/util/PixelSize.h"
#include "render/GltfSharkLoader.h"
#include "render/Screenshot.h"
#include "render/ViewDefaults.h"

namespace sharksim::cli {

CLI::App* addSceneCommand(CLI::App& app, const std::string& name, const std::string& description,
                          SceneArguments& args) {
  CLI::App& command = *app.add_subcommand(name, description);
  addTrackArguments(command, args.track);
  addQcArguments(command, args.track);
  addModelArguments(command, args.model);
  command.add_option("--size", args.size, "Image size in pixels, WxH (default 1280x720)");
  command
      .add_option("--view", args.view,
                  "Camera: auto (default: follow when fixes are at most 20 body lengths apart, "
                  "else top), follow (behind and above the shark), orbit (around it), top (map "
                  "view centred on it) or overview (the whole track)")
      ->check(CLI::IsMember({"auto", "follow", "orbit", "top", "overview"}));
  command
      .add_option("--colour,--color", args.colour,
                  "Path colouring: knots (the thesis's: passed red, ahead white to green, far "
                  "future black; default), time, speed or qc")
      ->check(CLI::IsMember({"knots", "time", "speed", "qc"}));
  command.add_option("--title", args.title, "Title at the top left (default: file and animal)");
  command.add_flag("--no-legend", args.no_legend, "Leave the legend out");
  command.add_flag("--true-size", args.true_size,
                   "Draw the animal at its true size in every view (by default it is enlarged "
                   "where it would be shorter than 32 px, and the HUD says by how much)");
  command.add_option("--model", args.model_file,
                     "A rigged, skinned glTF 2.0 shark (.glb/.gltf with the 25 bones of "
                     "docs/shark-model.md, e.g. from Blender) instead of the generated model");
  command.add_option("--layer", args.layers,
                     "A map layer under a lon/lat track (repeatable): any vector file GDAL reads "
                     "(shapefile, GeoPackage, GeoJSON, KML) as lines, areas and labelled points, "
                     "or a CSV of stations (name, lon, lat) as labelled points");
  command.add_flag("--no-land", args.no_land,
                   "Leave out the land (Natural Earth) under lon/lat tracks");
  command.add_flag("--no-graticule", args.no_graticule,
                   "Leave out the lines of latitude and longitude of lon/lat tracks");
  return &command;
}

void parseSize(const std::string& text, const std::string& option, int& width, int& height) {
  const auto size = parsePixelSize(text);
  if (!size) {
    throw UsageError(option +
                     ": expected WIDTHxHEIGHT in pixels (e.g. 1920x1080), each side 1 to " +
                     std::to_string(kMaxImageSide_px) + ", found '" + text + "'");
  }
  width = size->width;
  height = size->height;
}

void finishSceneArguments(SceneArguments& args) {
  finishTrackArguments(args.track);
  parseSize(args.size, "--size", args.width, args.height);
}

std::unique_ptr<OffscreenPlayback> buildOffscreenPlayback(SceneArguments& args) {
  auto playback = std::make_unique<OffscreenPlayback>();
  TrackFile file = loadTrackFile(args.track.file, args.track.analysis);
  reportSkippedRows(file);
  const std::size_t index = selectIndividual(file, args.track.individual);
  playback->table = takeAndAnalyseIndividual(file, index, args.track.analysis);
  const SimulationOptions model = simulationOptions(args.model, args.track);
  if (args.model_file.empty()) {
    playback->sim = std::make_unique<Simulation>(playback->table, model);
  } else {
    render::LoadedShark shark;
    try {
      shark = render::loadGltfShark(args.model_file, model.body_length_m);
    } catch (const std::runtime_error& e) {
      throw UsageError(std::string("--model: ") + e.what());
    }
    playback->sim = std::make_unique<Simulation>(playback->table, model, std::move(shark.skeleton),
                                                 std::move(shark.mesh));
  }
  playback->view = std::make_unique<render::OffscreenView>(args.width, args.height);
  render::PlaybackOptions options;
  options.title = args.title;
  if (options.title.empty())
    options.title = trackTitle(args.track.file, playback->table.individual);
  options.show_legend = !args.no_legend;
  options.colouring = render::pathColouringFromName(args.colour);  // --colour checked the name
  options.camera = args.view == "auto"
                       ? render::chooseViewDefaults(playback->table, model.body_length_m).mode
                       : render::cameraModeFromName(args.view);
  options.true_size = args.true_size;
  options.show_graticule = !args.no_graticule;
  if (playback->table.coordinates == CoordinateKind::Geographic) {
    MapContextOptions map;
    map.land = !args.no_land;
    map.layer_files = args.layers;
    for (const std::string& layer : args.layers) protectInputFile(layer);
    try {
      options.map = buildMapContext(playback->table, map);
    } catch (const MapLayerError& e) {
      throw UsageError(std::string("--layer: ") + e.what());
    }
    if (map.land && !options.map->land_note.empty()) {
      std::cerr << "sharksim-cli: note: " << options.map->land_note << "\n";
    }
  } else if (!args.layers.empty()) {
    std::cerr << "sharksim-cli: note: --layer ignored: " << args.track.file
              << " is in local metres, not lon/lat, so there is no map to put layers on\n";
  }
  playback->scene.build(*playback->sim, playback->table, playback->view->renderer(), options);
  return playback;
}

}  // namespace sharksim::cli
