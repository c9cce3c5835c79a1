// Distances on a sphere for the map's limits (internal): where a region or a vertex is "too far"
// for the projection, a sphere is precise enough and a hundred times cheaper than a geodesic.
#pragma once

#include <algorithm>
#include <cmath>

namespace sharksim::detail {

// How far from the azimuthal equidistant projection's centre the map reaches: well short of the
// antipode (20,000 km), where the plane wraps round; at 9,000 km the scale across the radius is
// 1.43 (along it, 1), so shapes there are still recognisable.
constexpr double kMapRadiusM = 9000e3;
// projectLayer keeps vertices of layers it did not clip a little beyond that, up to a quarter
// meridian; the tangent plane (within 20 km of a track) is kept to 1,000 km, where it places a
// point 4 km short of its geodesic distance.
constexpr double kAzimuthalKeepM = 10000e3;
constexpr double kTangentKeepM = 1000e3;

// Great-circle distance (haversine), metres, on the sphere of the earth's mean radius.
inline double sphereDistance_m(double lat1_deg, double lon1_deg, double lat2_deg, double lon2_deg) {
  constexpr double kRad = M_PI / 180.0;
  constexpr double kEarthRadiusM = 6371008.8;
  const double s_lat = std::sin(0.5 * (lat2_deg - lat1_deg) * kRad);
  const double s_lon = std::sin(0.5 * (lon2_deg - lon1_deg) * kRad);
  const double h =
      s_lat * s_lat + std::cos(lat1_deg * kRad) * std::cos(lat2_deg * kRad) * s_lon * s_lon;
  return 2.0 * kEarthRadiusM * std::asin(std::min(1.0, std::sqrt(h)));
}

}  // namespace sharksim::detail
