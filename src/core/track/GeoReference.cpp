#include "core/track/GeoReference.h"

#include <GeographicLib/AzimuthalEquidistant.hpp>
#include <GeographicLib/Geocentric.hpp>
#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/LocalCartesian.hpp>

#include <cmath>
#include <vector>

namespace sharksim {
namespace {

// Centre of the track: mean of the fixes' earth-centred unit vectors, so a track across the
// antimeridian is centred on it rather than on the far side of the globe.
GeoOrigin trackCentre(const FixVector& fixes) {
  const auto& earth = GeographicLib::Geocentric::WGS84();
  double sx = 0, sy = 0, sz = 0;
  for (const auto& f : fixes) {
    if (!isValidLonLat(f.lon_deg, f.lat_deg)) continue;
    double x, y, z;
    earth.Forward(f.lat_deg, f.lon_deg, 0.0, x, y, z);
    sx += x;
    sy += y;
    sz += z;
  }
  double lat, lon, h;
  earth.Reverse(sx, sy, sz, lat, lon, h);
  return {lat, lon};
}

// The azimuthal equidistant plane of a wide track: about the frame's centre, shifted so the
// origin sits at (0, 0). Built once per track, not once per fix (it copies the ellipsoid's
// series coefficients).
class AzimuthalPlane {
 public:
  explicit AzimuthalPlane(const GeoFrame& frame)
      : frame_(frame), projection_(GeographicLib::Geodesic::WGS84()) {}
  PlanePoint forward(double lon_deg, double lat_deg) const {
    PlanePoint p;
    double azi, rk;
    projection_.Forward(frame_.centre.lat_deg, frame_.centre.lon_deg, lat_deg, lon_deg, p.x_m,
                        p.y_m, azi, rk);
    p.x_m -= frame_.shift_x_m;
    p.y_m -= frame_.shift_y_m;
    return p;
  }

 private:
  const GeoFrame& frame_;
  GeographicLib::AzimuthalEquidistant projection_;
};

}  // namespace

bool isValidLonLat(double lon_deg, double lat_deg) {
  return std::isfinite(lon_deg) && std::isfinite(lat_deg) && lat_deg >= -90.0 && lat_deg <= 90.0 &&
         lon_deg >= -180.0 && lon_deg <= 360.0;
}

double geodesicDistance_m(const Fix& a, const Fix& b) {
  double s12 = 0.0;
  GeographicLib::Geodesic::WGS84().Inverse(a.lat_deg, a.lon_deg, b.lat_deg, b.lon_deg, s12);
  return s12;
}

GeoFrame geoReference(FixVector& fixes, const GeoOptions& options) {
  GeoFrame frame;
  const Fix* first = nullptr;
  for (const Fix& fix : fixes) {
    if (isValidLonLat(fix.lon_deg, fix.lat_deg)) {
      first = &fix;
      break;
    }
  }
  if (options.origin) {
    frame.origin = *options.origin;
  } else if (first) {
    frame.origin = {first->lat_deg, first->lon_deg};
  } else {
    return frame;  // nothing valid to place
  }
  frame.centre = frame.origin;
  // The tangent plane is exact near its origin; z (the drop of the earth's curvature) is
  // discarded so a wide track stays flat at the surface and z keeps meaning -depth.
  GeographicLib::LocalCartesian tangent(frame.origin.lat_deg, frame.origin.lon_deg, 0.0);
  double max_distance_m = 0.0;
  for (auto& f : fixes) {
    if (!isValidLonLat(f.lon_deg, f.lat_deg)) continue;
    double z_unused;
    tangent.Forward(f.lat_deg, f.lon_deg, 0.0, f.x_m, f.y_m, z_unused);
    max_distance_m = std::max(max_distance_m, std::hypot(f.x_m, f.y_m));
    if (f.lon_deg > 180.0) frame.longitudes_0_360 = true;
  }
  if (max_distance_m <= options.local_frame_limit_m) return frame;

  // Too wide for a tangent plane: distances from the centre are exact in an azimuthal equidistant
  // projection, and shape distortion stays small within a few thousand km of it.
  frame.projection = GeoProjection::AzimuthalEquidistant;
  frame.centre = trackCentre(fixes);
  // The origin keeps plane coordinates (0, 0): the shift is the origin's place about the centre
  // (the plane reads the shift at each call, so it is 0 for this one).
  const AzimuthalPlane plane(frame);
  const PlanePoint origin = plane.forward(frame.origin.lon_deg, frame.origin.lat_deg);
  frame.shift_x_m = origin.x_m;
  frame.shift_y_m = origin.y_m;
  for (auto& f : fixes) {
    if (!isValidLonLat(f.lon_deg, f.lat_deg)) continue;
    const PlanePoint p = plane.forward(f.lon_deg, f.lat_deg);
    f.x_m = p.x_m;
    f.y_m = p.y_m;
  }
  return frame;
}

PlanePoint planeOf(const GeoFrame& frame, double lon_deg, double lat_deg) {
  PlanePoint p;
  if (frame.projection == GeoProjection::LocalCartesian) {
    const GeographicLib::LocalCartesian tangent(frame.origin.lat_deg, frame.origin.lon_deg, 0.0);
    double z_unused;
    tangent.Forward(lat_deg, lon_deg, 0.0, p.x_m, p.y_m, z_unused);
    return p;
  }
  return AzimuthalPlane(frame).forward(lon_deg, lat_deg);
}

LonLat lonLatOf(const GeoFrame& frame, double x_m, double y_m) {
  LonLat p;
  if (frame.projection == GeoProjection::LocalCartesian) {
    // Forward dropped the tangent plane's z (the surface falls away below the plane), so the
    // point is where the plane's vertical through (x, y) meets the ellipsoid: Newton on z until
    // Reverse puts it at height 0. dh/dz is the z part of the point's own up vector in the
    // plane's frame (M[8]); within 20 km it is 1 - 5e-6, and two or three steps reach a
    // micrometre (1e-11 degrees).
    const GeographicLib::LocalCartesian tangent(frame.origin.lat_deg, frame.origin.lon_deg, 0.0);
    std::vector<double> rotation(9);
    double z_m = 0.0, h_m = 0.0;
    for (int k = 0; k < 8; ++k) {
      tangent.Reverse(x_m, y_m, z_m, p.lat_deg, p.lon_deg, h_m, rotation);
      if (std::fabs(h_m) < 1e-6) break;
      z_m -= h_m / rotation[8];
    }
  } else {
    const GeographicLib::AzimuthalEquidistant projection(GeographicLib::Geodesic::WGS84());
    double azi, rk;
    projection.Reverse(frame.centre.lat_deg, frame.centre.lon_deg, x_m + frame.shift_x_m,
                       y_m + frame.shift_y_m, p.lat_deg, p.lon_deg, azi, rk);
  }
  if (frame.longitudes_0_360 && p.lon_deg < 0.0) p.lon_deg += 360.0;
  return p;
}

}  // namespace sharksim
