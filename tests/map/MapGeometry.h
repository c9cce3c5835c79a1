// Geometry checks for the map tests, written out plainly so they do not lean on the code tested.
#pragma once

#include <vector>

#include "core/map/MapLayer.h"

namespace sharksim::testing {

// Even-odd ray casting over all rings (outer and holes) of a lon/lat area.
inline bool areaContains(const MapFeature& area, double lon, double lat) {
  bool inside = false;
  for (const auto& ring : area.parts) {
    for (std::size_t i = 0, j = ring.size() - 1; i < ring.size(); j = i++) {
      const LonLat& a = ring[i];
      const LonLat& b = ring[j];
      if ((a.lat_deg > lat) != (b.lat_deg > lat) &&
          lon < (b.lon_deg - a.lon_deg) * (lat - a.lat_deg) / (b.lat_deg - a.lat_deg) + a.lon_deg) {
        inside = !inside;
      }
    }
  }
  return inside;
}

inline bool layerContains(const MapLayer& layer, double lon, double lat) {
  for (const MapFeature& f : layer.features) {
    if (f.kind == MapFeatureKind::Area && areaContains(f, lon, lat)) return true;
  }
  return false;
}

inline std::size_t vertexCount(const MapLayer& layer) {
  std::size_t n = 0;
  for (const MapFeature& f : layer.features) {
    for (const auto& part : f.parts) n += part.size();
  }
  return n;
}

}  // namespace sharksim::testing
