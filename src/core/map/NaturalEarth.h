// The land under a lon/lat track: Natural Earth's 1:10m countries (public domain), as Debian's
// qgis-common package ships them in world_map.gpkg, read for the region around the track only.
#pragma once

#include <optional>
#include <string>

#include "core/map/MapLayer.h"

namespace sharksim {

// Where the land is looked for: $SHARKSIM_NATURAL_EARTH when set, else
// /usr/share/qgis/resources/data/world_map.gpkg.
std::string naturalEarthPath();

struct LandResult {
  // The countries inside `region`: their polygons clipped to it (Area features, to fill), and
  // their boundaries inside it (Line features: the coasts and land borders, never the region's
  // edge), labelled with the country's name. Present with no features when the region is open
  // sea.
  std::optional<MapLayer> land;
  // When land is absent: "no land: Natural Earth data not found at PATH (...)", "no land: cannot
  // read PATH: GDAL's reason". "" when land is present.
  std::string why_none;
};

// The countries intersecting `region`, clipped to it (a region across the antimeridian is read
// as its two halves). Never throws: a missing or unreadable file is a reason, not an error.
// Thread-safe (each call opens its own GDAL data set).
LandResult readNaturalEarthLand(const LonLatBox& region);

// The attribution shown in the About box and docs.
const char* naturalEarthAttribution();

}  // namespace sharksim
