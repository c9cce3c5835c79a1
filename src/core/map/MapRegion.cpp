// mapRegionOf: the lon/lat box a track's map is read for.
#include <algorithm>
#include <cmath>
#include <limits>

#include "core/map/MapProjection.h"
#include "core/map/SphereDistance.h"

namespace sharksim {
namespace {

constexpr double kMinMarginDeg = 0.5;         // of latitude: about 55 km
constexpr double kLocalMarginLimitM = 200e3;  // the tangent plane is only good nearby
constexpr double kMetresPerDegree = 111.2e3;

// The track's own box before margins; longitudes continuous from lon_west_deg (which may be
// above 180 after the antimeridian is crossed).
struct TrackBox {
  double lon_west_deg = 0.0, lon_width_deg = 0.0;
  double lat_min_deg = 0.0, lat_max_deg = 0.0;
};

double wrap(double lon_deg) {
  while (lon_deg > 180.0) lon_deg -= 360.0;
  while (lon_deg < -180.0) lon_deg += 360.0;
  return lon_deg;
}

// The narrower of the two ways to box the longitudes: counted -180..180 (split at the
// antimeridian) or 0..360 (split at Greenwich). A track across the antimeridian is narrow the
// second way.
bool trackBox(const FixVector& fixes, TrackBox& box) {
  double min180 = 1e9, max180 = -1e9, min360 = 1e9, max360 = -1e9;
  box.lat_min_deg = 1e9;
  box.lat_max_deg = -1e9;
  bool any = false;
  for (const auto& f : fixes) {
    if (!isValidLonLat(f.lon_deg, f.lat_deg)) continue;
    any = true;
    const double lon = wrap(f.lon_deg);
    const double lon360 = lon < 0.0 ? lon + 360.0 : lon;
    min180 = std::min(min180, lon);
    max180 = std::max(max180, lon);
    min360 = std::min(min360, lon360);
    max360 = std::max(max360, lon360);
    box.lat_min_deg = std::min(box.lat_min_deg, f.lat_deg);
    box.lat_max_deg = std::max(box.lat_max_deg, f.lat_deg);
  }
  if (!any) return false;
  if (max360 - min360 < max180 - min180) {
    box.lon_west_deg = min360;
    box.lon_width_deg = max360 - min360;
  } else {
    box.lon_west_deg = min180;
    box.lon_width_deg = max180 - min180;
  }
  return true;
}

// The track's box widened by `scale` times the margins; full longitudes when it wraps the globe
// or reaches a pole (a polar cap has every longitude).
LonLatBox widened(const TrackBox& t, double lat_margin_deg, double lon_margin_deg, double scale) {
  LonLatBox box;
  box.lat_min_deg = std::max(-90.0, t.lat_min_deg - scale * lat_margin_deg);
  box.lat_max_deg = std::min(90.0, t.lat_max_deg + scale * lat_margin_deg);
  const double west = t.lon_west_deg - scale * lon_margin_deg;
  const double east = t.lon_west_deg + t.lon_width_deg + scale * lon_margin_deg;
  if (east - west >= 360.0 || box.lat_min_deg <= -90.0 || box.lat_max_deg >= 90.0) {
    box.lon_min_deg = -180.0;
    box.lon_max_deg = 180.0;
    return box;
  }
  box.lon_min_deg = wrap(west);
  box.lon_max_deg = wrap(east);
  if (box.lon_max_deg == -180.0) box.lon_max_deg = 180.0;
  if (box.lon_min_deg == 180.0) box.lon_min_deg = -180.0;
  return box;
}

bool containsLonLat(const LonLatBox& box, double lon_deg, double lat_deg) {
  if (lat_deg < box.lat_min_deg || lat_deg > box.lat_max_deg) return false;
  lon_deg = wrap(lon_deg);
  if (box.lon_min_deg <= box.lon_max_deg) {
    return lon_deg >= box.lon_min_deg && lon_deg <= box.lon_max_deg;
  }
  return lon_deg >= box.lon_min_deg || lon_deg <= box.lon_max_deg;
}

// The farthest any point of `box` lies from `centre` (on a sphere: this only sets a limit).
// Distance from a point has no maximum on the sphere but at the antipode, so the farthest point
// of a box without the antipode lies on its edges, sampled here every half degree.
double farthestFrom(const GeoOrigin& centre, const LonLatBox& box) {
  if (containsLonLat(box, centre.lon_deg + 180.0, -centre.lat_deg)) {
    return std::numeric_limits<double>::infinity();
  }
  double width = box.lon_max_deg - box.lon_min_deg;
  if (width < 0.0) width += 360.0;
  double farthest = 0.0;
  auto at = [&](double lon, double lat) {
    farthest =
        std::max(farthest, detail::sphereDistance_m(centre.lat_deg, centre.lon_deg, lat, lon));
  };
  const int lon_steps = std::max(1, static_cast<int>(std::ceil(width / 0.5)));
  const int lat_steps =
      std::max(1, static_cast<int>(std::ceil((box.lat_max_deg - box.lat_min_deg) / 0.5)));
  for (int i = 0; i <= lon_steps; ++i) {
    const double lon = box.lon_min_deg + width * i / lon_steps;
    at(lon, box.lat_min_deg);
    at(lon, box.lat_max_deg);
  }
  for (int i = 0; i <= lat_steps; ++i) {
    const double lat = box.lat_min_deg + (box.lat_max_deg - box.lat_min_deg) * i / lat_steps;
    at(box.lon_min_deg, lat);
    at(box.lon_max_deg, lat);
  }
  return farthest;
}

}  // namespace

LonLatBox mapRegionOf(const QcTable& table) {
  TrackBox track;
  if (!trackBox(table.fixes, track)) return LonLatBox{};  // no lon/lat: the whole world
  const double max_abs_lat = std::max(std::fabs(track.lat_min_deg), std::fabs(track.lat_max_deg));
  // A degree of longitude shrinks with the cosine of latitude: the least margin is about 55 km
  // east and west as well as north and south.
  const double lon_scale = 1.0 / std::max(std::cos(max_abs_lat * M_PI / 180.0), 0.01);
  // The same ground distance each way, the track's larger side: a tall track framed in a wide
  // window (the whole-track view) still has land to its sides.
  const double mid_lat = 0.5 * (track.lat_min_deg + track.lat_max_deg);
  const double side_deg =
      std::max({track.lat_max_deg - track.lat_min_deg,
                track.lon_width_deg * std::cos(mid_lat * M_PI / 180.0), kMinMarginDeg});
  double lat_margin = side_deg;
  double lon_margin = std::min(side_deg * lon_scale, 180.0);
  const GeoFrame& frame = table.geo_frame;
  if (frame.projection == GeoProjection::LocalCartesian) {
    const double limit_deg = kLocalMarginLimitM / kMetresPerDegree;
    lat_margin = std::min(lat_margin, limit_deg);
    lon_margin = std::min(lon_margin, limit_deg * lon_scale);
    return widened(track, lat_margin, lon_margin, 1.0);
  }
  // The azimuthal equidistant plane wraps round towards the antipode: the margins shrink until
  // the whole region lies within kMapRadiusM of the projection centre (none when the track itself
  // reaches further; projectLayer drops what lies beyond then).
  const LonLatBox full = widened(track, lat_margin, lon_margin, 1.0);
  if (farthestFrom(frame.centre, full) <= detail::kMapRadiusM) return full;
  double near = 0.0, far = 1.0;
  for (int i = 0; i < 24; ++i) {
    const double mid = 0.5 * (near + far);
    if (farthestFrom(frame.centre, widened(track, lat_margin, lon_margin, mid)) <=
        detail::kMapRadiusM) {
      near = mid;
    } else {
      far = mid;
    }
  }
  return widened(track, lat_margin, lon_margin, near);
}

}  // namespace sharksim
