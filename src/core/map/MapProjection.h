// Map layers into the track's display plane, clipped to the track's surroundings.
#pragma once

#include "core/map/MapLayer.h"
#include "core/track/QcTable.h"

namespace sharksim {

// The region a track's map needs: its used and excluded fixes' lon/lat box, widened on every
// side by its own size (at least 0.5 degree of latitude, about 55 km), crossing the antimeridian
// when the track does, and reaching a pole when the track comes within the margin of one. The
// margins are limited by the frame: 200 km in a tangent plane (LocalCartesian); in the azimuthal
// equidistant plane they shrink until the region lies within 9,000 km of the projection centre
// (GeoFrame::centre), so the plane never wraps round towards the antipode. A track with no valid
// lon/lat gives the whole world.
LonLatBox mapRegionOf(const QcTable& table);

// Every vertex through planeOf(frame); edges longer than `max_edge_deg` (in lon/lat, the short
// way across the antimeridian; 0: none) are split first, so a long straight edge of the data
// follows the projection's curvature. Features whose lon/lat box misses `region` are dropped;
// parts of lines and areas outside it are kept as they are (clip with readNaturalEarthLand or
// before). Dropped too: lines of fewer than 2 points, areas whose outer ring has fewer than 3
// (holes that short are left out), and, since the plane is only faithful so far from its
// centre, whatever lies beyond 1,000 km (LocalCartesian) or 10,000 km (azimuthal equidistant) of
// it: points there, areas reaching there (whole); lines are cut there, one feature per piece.
PlaneLayer projectLayer(const MapLayer& layer, const GeoFrame& frame, const LonLatBox& region,
                        double max_edge_deg = 0.25);

}  // namespace sharksim
