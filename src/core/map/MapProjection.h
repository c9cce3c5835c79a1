// Map layers into the track's display plane, clipped to the track's surroundings.
#pragma once

#include "core/map/MapLayer.h"
#include "core/track/QcTable.h"

namespace sharksim {

// The region a track's map needs: its used and excluded fixes' lon/lat box, widened on every
// side by its own size (at least 0.5 degree of latitude, about 55 km), crossing the antimeridian
// when the track does, and reaching a pole when the track comes within the margin of one.
LonLatBox mapRegionOf(const QcTable& table);

// Every vertex through planeOf(frame); edges longer than `max_edge_deg` (in lon/lat) are split
// first, so a long straight edge of the data follows the projection's curvature. Features
// wholly outside `region` are dropped; parts of lines and areas outside it are kept as they are
// (clip with readNaturalEarthLand or before).
PlaneLayer projectLayer(const MapLayer& layer, const GeoFrame& frame, const LonLatBox& region,
                        double max_edge_deg = 0.25);

}  // namespace sharksim
