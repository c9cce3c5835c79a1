#include "core/map/OgrFeatures.h"

#include <ogr_feature.h>
#include <ogr_geometry.h>

#include <strings.h>
#include <cmath>
#include <memory>

namespace sharksim::detail {
namespace {

std::vector<LonLat> verticesOf(const OGRSimpleCurve& curve, bool ring) {
  std::vector<LonLat> out;
  out.reserve(static_cast<std::size_t>(curve.getNumPoints()));
  for (int i = 0; i < curve.getNumPoints(); ++i) {
    const LonLat p{wrapLongitude(curve.getX(i)), curve.getY(i)};
    if (!out.empty() && out.back().lon_deg == p.lon_deg && out.back().lat_deg == p.lat_deg)
      continue;
    out.push_back(p);
  }
  // Rings are stored closed; the interface keeps them open (the renderer closes them).
  if (ring && out.size() > 1 && out.front().lon_deg == out.back().lon_deg &&
      out.front().lat_deg == out.back().lat_deg) {
    out.pop_back();
  }
  return out;
}

void appendPolygon(const OGRPolygon& polygon, const std::string& label,
                   std::vector<MapFeature>& out) {
  const OGRLinearRing* outer = polygon.getExteriorRing();
  if (!outer || outer->IsEmpty()) return;
  MapFeature feature;
  feature.kind = MapFeatureKind::Area;
  feature.label = label;
  feature.parts.push_back(verticesOf(*outer, true));
  for (int i = 0; i < polygon.getNumInteriorRings(); ++i) {
    const OGRLinearRing* hole = polygon.getInteriorRing(i);
    if (hole && !hole->IsEmpty()) feature.parts.push_back(verticesOf(*hole, true));
  }
  out.push_back(std::move(feature));
}

}  // namespace

int labelFieldIndex(const OGRFeatureDefn& definition) {
  for (const char* wanted : {"name", "label", "title", "station", "receiver", "id"}) {
    for (int i = 0; i < definition.GetFieldCount(); ++i) {
      if (::strcasecmp(definition.GetFieldDefn(i)->GetNameRef(), wanted) == 0) return i;
    }
  }
  return -1;
}

double wrapLongitude(double lon_deg) {
  if (lon_deg > 180.0) return lon_deg - 360.0;
  if (lon_deg < -180.0) return lon_deg + 360.0;
  return lon_deg;
}

void appendFeatures(const OGRGeometry& geometry, const std::string& label,
                    std::vector<MapFeature>& out) {
  if (geometry.IsEmpty()) return;
  if (geometry.hasCurveGeometry()) {
    // Circular strings, compound curves, curve polygons: OGR's default step (4 degrees of arc).
    const std::unique_ptr<OGRGeometry> linear(geometry.getLinearGeometry());
    if (linear && !linear->hasCurveGeometry()) appendFeatures(*linear, label, out);
    return;
  }
  switch (wkbFlatten(geometry.getGeometryType())) {
    case wkbPoint: {
      const auto& point = *geometry.toPoint();
      out.push_back({MapFeatureKind::Point,
                     {{LonLat{wrapLongitude(point.getX()), point.getY()}}},
                     label,
                     {}});
      return;
    }
    case wkbLineString:
    case wkbLinearRing: {
      MapFeature line;
      line.kind = MapFeatureKind::Line;
      line.label = label;
      line.parts.push_back(verticesOf(*geometry.toSimpleCurve(), false));
      out.push_back(std::move(line));
      return;
    }
    case wkbPolygon:
    case wkbTriangle:
      appendPolygon(*geometry.toPolygon(), label, out);
      return;
    case wkbMultiPoint:
    case wkbMultiLineString:
    case wkbMultiPolygon:
    case wkbGeometryCollection:
      for (const OGRGeometry* part : *geometry.toGeometryCollection()) {
        if (part) appendFeatures(*part, label, out);
      }
      return;
    case wkbPolyhedralSurface:
    case wkbTIN:
      for (const OGRPolygon* face : *geometry.toPolyhedralSurface()) {
        if (face) appendPolygon(*face, label, out);
      }
      return;
    default:
      return;  // nothing else is drawn (wkbNone, unknown types)
  }
}

}  // namespace sharksim::detail
