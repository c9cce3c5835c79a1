// mapRegionOf: the track's box, its margins, the antimeridian, the poles and the frame's limits.
#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>

#include <cmath>

#include "MapTracks.h"
#include "core/map/MapProjection.h"

namespace sharksim {
namespace {

using testing::lonLatTable;

constexpr double kDeg = M_PI / 180.0;

TEST(MapRegion, SmallTrackGetsHalfADegreeEachWay) {
  // A leopard shark off Monterey: 5 km across, a tangent-plane frame.
  const QcTable t = lonLatTable({{-121.9, 36.6}, {-121.85, 36.62}, {-121.88, 36.65}});
  ASSERT_EQ(t.geo_frame.projection, GeoProjection::LocalCartesian);
  const LonLatBox r = mapRegionOf(t);
  const double lon_margin = 0.5 / std::cos(36.65 * kDeg);  // also about 55 km east and west
  EXPECT_NEAR(r.lat_min_deg, 36.1, 1e-12);
  EXPECT_NEAR(r.lat_max_deg, 37.15, 1e-12);
  EXPECT_NEAR(r.lon_min_deg, -121.9 - lon_margin, 1e-12);
  EXPECT_NEAR(r.lon_max_deg, -121.85 + lon_margin, 1e-12);
}

TEST(MapRegion, TangentPlaneRegionStaysWithin200Km) {
  // A 10-degree track forced into the tangent plane: its margins stop at 200 km.
  GeoOptions forced;
  forced.local_frame_limit_m = 1e9;
  const QcTable t = lonLatTable({{10.0, 40.0}, {20.0, 50.0}}, forced);
  ASSERT_EQ(t.geo_frame.projection, GeoProjection::LocalCartesian);
  const LonLatBox r = mapRegionOf(t);
  const double lat_margin = 200e3 / 111.2e3;
  EXPECT_NEAR(r.lat_min_deg, 40.0 - lat_margin, 1e-12);
  EXPECT_NEAR(r.lat_max_deg, 50.0 + lat_margin, 1e-12);
  EXPECT_NEAR(r.lon_min_deg, 10.0 - lat_margin / std::cos(50.0 * kDeg), 1e-12);
  EXPECT_NEAR(r.lon_max_deg, 20.0 + lat_margin / std::cos(50.0 * kDeg), 1e-12);
}

TEST(MapRegion, TheSealsOwnSizeEachWayAcrossTheAntimeridian) {
  const QcTable t = testing::sealTable(0);
  ASSERT_EQ(t.geo_frame.projection, GeoProjection::AzimuthalEquidistant);
  double lat_lo = 90, lat_hi = -90, lon_lo = 180, lon_hi = -180;  // the seal stays west of 180
  for (std::size_t i = 0; i < t.size(); ++i) {
    const Fix& f = t.fixes[i];
    if (!isValidLonLat(f.lon_deg, f.lat_deg)) continue;
    lat_lo = std::min(lat_lo, f.lat_deg);
    lat_hi = std::max(lat_hi, f.lat_deg);
    lon_lo = std::min(lon_lo, f.lon_deg);
    lon_hi = std::max(lon_hi, f.lon_deg);
  }
  const LonLatBox r = mapRegionOf(t);
  const double lat_span = lat_hi - lat_lo, lon_span = lon_hi - lon_lo;
  EXPECT_GT(lat_span, 0.5);
  // The same ground distance each way, the track's larger side (here north-south), in degrees
  // of longitude at its highest latitude.
  ASSERT_GT(lat_span, lon_span * std::cos(0.5 * (lat_lo + lat_hi) * kDeg));
  const double lon_margin = lat_span / std::cos(lat_hi * kDeg);
  EXPECT_NEAR(r.lat_min_deg, lat_lo - lat_span, 1e-9);
  EXPECT_NEAR(r.lat_max_deg, lat_hi + lat_span, 1e-9);
  // Its western margin reaches past 180 W: the region crosses the antimeridian.
  ASSERT_LT(lon_lo - lon_margin, -180.0);
  EXPECT_NEAR(r.lon_min_deg, lon_lo - lon_margin + 360.0, 1e-9);
  EXPECT_NEAR(r.lon_max_deg, lon_hi + lon_margin, 1e-9);
  EXPECT_GT(r.lon_min_deg, r.lon_max_deg);
}

TEST(MapRegion, TrackAcrossTheAntimeridian) {
  // 179.5 E, 179.8 W and 180.3 (counted 0..360): 0.8 degrees wide, not 359.3.
  const QcTable t = lonLatTable({{179.5, 10.0}, {-179.8, 10.2}, {180.3, 10.4}});
  const LonLatBox r = mapRegionOf(t);
  // Its larger side is east-west: 0.8 degrees of longitude at 10.2 N, the margin every way.
  const double side = 0.8 * std::cos(10.2 * kDeg), lon_margin = side / std::cos(10.4 * kDeg);
  EXPECT_NEAR(r.lon_min_deg, 179.5 - lon_margin, 1e-9);
  EXPECT_NEAR(r.lon_max_deg, -179.7 + lon_margin, 1e-9);
  EXPECT_NEAR(r.lat_min_deg, 10.0 - side, 1e-9);
  EXPECT_NEAR(r.lat_max_deg, 10.4 + side, 1e-9);
}

TEST(MapRegion, NearAPoleEveryLongitude) {
  const QcTable t = lonLatTable({{0.0, 88.0}, {90.0, 89.5}});
  const LonLatBox r = mapRegionOf(t);
  EXPECT_DOUBLE_EQ(r.lon_min_deg, -180.0);
  EXPECT_DOUBLE_EQ(r.lon_max_deg, 180.0);
  EXPECT_DOUBLE_EQ(r.lat_max_deg, 90.0);
  // Its larger side: 90 degrees of longitude at 88.75 N, about 218 km.
  EXPECT_NEAR(r.lat_min_deg, 88.0 - 90.0 * std::cos(88.75 * kDeg), 1e-9);
}

TEST(MapRegion, NoLonLatMeansTheWholeWorld) {
  QcTable t;
  t.fixes.push_back(Fix{});  // NaN lon/lat: a local-metres track
  const LonLatBox r = mapRegionOf(t);
  EXPECT_DOUBLE_EQ(r.lon_min_deg, -180.0);
  EXPECT_DOUBLE_EQ(r.lon_max_deg, 180.0);
  EXPECT_DOUBLE_EQ(r.lat_min_deg, -90.0);
  EXPECT_DOUBLE_EQ(r.lat_max_deg, 90.0);
}

// The farthest of the region's edges from the projection centre, on the ellipsoid.
double farthestEdge_m(const LonLatBox& r, const GeoOrigin& centre) {
  double width = r.lon_max_deg - r.lon_min_deg;
  if (width < 0) width += 360.0;
  double farthest = 0.0;
  for (int i = 0; i <= 400; ++i) {
    const double f = i / 400.0;
    const double lon = r.lon_min_deg + f * width,
                 lat = r.lat_min_deg + f * (r.lat_max_deg - r.lat_min_deg);
    for (const auto& [la, lo] : {std::pair{r.lat_min_deg, lon}, std::pair{r.lat_max_deg, lon},
                                 std::pair{lat, r.lon_min_deg}, std::pair{lat, r.lon_max_deg}}) {
      double s12;
      GeographicLib::Geodesic::WGS84().Inverse(centre.lat_deg, centre.lon_deg, la, lo, s12);
      farthest = std::max(farthest, s12);
    }
  }
  return farthest;
}

TEST(MapRegion, AnOceanBasinStopsShortOfTheFarSide) {
  // The 511 Atlantic storms as one track: their own size each way would be 0..90 N and every
  // longitude, reaching the antipode in the Indian Ocean; the margins shrink to 9,000 km instead.
  const QcTable t = testing::allStormsTable();
  ASSERT_EQ(t.geo_frame.projection, GeoProjection::AzimuthalEquidistant);
  const LonLatBox r = mapRegionOf(t);
  EXPECT_LT(r.lon_min_deg, r.lon_max_deg);
  EXPECT_LT(r.lon_max_deg - r.lon_min_deg, 360.0);
  const double farthest = farthestEdge_m(r, t.geo_frame.centre);
  EXPECT_LT(farthest, 9000e3 * 1.005);  // a sphere sets the limit; the ellipsoid differs by 0.5%
  EXPECT_GT(farthest, 9000e3 * 0.98);   // and the margins were not cut more than needed
  // Every storm fix is still inside (lon -109.3 to -6.0, lat 7.2 to 51.9: data/README.md).
  EXPECT_LT(r.lon_min_deg, -109.3);
  EXPECT_GT(r.lon_max_deg, -6.0);
  EXPECT_LT(r.lat_min_deg, 7.2);
  EXPECT_GT(r.lat_max_deg, 51.9);
}

TEST(MapRegion, ATrackWiderThanTheMapKeepsItsOwnBox) {
  // 200 degrees of equator: the track itself reaches beyond 9,000 km from its centre.
  const QcTable t = lonLatTable({{-100.0, 0.0}, {0.0, 0.0}, {100.0, 1.0}});
  const LonLatBox r = mapRegionOf(t);
  EXPECT_DOUBLE_EQ(r.lon_min_deg, -100.0);
  EXPECT_DOUBLE_EQ(r.lon_max_deg, 100.0);
  EXPECT_DOUBLE_EQ(r.lat_min_deg, 0.0);
  EXPECT_DOUBLE_EQ(r.lat_max_deg, 1.0);
}

}  // namespace
}  // namespace sharksim
