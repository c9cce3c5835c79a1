// How the display plane of a lon/lat track maps onto the ellipsoid near a point: the linear map
// from a plane displacement to east and north metres on the ground, from the projection's own
// local scale and convergence (GeographicLib). The plane is for drawing; speeds, headings and
// turns are taken on the ground through this map (docs/algorithms.md, "Geodesic kinematics").
#pragma once

#include "core/track/GeoReference.h"

namespace sharksim {

// east = ex dx + ey dy, north = nx dx + ny dy (metres on the WGS84 ellipsoid, at the point).
struct GroundMap {
  double ex = 1.0, ey = 0.0, nx = 0.0, ny = 1.0;
  // Ground length of the plane displacement (dx, dy).
  double length_m(double dx_m, double dy_m) const;
  // Its true bearing: degrees clockwise from north, in [0, 360); 0 for no displacement.
  double azimuth_deg(double dx_m, double dy_m) const;
};

// The map at plane point (x, y) of `frame`:
// - azimuthal equidistant: exact radially (scale 1 along the geodesic from the centre), `rk` (the
//   reduced length over the distance) across it, turned by the geodesic's azimuth at the point;
// - tangent plane: the rotation from the plane's axes to the point's own east and north (the
//   meridian convergence, about 1 degree 20 km from the origin at 80 N); its scale differs from
//   1 by under 1e-5 within the 20 km the tangent plane is used for.
GroundMap groundMapAt(const GeoFrame& frame, double x_m, double y_m);

}  // namespace sharksim
