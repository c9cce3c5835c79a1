// lonLatOf, the inverse of geo-referencing: real fixes go lon/lat -> x, y -> lon/lat and come back
// within 1e-9 degrees (0.1 mm) in both projections.
#include <gtest/gtest.h>

#include <cmath>

#include "TestFiles.h"
#include "core/track/GeoReference.h"
#include "core/track/TrackReader.h"

namespace sharksim {
namespace {

using testing::dataFile;

constexpr double kToleranceDeg = 1e-9;

// Longitudes are compared round the circle: -180 and 180 are the same meridian.
double longitudeDifference_deg(double a, double b) {
  return std::fabs(std::remainder(a - b, 360.0));
}

struct RoundTrip {
  GeoProjection projection = GeoProjection::LocalCartesian;
  std::size_t fixes = 0;
  double worst_lon_deg = 0.0;
  double worst_lat_deg = 0.0;
  double worst_plane_m = 0.0;  // planeOf against geoReference
  double widest_m = 0.0;       // farthest fix from the origin, to show the test covered distance
};

RoundTrip roundTrip(FixVector fixes, const GeoOptions& options) {
  const GeoFrame frame = geoReference(fixes, options);
  RoundTrip r;
  r.projection = frame.projection;
  for (const Fix& f : fixes) {
    if (!isValidLonLat(f.lon_deg, f.lat_deg)) continue;
    const LonLat back = lonLatOf(frame, f.x_m, f.y_m);
    // planeOf, the forward map map layers use, puts the fix where geo-referencing did.
    const PlanePoint again = planeOf(frame, f.lon_deg, f.lat_deg);
    r.worst_plane_m = std::max(r.worst_plane_m, std::hypot(again.x_m - f.x_m, again.y_m - f.y_m));
    r.worst_lon_deg = std::max(r.worst_lon_deg, longitudeDifference_deg(back.lon_deg, f.lon_deg));
    r.worst_lat_deg = std::max(r.worst_lat_deg, std::fabs(back.lat_deg - f.lat_deg));
    r.widest_m = std::max(r.widest_m, std::hypot(f.x_m, f.y_m));
    ++r.fixes;
  }
  return r;
}

// Every individual of a file, in the projection geo-referencing picks (azimuthal equidistant
// for these wide tracks) and in a tangent plane forced over the whole track (the limit raised),
// so both inverses see real fixes hundreds of kilometres from the origin.
void expectRoundTrips(const std::string& name, std::size_t min_individuals) {
  const TrackFile file = readTrackFile(dataFile(name));
  ASSERT_GE(file.individuals.size(), min_individuals);
  GeoOptions tangent_everywhere;
  tangent_everywhere.local_frame_limit_m = 1e9;
  std::size_t fixes = 0, azimuthal = 0;
  double widest_m = 0.0;
  for (const Track& track : file.individuals) {
    for (const GeoOptions& options : {GeoOptions{}, tangent_everywhere}) {
      const RoundTrip r = roundTrip(track.fixes, options);
      EXPECT_LT(r.worst_lon_deg, kToleranceDeg) << track.individual;
      EXPECT_LT(r.worst_lat_deg, kToleranceDeg) << track.individual;
      EXPECT_LT(r.worst_plane_m, 1e-6) << track.individual;
      fixes += r.fixes;
      azimuthal += r.projection == GeoProjection::AzimuthalEquidistant;
      widest_m = std::max(widest_m, r.widest_m);
    }
  }
  EXPECT_EQ(fixes, 2 * static_cast<std::size_t>(file.rows_read));  // every fix, twice
  EXPECT_GE(azimuthal, file.individuals.size() * 9 / 10);
  EXPECT_GT(widest_m, 500e3);
}

TEST(GeoInverse, BeardedSealFixesComeBack) {
  expectRoundTrips("bearded_seal_argos_alaska.csv", 3);
}

TEST(GeoInverse, StormFixesComeBack) {
  expectRoundTrips("atlantic_storm_tracks_hurdat2.csv", 100);
}

TEST(GeoInverse, SealFixesNearTheFirstUseTheTangentPlane) {
  // The seal's first fixes within 20 km: the frame geo-referencing picks on its own for them.
  const TrackFile file = readTrackFile(dataFile("bearded_seal_argos_alaska.csv"));
  FixVector near;
  const Fix& first = file.individuals[0].fixes[0];
  for (const Fix& f : file.individuals[0].fixes) {
    if (geodesicDistance_m(first, f) < 15e3) near.push_back(f);
  }
  ASSERT_GT(near.size(), 50u);
  const RoundTrip r = roundTrip(near, {});
  EXPECT_EQ(r.projection, GeoProjection::LocalCartesian);
  EXPECT_GT(r.widest_m, 5e3);
  EXPECT_LT(r.worst_lon_deg, kToleranceDeg);
  EXPECT_LT(r.worst_lat_deg, kToleranceDeg);
}

TEST(GeoInverse, TangentPlaneIsNotJustItsOwnReverseAtZeroHeight) {
  // 15 km north of the origin the plane lies 18 m above the ground; reversing (x, y, 0) alone
  // would land about 4e-7 degrees off. The inverse must find the ground point itself.
  FixVector fixes(2);
  fixes[0].lon_deg = -163.03;
  fixes[0].lat_deg = 66.7;
  fixes[1].lon_deg = -163.03;
  fixes[1].lat_deg = 66.835;
  const GeoFrame frame = geoReference(fixes, {});
  ASSERT_EQ(frame.projection, GeoProjection::LocalCartesian);
  const LonLat back = lonLatOf(frame, fixes[1].x_m, fixes[1].y_m);
  EXPECT_NEAR(back.lat_deg, 66.835, kToleranceDeg);
  EXPECT_NEAR(back.lon_deg, -163.03, kToleranceDeg);
  const LonLat origin = lonLatOf(frame, 0.0, 0.0);
  EXPECT_NEAR(origin.lat_deg, 66.7, kToleranceDeg);
  EXPECT_NEAR(origin.lon_deg, -163.03, kToleranceDeg);
}

TEST(GeoInverse, LongitudesKeepTheInputsConvention) {
  // Across the antimeridian: written 0..360 the track comes back 0..360, written -180..180 it
  // comes back so.
  FixVector east;
  for (double lon = 170.0; lon <= 190.0; lon += 5.0) {
    Fix f;
    f.lon_deg = lon;
    f.lat_deg = 60.0;
    east.push_back(f);
  }
  FixVector signed_lon = east;
  for (Fix& f : signed_lon) f.lon_deg = f.lon_deg > 180.0 ? f.lon_deg - 360.0 : f.lon_deg;
  const GeoFrame east_frame = geoReference(east, {});
  const GeoFrame signed_frame = geoReference(signed_lon, {});
  EXPECT_TRUE(east_frame.longitudes_0_360);
  EXPECT_FALSE(signed_frame.longitudes_0_360);
  EXPECT_EQ(east_frame.projection, GeoProjection::AzimuthalEquidistant);
  for (std::size_t i = 0; i < east.size(); ++i) {
    EXPECT_NEAR(lonLatOf(east_frame, east[i].x_m, east[i].y_m).lon_deg, east[i].lon_deg,
                kToleranceDeg);
    // 180 and -180 are the same meridian: either is right in this convention.
    const double back_deg = lonLatOf(signed_frame, signed_lon[i].x_m, signed_lon[i].y_m).lon_deg;
    EXPECT_LT(back_deg, 180.0 + kToleranceDeg);
    EXPECT_LT(longitudeDifference_deg(back_deg, signed_lon[i].lon_deg), kToleranceDeg);
  }
}

}  // namespace
}  // namespace sharksim
