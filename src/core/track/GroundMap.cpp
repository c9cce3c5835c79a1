#include "core/track/GroundMap.h"
#include "core/util/Angles.h"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <vector>

namespace sharksim {
namespace {
constexpr double kDegToRad = kPi / 180.0;
}

double GroundMap::length_m(double dx_m, double dy_m) const {
  return std::hypot(ex * dx_m + ey * dy_m, nx * dx_m + ny * dy_m);
}

double GroundMap::azimuth_deg(double dx_m, double dy_m) const {
  const double east = ex * dx_m + ey * dy_m, north = nx * dx_m + ny * dy_m;
  if (east == 0.0 && north == 0.0) return 0.0;
  const double a = std::atan2(east, north) / kDegToRad;
  return a < 0.0 ? a + 360.0 : a;
}

GroundMap groundMapAt(const GeoFrame& frame, double x_m, double y_m) {
  GroundMap map;
  if (frame.projection == GeoProjection::LocalCartesian) {
    // Reverse's rotation M takes the point's east-north-up to the plane's axes (v = M u); its
    // transpose takes plane displacements to the point's east and north. The point's height
    // above the ground (the plane leaves the surface) does not change the rotation.
    const GeographicLib::LocalCartesian tangent(frame.origin.lat_deg, frame.origin.lon_deg, 0.0);
    double lat, lon, h;
    std::vector<double> m(9);
    tangent.Reverse(x_m, y_m, 0.0, lat, lon, h, m);
    map.ex = m[0];
    map.ey = m[3];
    map.nx = m[1];
    map.ny = m[4];
    return map;
  }
  const double X = x_m + frame.shift_x_m, Y = y_m + frame.shift_y_m;
  const double r = std::hypot(X, Y);
  if (!(r > 1e-3)) return map;  // at the centre the projection is the identity
  const GeographicLib::AzimuthalEquidistant projection(GeographicLib::Geodesic::WGS84());
  double lat, lon, azi, rk;
  projection.Reverse(frame.centre.lat_deg, frame.centre.lon_deg, X, Y, lat, lon, azi, rk);
  // Plane: radial e_r and, a quarter turn anticlockwise, e_phi. Ground: along the geodesic from
  // the centre (bearing azi) and across it, scaled by rk.
  const double erx = X / r, ery = Y / r, epx = -ery, epy = erx;
  const double s = std::sin(azi * kDegToRad), c = std::cos(azi * kDegToRad);
  const double urE = s, urN = c, upE = -c, upN = s;
  map.ex = urE * erx + rk * upE * epx;
  map.ey = urE * ery + rk * upE * epy;
  map.nx = urN * erx + rk * upN * epx;
  map.ny = urN * ery + rk * upN * epy;
  return map;
}

}  // namespace sharksim
