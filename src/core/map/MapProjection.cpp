// projectLayer: lon/lat map layers into the plane a track is drawn in.
#include "core/map/MapProjection.h"

#include <algorithm>
#include <cmath>

#include "core/map/AreaTriangles.h"
#include "core/map/SphereDistance.h"

namespace sharksim {
namespace {

constexpr double kEdgeEpsDeg = 1e-9;  // vertices on the region's edge (clipped land) are inside
constexpr long kMaxStepsPerEdge = 100000;

double wrap(double lon_deg) {
  while (lon_deg > 180.0) lon_deg -= 360.0;
  while (lon_deg < -180.0) lon_deg += 360.0;
  return lon_deg;
}

// The short way round in longitude: an edge from 179 to -179 is 2 degrees long, not 358.
double lonStep(double from_deg, double to_deg) {
  double d = to_deg - from_deg;
  while (d > 180.0) d -= 360.0;
  while (d < -180.0) d += 360.0;
  return d;
}

// Whether a part's lon/lat box (longitudes followed continuously along it) meets the region.
bool meetsRegion(const std::vector<LonLat>& part, const LonLatBox& region) {
  if (part.empty()) return false;
  double lon = part.front().lon_deg, lon_lo = lon, lon_hi = lon;
  double lat_lo = part.front().lat_deg, lat_hi = lat_lo;
  for (std::size_t i = 1; i < part.size(); ++i) {
    lon += lonStep(part[i - 1].lon_deg, part[i].lon_deg);
    lon_lo = std::min(lon_lo, lon);
    lon_hi = std::max(lon_hi, lon);
    lat_lo = std::min(lat_lo, part[i].lat_deg);
    lat_hi = std::max(lat_hi, part[i].lat_deg);
  }
  if (lat_hi < region.lat_min_deg - kEdgeEpsDeg || lat_lo > region.lat_max_deg + kEdgeEpsDeg) {
    return false;
  }
  if (lon_hi - lon_lo >= 360.0) return true;
  const double west = region.lon_min_deg - kEdgeEpsDeg;
  double east = region.lon_max_deg + kEdgeEpsDeg;
  if (region.lon_min_deg > region.lon_max_deg) east += 360.0;
  for (int turn = -2; turn <= 2; ++turn) {
    if (lon_hi + 360.0 * turn >= west && lon_lo + 360.0 * turn <= east) return true;
  }
  return false;
}

// The part with every edge longer than max_edge_deg split evenly in lon/lat; rings get their
// closing edge split too (without repeating the first vertex).
std::vector<LonLat> densified(const std::vector<LonLat>& part, bool ring, double max_edge_deg) {
  if (part.size() < 2 || !(max_edge_deg > 0.0)) return part;
  std::vector<LonLat> out;
  out.reserve(part.size());
  const std::size_t edges = ring ? part.size() : part.size() - 1;
  for (std::size_t i = 0; i < edges; ++i) {
    const LonLat& a = part[i];
    const LonLat& b = part[(i + 1) % part.size()];
    out.push_back(a);
    const double d_lon = lonStep(a.lon_deg, b.lon_deg);
    const double d_lat = b.lat_deg - a.lat_deg;
    const long steps = std::min<long>(
        kMaxStepsPerEdge, static_cast<long>(std::ceil(std::hypot(d_lon, d_lat) / max_edge_deg)));
    for (long k = 1; k < steps; ++k) {
      const double f = static_cast<double>(k) / static_cast<double>(steps);
      out.push_back({wrap(a.lon_deg + f * d_lon), a.lat_deg + f * d_lat});
    }
  }
  if (!ring) out.push_back(part.back());
  return out;
}

// The frame's plane is only faithful so far from its centre (SphereDistance.h).
double keepDistance_m(const GeoFrame& frame) {
  return frame.projection == GeoProjection::LocalCartesian ? detail::kTangentKeepM
                                                           : detail::kAzimuthalKeepM;
}

}  // namespace

PlaneLayer projectLayer(const MapLayer& layer, const GeoFrame& frame, const LonLatBox& region,
                        double max_edge_deg) {
  PlaneLayer out;
  out.name = layer.name;
  out.source = layer.source;
  const double keep_m = keepDistance_m(frame);
  auto near = [&](const LonLat& p) {
    return detail::sphereDistance_m(frame.centre.lat_deg, frame.centre.lon_deg, p.lat_deg,
                                    p.lon_deg) <= keep_m;
  };
  auto plane = [&](const LonLat& p) { return planeOf(frame, p.lon_deg, p.lat_deg); };
  for (const MapFeature& feature : layer.features) {
    if (feature.parts.empty() || feature.parts.front().empty()) continue;
    // Holes lie inside the outer ring: the outer ring (or the line, the point) decides.
    if (!meetsRegion(feature.parts.front(), region)) continue;
    PlaneFeature projected;
    projected.kind = feature.kind;
    projected.label = feature.label;
    switch (feature.kind) {
      case MapFeatureKind::Point: {
        const LonLat& p = feature.parts.front().front();
        if (near(p)) {
          projected.parts = {{plane(p)}};
          out.features.push_back(std::move(projected));
        }
        break;
      }
      case MapFeatureKind::Line: {
        // A line is cut where it leaves the plane's faithful disc; each piece is its own feature.
        std::vector<PlanePoint> run;
        auto flush = [&] {
          if (run.size() >= 2)
            out.features.push_back({MapFeatureKind::Line, {run}, feature.label, {}});
          run.clear();
        };
        for (const LonLat& p : densified(feature.parts.front(), false, max_edge_deg)) {
          if (near(p)) {
            run.push_back(plane(p));
          } else {
            flush();
          }
        }
        flush();
        break;
      }
      case MapFeatureKind::Area: {
        // An area reaching beyond the faithful disc is dropped whole: cutting it there would need
        // polygon clipping in the plane. Land is clipped to the region before it comes here.
        bool keep = true;
        for (std::size_t k = 0; k < feature.parts.size() && keep; ++k) {
          if (feature.parts[k].size() < 3) {
            if (k == 0) keep = false;  // no outer ring, no area; a degenerate hole is skipped
            continue;
          }
          std::vector<PlanePoint> ring;
          for (const LonLat& p : densified(feature.parts[k], true, max_edge_deg)) {
            if (!near(p)) {
              keep = false;
              break;
            }
            ring.push_back(plane(p));
          }
          if (keep) projected.parts.push_back(std::move(ring));
        }
        if (keep) {
          projected.triangles = triangulateArea(projected.parts);
          out.features.push_back(std::move(projected));
        }
        break;
      }
    }
  }
  return out;
}

}  // namespace sharksim
