#include "core/map/MapContext.h"

#include "core/map/MapLayerReader.h"
#include "core/map/MapProjection.h"
#include "core/map/NaturalEarth.h"

namespace sharksim {

std::shared_ptr<const MapContext> buildMapContext(const QcTable& table,
                                                  const MapContextOptions& options) {
  auto context = std::make_shared<MapContext>();
  if (table.coordinates != CoordinateKind::Geographic) return context;
  // Land and layers for the track's surroundings only: a frame then draws a few thousand
  // triangles of land, not the world's coasts.
  const LonLatBox region = mapRegionOf(table);
  if (options.land) {
    const LandResult land = readNaturalEarthLand(region);
    if (land.land) {
      context->land = projectLayer(*land.land, table.geo_frame, region);
    } else {
      context->land_note = land.why_none;
    }
  }
  for (const std::string& file : options.layer_files) {
    try {
      context->layers.push_back(projectLayer(readMapLayerFile(file), table.geo_frame, region));
    } catch (const MapLayerError& e) {
      if (!options.skip_bad_layers) throw;
      context->layer_errors.emplace_back(e.what());
    }
  }
  return context;
}

}  // namespace sharksim
