// Map layers under a lon/lat track: the land from Natural Earth and the user's own vector files
// (coastlines, protected areas, receiver stations). Geometry in WGS84 lon/lat as read, and the
// same projected into the track's display plane (GeoFrame) for drawing.
#pragma once

#include <string>
#include <vector>

#include "core/track/GeoReference.h"

namespace sharksim {

enum class MapFeatureKind { Point, Line, Area };

// One simple feature: multi-part geometries are split into one feature per part, each keeping
// the label. Point: parts[0][0]. Line: parts[0], the polyline. Area: parts[0] the outer ring,
// parts[1..] its holes; rings are not closed (the last vertex is not the first repeated).
template <typename Vertex>
struct MapFeatureOf {
  MapFeatureKind kind = MapFeatureKind::Line;
  std::vector<std::vector<Vertex>> parts;
  std::string label;  // the feature's name field, "" when it has none
  // Area features in the plane (projectLayer): the area as triangles, three vertices each, holes
  // left open; empty when triangulation failed (the renderer then triangulates the rings).
  std::vector<Vertex> triangles;
};

template <typename Vertex>
struct MapLayerOf {
  std::string name;    // what the legend and messages call it: the file's base name, "land"
  std::string source;  // the file it was read from
  std::vector<MapFeatureOf<Vertex>> features;
};

using MapFeature = MapFeatureOf<LonLat>;
using MapLayer = MapLayerOf<LonLat>;
using PlaneFeature = MapFeatureOf<PlanePoint>;
using PlaneLayer = MapLayerOf<PlanePoint>;

// A lon/lat box; lon_min > lon_max means it crosses the antimeridian (170 .. -170). Longitudes in
// -180..180.
struct LonLatBox {
  double lon_min_deg = -180.0, lon_max_deg = 180.0;
  double lat_min_deg = -90.0, lat_max_deg = 90.0;
};

}  // namespace sharksim
