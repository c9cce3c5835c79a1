#include <gtest/gtest.h>

#include <cmath>

#include "core/track/GeoReference.h"

namespace sharksim {
namespace {

Fix lonLat(double lon, double lat) {
  Fix f;
  f.lon_deg = lon;
  f.lat_deg = lat;
  return f;
}

// Reference distances from Karney's independent Python implementation (python3-geographiclib
// 1.52, Geodesic.WGS84.Inverse), stored here as fixtures.
TEST(GeoReference, GeodesicDistanceMatchesGeographicLibReference) {
  EXPECT_NEAR(geodesicDistance_m(lonLat(-73.8, 40.6), lonLat(-0.5, 51.6)), 5551759.4003187, 1e-6);
  EXPECT_NEAR(geodesicDistance_m(lonLat(-163.03, 66.7), lonLat(-163.064, 66.712)), 2010.8973984,
              1e-6);
}

TEST(GeoReference, AntimeridianIsShortNotAroundTheWorld) {
  EXPECT_NEAR(geodesicDistance_m(lonLat(179.99, 0.0), lonLat(-179.99, 0.0)), 2226.3898159, 1e-6);
  FixVector fixes{lonLat(179.99, 0.0), lonLat(-179.99, 0.0)};
  geoReference(fixes, {});
  EXPECT_NEAR(fixes[1].x_m, 2226.39, 0.5);  // east, across the line, not 40,000 km west
  EXPECT_NEAR(fixes[1].y_m, 0.0, 0.01);
}

TEST(GeoReference, NearThePole) {
  EXPECT_NEAR(geodesicDistance_m(lonLat(0.0, 89.99), lonLat(180.0, 89.99)), 2233.8795910, 1e-6);
  FixVector fixes{lonLat(0.0, 89.99), lonLat(180.0, 89.99)};
  geoReference(fixes, {});
  EXPECT_NEAR(std::hypot(fixes[1].x_m, fixes[1].y_m), 2233.88, 0.5);
}

TEST(GeoReference, LocalFrameIsEastNorthAtTheFirstFix) {
  // Points 1000 m north and 1000 m east of the origin by GeographicLib's Direct problem
  // (reference values from python3-geographiclib).
  FixVector fixes{lonLat(-163.03, 66.7), lonLat(-163.03, 66.7089671932213),
                  lonLat(-163.00735342068702, 66.69999837235169)};
  const GeoFrame frame = geoReference(fixes, {});
  EXPECT_EQ(frame.projection, GeoProjection::LocalCartesian);
  EXPECT_DOUBLE_EQ(fixes[0].x_m, 0.0);
  EXPECT_DOUBLE_EQ(fixes[0].y_m, 0.0);
  EXPECT_NEAR(fixes[1].x_m, 0.0, 1e-6);
  EXPECT_NEAR(fixes[1].y_m, 1000.0, 0.01);
  EXPECT_NEAR(fixes[2].x_m, 1000.0, 0.01);
  EXPECT_NEAR(fixes[2].y_m, 0.0, 0.2);  // the tangent plane drops away from the parallel
}

TEST(GeoReference, UserOriginAndInvalidFixesSkipped) {
  FixVector fixes{lonLat(NAN, 10.0), lonLat(10.0, 50.0)};
  GeoOptions options;
  options.origin = GeoOrigin{50.0, 10.0};
  const GeoFrame frame = geoReference(fixes, options);
  EXPECT_DOUBLE_EQ(frame.origin.lat_deg, 50.0);
  EXPECT_NEAR(fixes[1].x_m, 0.0, 1e-9);
  EXPECT_NEAR(fixes[1].y_m, 0.0, 1e-9);
}

TEST(GeoReference, WideTrackUsesAzimuthalEquidistantAboutItsCentre) {
  // 2000 km of longitude along 60 N, centred on the antimeridian.
  FixVector fixes;
  for (double lon = 162.0; lon <= 198.0; lon += 2.0)
    fixes.push_back(lonLat(lon > 180 ? lon - 360 : lon, 60.0));
  const GeoFrame frame = geoReference(fixes, {});
  EXPECT_EQ(frame.projection, GeoProjection::AzimuthalEquidistant);
  EXPECT_NEAR(std::fabs(frame.centre.lon_deg), 180.0, 1e-6);
  EXPECT_DOUBLE_EQ(fixes[0].x_m, 0.0);  // origin still at the first fix
  // Monotonic eastward, and distances between neighbours close to geodesic ones.
  for (std::size_t i = 1; i < fixes.size(); ++i) {
    EXPECT_GT(fixes[i].x_m, fixes[i - 1].x_m);
    const double projected =
        std::hypot(fixes[i].x_m - fixes[i - 1].x_m, fixes[i].y_m - fixes[i - 1].y_m);
    EXPECT_NEAR(projected / geodesicDistance_m(fixes[i - 1], fixes[i]), 1.0, 0.01);
  }
}

TEST(GeoReference, ValidRanges) {
  EXPECT_TRUE(isValidLonLat(-180.0, -90.0));
  EXPECT_TRUE(isValidLonLat(359.9, 90.0));
  EXPECT_FALSE(isValidLonLat(0.0, 90.01));
  EXPECT_FALSE(isValidLonLat(-180.01, 0.0));
  EXPECT_FALSE(isValidLonLat(360.01, 0.0));
  EXPECT_FALSE(isValidLonLat(NAN, 0.0));
}

}  // namespace
}  // namespace sharksim
