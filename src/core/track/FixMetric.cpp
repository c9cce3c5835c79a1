#include "core/track/FixMetric.h"

#include <GeographicLib/Geodesic.hpp>

#include <cmath>

namespace sharksim::detail {

double FixMetric::distance_m(const Fix& a, const Fix& b) const {
  const double dz = a.z_m - b.z_m;
  if (geographic_) {
    double s12 = 0.0;
    GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12);
    return dz == 0.0 ? s12 : std::hypot(s12, dz);
  }
  const double dx = a.x_m - b.x_m, dy = a.y_m - b.y_m;
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

double FixMetric::angleAt_deg(const Fix& at, const Fix& p, const Fix& n) const {
  double azimuth_p, azimuth_n;
  if (geographic_) {
    // Forward azimuths at `at` of the geodesics to each neighbour: right at any latitude.
    const auto& g = GeographicLib::Geodesic::WGS84();
    double s, azi2;
    g.Inverse(at.lat_deg, at.lon_deg, p.lat_deg, p.lon_deg, s, azimuth_p, azi2);
    g.Inverse(at.lat_deg, at.lon_deg, n.lat_deg, n.lon_deg, s, azimuth_n, azi2);
  } else {
    azimuth_p = std::atan2(p.x_m - at.x_m, p.y_m - at.y_m) * 180.0 / M_PI;
    azimuth_n = std::atan2(n.x_m - at.x_m, n.y_m - at.y_m) * 180.0 / M_PI;
  }
  double diff = std::fabs(azimuth_p - azimuth_n);
  diff = std::fmod(diff, 360.0);
  return diff > 180.0 ? 360.0 - diff : diff;
}

}  // namespace sharksim::detail
