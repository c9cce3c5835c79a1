// Filled areas as triangles: GEOS's constrained Delaunay triangulation of a polygon with holes,
// which ear-cutting in the renderer got wrong on real coasts (fans across the sea from clipped
// and nearly self-touching rings).
#pragma once

#include <vector>

#include "core/map/MapLayer.h"

namespace sharksim {

// The polygon of `rings` (outer ring first, then holes; not closed) as triangles, three vertices
// each, covering the polygon and not its holes. Invalid rings are repaired first (GEOS
// MakeValid); empty when there is nothing to fill or GEOS fails.
std::vector<PlanePoint> triangulateArea(const std::vector<std::vector<PlanePoint>>& rings);

}  // namespace sharksim
