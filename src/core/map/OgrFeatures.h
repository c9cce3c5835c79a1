// OGR geometries to map features (internal to the map readers): one feature per simple part.
#pragma once

#include <string>
#include <vector>

#include "core/map/MapLayer.h"

class OGRGeometry;
class OGRFeatureDefn;

namespace sharksim::detail {

// Appends the simple features of `geometry` (x = longitude, y = latitude) to `out`, each with
// `label`: points and multi-points give Point features, (multi-)line strings Line, (multi-)
// polygons Area (outer ring, then holes, not closed), collections are taken apart, curves are
// approximated by OGR's getLinearGeometry, Z and M are ignored. Longitudes above 180 are wrapped
// to -180..180; consecutive repeated vertices are dropped; empty parts give nothing.
void appendFeatures(const OGRGeometry& geometry, const std::string& label,
                    std::vector<MapFeature>& out);

// The field that names a feature: the first of name, label, title, station, receiver, id (in
// that order of preference, any case) the layer has; -1 when it has none.
int labelFieldIndex(const OGRFeatureDefn& definition);

// Longitude in -180..180 (360 counting inputs and the antimeridian's far side come back here).
double wrapLongitude(double lon_deg);

}  // namespace sharksim::detail
