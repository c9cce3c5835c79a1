// lon/lat to local metres and geodesic distances, all through GeographicLib.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/track/Fix.h"

namespace sharksim {

struct GeoOrigin {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
};

struct GeoOptions {
  std::optional<GeoOrigin> origin;  // default: the first valid fix in time order
  // Above this distance of any fix from the origin the display frame switches from
  // LocalCartesian (tangent plane) to an azimuthal equidistant projection about the track centre.
  double local_frame_limit_m = 20000.0;
};

enum class GeoProjection { LocalCartesian, AzimuthalEquidistant };

struct GeoFrame {
  GeoProjection projection = GeoProjection::LocalCartesian;
  GeoOrigin origin;  // x = y = 0 here
  GeoOrigin centre;  // projection centre (== origin for LocalCartesian)
  // AzimuthalEquidistant: the origin's projected position, subtracted from every fix.
  double shift_x_m = 0.0;
  double shift_y_m = 0.0;
  // Some fix had a longitude above 180: the input counts 0..360, and lonLatOf answers the same
  // way, so a track across the antimeridian keeps the continuous longitudes it came with.
  bool longitudes_0_360 = false;
};

struct LonLat {
  double lon_deg = 0.0;
  double lat_deg = 0.0;
};

// Fills x_m, y_m of every valid geographic fix (z_m is left as read: -depth or 0).
// `fixes` must be in time order for the default origin to be the first fix.
GeoFrame geoReference(FixVector& fixes, const GeoOptions& options);

// The inverse of geoReference in `frame`: local x, y (on the surface; z is depth, not height)
// back to WGS84 lon/lat by GeographicLib's Reverse of the same projection. Longitudes in
// [-180, 180], or [0, 360) when the frame says so.
LonLat lonLatOf(const GeoFrame& frame, double x_m, double y_m);

// The forward map of `frame`: WGS84 lon/lat to the plane's x, y (metres), as geoReference places
// fixes. For drawing map layers and the graticule in the same plane as the track.
struct PlanePoint {
  double x_m = 0.0;
  double y_m = 0.0;
};
PlanePoint planeOf(const GeoFrame& frame, double lon_deg, double lat_deg);

// Geodesic distance on WGS84 between two valid geographic fixes, metres (horizontal only).
double geodesicDistance_m(const Fix& a, const Fix& b);

// A coordinate a fix cannot have: NaN, |lat| > 90, lon outside [-180, 360].
bool isValidLonLat(double lon_deg, double lat_deg);

}  // namespace sharksim
