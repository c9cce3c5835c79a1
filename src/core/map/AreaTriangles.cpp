#include "core/map/AreaTriangles.h"

#include <geos_c.h>

#include <memory>

namespace sharksim {
namespace {

// One GEOS context per call: the reentrant API, safe on the loading thread and in tests at once.
struct GeosContext {
  GEOSContextHandle_t handle = GEOS_init_r();
  ~GeosContext() { GEOS_finish_r(handle); }
  GeosContext() = default;
  GeosContext(const GeosContext&) = delete;
  GeosContext& operator=(const GeosContext&) = delete;
};

struct GeometryDeleter {
  GEOSContextHandle_t handle;
  void operator()(GEOSGeometry* g) const {
    if (g) GEOSGeom_destroy_r(handle, g);
  }
};
using Geometry = std::unique_ptr<GEOSGeometry, GeometryDeleter>;

GEOSGeometry* ringOf(GEOSContextHandle_t h, const std::vector<PlanePoint>& ring) {
  const auto n = static_cast<unsigned>(ring.size());
  GEOSCoordSequence* coords = GEOSCoordSeq_create_r(h, n + 1, 2);
  if (!coords) return nullptr;
  for (unsigned k = 0; k <= n; ++k) {
    const PlanePoint& p = ring[k % n];  // closed, as GEOS wants it
    GEOSCoordSeq_setXY_r(h, coords, k, p.x_m, p.y_m);
  }
  return GEOSGeom_createLinearRing_r(h, coords);  // takes the sequence, even on failure
}

// Appends the triangles of every polygon in `g` (a polygon, or a collection of them).
void appendTriangles(GEOSContextHandle_t h, const GEOSGeometry* g, std::vector<PlanePoint>& out) {
  const int type = GEOSGeomTypeId_r(h, g);
  if (type == GEOS_POLYGON) {
    const GEOSGeometry* shell = GEOSGetExteriorRing_r(h, g);
    const GEOSCoordSequence* coords = shell ? GEOSGeom_getCoordSeq_r(h, shell) : nullptr;
    unsigned size = 0;
    if (!coords || !GEOSCoordSeq_getSize_r(h, coords, &size) || size < 4) return;
    for (unsigned k = 0; k < 3; ++k) {
      double x = 0, y = 0;
      GEOSCoordSeq_getXY_r(h, coords, k, &x, &y);
      out.push_back({x, y});
    }
    return;
  }
  const int count = GEOSGetNumGeometries_r(h, g);
  for (int k = 0; k < count; ++k) appendTriangles(h, GEOSGetGeometryN_r(h, g, k), out);
}

}  // namespace

std::vector<PlanePoint> triangulateArea(const std::vector<std::vector<PlanePoint>>& rings) {
  std::vector<PlanePoint> triangles;
  if (rings.empty() || rings.front().size() < 3) return triangles;
  GeosContext context;
  GEOSContextHandle_t h = context.handle;
  GEOSGeometry* shell = ringOf(h, rings.front());
  if (!shell) return triangles;
  std::vector<GEOSGeometry*> holes;
  for (std::size_t k = 1; k < rings.size(); ++k) {
    if (rings[k].size() < 3) continue;
    if (GEOSGeometry* hole = ringOf(h, rings[k])) holes.push_back(hole);
  }
  Geometry polygon(
      GEOSGeom_createPolygon_r(h, shell, holes.data(), static_cast<unsigned>(holes.size())),
      GeometryDeleter{h});
  if (!polygon) return triangles;
  // Real coasts, clipped and projected, may touch themselves: repair, then triangulate.
  Geometry valid(nullptr, GeometryDeleter{h});
  if (GEOSisValid_r(h, polygon.get()) != 1) {
    valid.reset(GEOSMakeValid_r(h, polygon.get()));
    if (!valid) return triangles;
  }
  Geometry result(GEOSConstrainedDelaunayTriangulation_r(h, valid ? valid.get() : polygon.get()),
                  GeometryDeleter{h});
  if (result) appendTriangles(h, result.get(), triangles);
  return triangles;
}

}  // namespace sharksim
