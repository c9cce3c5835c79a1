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
  std::optional<MapLayer> land;  // the countries' polygons inside `region`, clipped to it
  std::string why_none;          // when land is empty: "no land data: ... not installed", ...
};

// The countries intersecting `region`, clipped to it (a region across the antimeridian is read
// as its two halves). Never throws: a missing or unreadable file is a reason, not an error.
LandResult readNaturalEarthLand(const LonLatBox& region);

// The attribution shown in the About box and docs.
const char* naturalEarthAttribution();

}  // namespace sharksim
