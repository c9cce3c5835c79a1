#include "core/map/NaturalEarth.h"

#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

#include "core/map/GdalSupport.h"
#include "core/map/OgrFeatures.h"

namespace sharksim {
namespace {

constexpr const char* kDefaultPath = "/usr/share/qgis/resources/data/world_map.gpkg";

// A box that does not cross the antimeridian: lon_min <= lon_max.
OGRPolygon boxPolygon(const LonLatBox& box) {
  OGRLinearRing ring;
  ring.addPoint(box.lon_min_deg, box.lat_min_deg);
  ring.addPoint(box.lon_max_deg, box.lat_min_deg);
  ring.addPoint(box.lon_max_deg, box.lat_max_deg);
  ring.addPoint(box.lon_min_deg, box.lat_max_deg);
  ring.closeRings();
  OGRPolygon polygon;
  polygon.addRing(&ring);
  return polygon;
}

// A region across the antimeridian is read as its two halves, east of lon_min and west of
// lon_max: the data (like any lon/lat file) has no polygon that crosses it.
std::vector<LonLatBox> halvesOf(const LonLatBox& region) {
  LonLatBox box = region;
  box.lat_min_deg = std::max(box.lat_min_deg, -90.0);
  box.lat_max_deg = std::min(box.lat_max_deg, 90.0);
  box.lon_min_deg = std::clamp(box.lon_min_deg, -180.0, 180.0);
  box.lon_max_deg = std::clamp(box.lon_max_deg, -180.0, 180.0);
  if (box.lat_min_deg > box.lat_max_deg) return {};
  if (box.lon_min_deg <= box.lon_max_deg) return {box};
  LonLatBox east = box, west = box;
  east.lon_max_deg = 180.0;
  west.lon_min_deg = -180.0;
  return {east, west};
}

bool inside(const OGREnvelope& e, const LonLatBox& box) {
  return e.MinX >= box.lon_min_deg && e.MaxX <= box.lon_max_deg && e.MinY >= box.lat_min_deg &&
         e.MaxY <= box.lat_max_deg;
}

// The geometry's part inside `box` (GEOS, through OGR). Countries wholly inside are taken as
// they are; when GEOS refuses (an invalid polygon), the country is kept unclipped rather than
// lost: the renderer draws outside the region harmlessly.
std::unique_ptr<OGRGeometry> clipped(const OGRGeometry& geometry, const LonLatBox& box,
                                     const OGRPolygon& box_polygon) {
  OGREnvelope envelope;
  geometry.getEnvelope(&envelope);
  if (inside(envelope, box)) return std::unique_ptr<OGRGeometry>(geometry.clone());
  std::unique_ptr<OGRGeometry> part(geometry.Intersection(&box_polygon));
  if (!part) return std::unique_ptr<OGRGeometry>(geometry.clone());
  return part;
}

// QGIS cut its countries at 179.9 E and W (README_world_map.md): those cuts are not coasts. A
// coast line is split where it runs along one.
void appendCoast(const MapFeature& line, std::vector<MapFeature>& out) {
  auto on_cut = [](const LonLat& p) { return std::fabs(p.lon_deg) >= 179.89; };
  MapFeature piece{MapFeatureKind::Line, {{}}, line.label, {}};
  auto flush = [&] {
    if (piece.parts[0].size() >= 2) out.push_back(piece);
    piece.parts[0].clear();
  };
  const std::vector<LonLat>& points = line.parts.front();
  for (std::size_t k = 0; k < points.size(); ++k) {
    if (k > 0 && on_cut(points[k - 1]) && on_cut(points[k])) flush();
    piece.parts[0].push_back(points[k]);
  }
  flush();
}

}  // namespace

std::string naturalEarthPath() {
  const char* configured = std::getenv("SHARKSIM_NATURAL_EARTH");
  return configured && *configured ? configured : kDefaultPath;
}

LandResult readNaturalEarthLand(const LonLatBox& region) {
  LandResult result;
  const std::string path = naturalEarthPath();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    result.why_none = "no land: Natural Earth data not found at " + path +
                      " (install Debian's qgis-common, or set SHARKSIM_NATURAL_EARTH)";
    return result;
  }
  detail::GdalMessages messages;
  GDALDatasetUniquePtr dataset = detail::openVectorDataset(path);
  if (!dataset) {
    result.why_none = "no land: cannot read " + path + ": " +
                      messages.reason("no GDAL vector driver recognises it");
    return result;
  }
  // QGIS's world_map.gpkg keeps the countries beside provinces and borders; a file of one's own
  // (ne_10m_land.shp, ...) is read from its first layer.
  OGRLayer* layer = dataset->GetLayerByName("countries");
  if (!layer && dataset->GetLayerCount() > 0) layer = dataset->GetLayer(0);
  if (!layer) {
    result.why_none = "no land: " + path + " has no layer to read";
    return result;
  }
  MapLayer land;
  land.name = "land";
  land.source = path;
  const int label_field = detail::labelFieldIndex(*layer->GetLayerDefn());
  std::vector<MapFeature> parts;
  for (const LonLatBox& box : halvesOf(region)) {
    const OGRPolygon box_polygon = boxPolygon(box);
    layer->SetSpatialFilterRect(box.lon_min_deg, box.lat_min_deg, box.lon_max_deg, box.lat_max_deg);
    layer->ResetReading();
    while (OGRFeatureUniquePtr feature{layer->GetNextFeature()}) {
      const OGRGeometry* geometry = feature->GetGeometryRef();
      if (!geometry || geometry->IsEmpty()) continue;
      const std::unique_ptr<OGRGeometry> inside = clipped(*geometry, box, box_polygon);
      const std::string label = label_field >= 0 && feature->IsFieldSetAndNotNull(label_field)
                                    ? feature->GetFieldAsString(label_field)
                                    : std::string();
      parts.clear();
      detail::appendFeatures(*inside, label, parts);
      // A country touching the box's edge leaves points and lines in the intersection: not land.
      for (MapFeature& part : parts) {
        if (part.kind == MapFeatureKind::Area) land.features.push_back(std::move(part));
      }
      // The coast (and borders) as lines: the country's own boundary inside the box, so the
      // box's edges, where clipping cut the country, are filled but never drawn as a coast.
      if (const std::unique_ptr<OGRGeometry> boundary{geometry->Boundary()}) {
        const std::unique_ptr<OGRGeometry> coast = clipped(*boundary, box, box_polygon);
        parts.clear();
        detail::appendFeatures(*coast, label, parts);
        for (MapFeature& part : parts) {
          if (part.kind == MapFeatureKind::Line) appendCoast(part, land.features);
        }
      }
    }
  }
  layer->SetSpatialFilter(nullptr);
  if (messages.failed() && land.features.empty()) {
    result.why_none = "no land: cannot read " + path + ": " + messages.reason("");
    return result;
  }
  result.land = std::move(land);
  return result;
}

const char* naturalEarthAttribution() {
  return "Land: Natural Earth 1:10m Admin 0 countries (public domain), naturalearthdata.com, as "
         "packaged in QGIS's world_map.gpkg";
}

}  // namespace sharksim
