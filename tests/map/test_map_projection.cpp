// projectLayer: vertices where planeOf puts them, long edges split, far and degenerate features
// dropped, and the plane's faithful disc respected.
#include <gtest/gtest.h>

#include <cmath>

#include "MapTracks.h"
#include "core/map/MapProjection.h"

namespace sharksim {
namespace {

using testing::lonLatTable;

MapFeature feature(MapFeatureKind kind, std::vector<std::vector<LonLat>> parts,
                   std::string label = "") {
  return MapFeature{kind, std::move(parts), std::move(label), {}};
}

MapLayer layerOf(std::vector<MapFeature> features) {
  MapLayer layer;
  layer.name = "test.geojson";
  layer.source = "/data/test.geojson";
  layer.features = std::move(features);
  return layer;
}

// A wide track in the Gulf of Alaska: an azimuthal equidistant frame.
QcTable gulfTrack() {
  return lonLatTable({{-150.0, 58.0}, {-145.0, 59.0}, {-140.0, 58.5}});
}

void expectAt(const PlanePoint& p, const GeoFrame& frame, double lon, double lat) {
  const PlanePoint q = planeOf(frame, lon, lat);
  EXPECT_NEAR(p.x_m, q.x_m, 1e-6) << lon << ", " << lat;
  EXPECT_NEAR(p.y_m, q.y_m, 1e-6) << lon << ", " << lat;
}

TEST(MapProjection, APointGoesWherePlaneOfPutsIt) {
  for (const QcTable& t : {gulfTrack(), lonLatTable({{-121.9, 36.6}, {-121.85, 36.62}})}) {
    const LonLatBox region = mapRegionOf(t);
    const PlaneLayer p =
        projectLayer(layerOf({feature(MapFeatureKind::Point, {{{-145.5, 58.25}}}, "R1"),
                              feature(MapFeatureKind::Point, {{{-121.87, 36.61}}}, "R2")}),
                     t.geo_frame, region);
    EXPECT_EQ(p.name, "test.geojson");
    EXPECT_EQ(p.source, "/data/test.geojson");
    ASSERT_EQ(p.features.size(), 1u);  // the other station is thousands of km off the region
    const PlaneFeature& f = p.features[0];
    EXPECT_EQ(f.kind, MapFeatureKind::Point);
    ASSERT_EQ(f.parts.size(), 1u);
    ASSERT_EQ(f.parts[0].size(), 1u);
    const double lon = f.label == "R1" ? -145.5 : -121.87, lat = f.label == "R1" ? 58.25 : 36.61;
    const PlanePoint expected = planeOf(t.geo_frame, lon, lat);
    EXPECT_DOUBLE_EQ(f.parts[0][0].x_m, expected.x_m);
    EXPECT_DOUBLE_EQ(f.parts[0][0].y_m, expected.y_m);
  }
}

TEST(MapProjection, LongEdgesAreSplitInLonLat) {
  const QcTable t = gulfTrack();
  const LonLatBox region = mapRegionOf(t);
  const PlaneLayer p = projectLayer(
      layerOf({feature(MapFeatureKind::Line, {{{-150.0, 57.5}, {-140.0, 57.5}, {-140.0, 57.6}}})}),
      t.geo_frame, region, 0.25);
  ASSERT_EQ(p.features.size(), 1u);
  const auto& line = p.features[0].parts[0];
  ASSERT_EQ(line.size(), 42u);  // 10 degrees in 40 steps, then the short edge as it is
  for (int k = 0; k <= 40; ++k) expectAt(line[k], t.geo_frame, -150.0 + 0.25 * k, 57.5);
  expectAt(line[41], t.geo_frame, -140.0, 57.6);
  // The parallel curves in the plane: its middle is not on the chord between its ends.
  const PlanePoint a = line[0], b = line[40], m = line[20];
  const double off_chord =
      std::fabs((b.x_m - a.x_m) * (m.y_m - a.y_m) - (b.y_m - a.y_m) * (m.x_m - a.x_m)) /
      std::hypot(b.x_m - a.x_m, b.y_m - a.y_m);
  EXPECT_GT(off_chord, 10e3);
  // No splitting when asked for none.
  const PlaneLayer raw =
      projectLayer(layerOf({feature(MapFeatureKind::Line, {{{-150.0, 57.5}, {-140.0, 57.5}}})}),
                   t.geo_frame, region, 0.0);
  EXPECT_EQ(raw.features[0].parts[0].size(), 2u);
}

TEST(MapProjection, RingsAreSplitRoundAndStayOpen) {
  const QcTable t = gulfTrack();
  const PlaneLayer p =
      projectLayer(layerOf({feature(MapFeatureKind::Area,
                                    {{{-146, 58}, {-145, 58}, {-145, 59}, {-146, 59}},
                                     {{-145.75, 58.25}, {-145.25, 58.25}, {-145.5, 58.75}}},
                                    "Reserve")}),
                   t.geo_frame, mapRegionOf(t), 0.5);
  ASSERT_EQ(p.features.size(), 1u);
  EXPECT_EQ(p.features[0].label, "Reserve");
  ASSERT_EQ(p.features[0].parts.size(), 2u);
  const auto& outer = p.features[0].parts[0];
  ASSERT_EQ(outer.size(), 8u);  // four 1-degree edges in two, the closing one included
  expectAt(outer[6], t.geo_frame, -146, 59);
  expectAt(outer[7], t.geo_frame, -146, 58.5);  // the closing edge's middle, not its end again
  // The hole: its 0.5-degree edge stays whole, its two 0.56-degree edges are split in two.
  EXPECT_EQ(p.features[0].parts[1].size(), 5u);
}

TEST(MapProjection, AnEdgeAcrossTheAntimeridianGoesTheShortWay) {
  const QcTable t = lonLatTable({{179.0, 65.0}, {-179.0, 65.5}});
  const LonLatBox region = mapRegionOf(t);
  ASSERT_GT(region.lon_min_deg, region.lon_max_deg);
  const PlaneLayer p =
      projectLayer(layerOf({feature(MapFeatureKind::Line, {{{179.5, 65.0}, {-179.5, 65.0}}})}),
                   t.geo_frame, region, 0.25);
  ASSERT_EQ(p.features.size(), 1u);
  const auto& line = p.features[0].parts[0];
  ASSERT_EQ(line.size(), 5u);
  expectAt(line[1], t.geo_frame, 179.75, 65.0);
  expectAt(line[2], t.geo_frame, 180.0, 65.0);
  expectAt(line[3], t.geo_frame, -179.75, 65.0);
  for (std::size_t i = 1; i < line.size(); ++i) {
    const double step = std::hypot(line[i].x_m - line[i - 1].x_m, line[i].y_m - line[i - 1].y_m);
    EXPECT_NEAR(step, 11.8e3, 0.2e3);  // a quarter degree of longitude at 65 N, not the globe
  }
}

TEST(MapProjection, FeaturesOutsideTheRegionAreDropped) {
  const QcTable t = gulfTrack();
  const LonLatBox region = mapRegionOf(t);
  ASSERT_LT(region.lon_max_deg, -100.0);
  const PlaneLayer p = projectLayer(
      layerOf(
          {feature(MapFeatureKind::Point, {{{-100.0, 40.0}}}, "far point"),
           feature(MapFeatureKind::Line, {{{-90.0, 40.0}, {-80.0, 41.0}}}, "far line"),
           feature(MapFeatureKind::Area, {{{10, 50}, {11, 50}, {11, 51}}}, "far area"),
           // No vertex inside, but the edge runs right through the region: kept.
           feature(MapFeatureKind::Line, {{{-170.0, 58.0}, {-120.0, 58.0}}}, "crossing"),
           // All vertices outside, the region inside it: kept.
           feature(MapFeatureKind::Area,
                   {{{-179.0, 30.0}, {-100.0, 30.0}, {-100.0, 89.0}, {-179.0, 89.0}}}, "around")}),
      t.geo_frame, region);
  ASSERT_EQ(p.features.size(), 2u);
  EXPECT_EQ(p.features[0].label, "crossing");
  EXPECT_EQ(p.features[1].label, "around");
}

TEST(MapProjection, DegeneratePartsAreDropped) {
  const QcTable t = gulfTrack();
  const PlaneLayer p = projectLayer(
      layerOf({feature(MapFeatureKind::Line, {{{-145, 58}}}, "one-point line"),
               feature(MapFeatureKind::Area, {{{-145, 58}, {-144, 58}}}, "two-point ring"),
               feature(MapFeatureKind::Area, {}, "no ring"),
               feature(MapFeatureKind::Area,
                       {{{-146, 58}, {-145, 58}, {-145, 59}}, {{-145.5, 58.5}, {-145.4, 58.5}}},
                       "degenerate hole")}),
      t.geo_frame, mapRegionOf(t), 0.0);
  ASSERT_EQ(p.features.size(), 1u);
  EXPECT_EQ(p.features[0].label, "degenerate hole");
  ASSERT_EQ(p.features[0].parts.size(), 1u);  // the area stays, without its hole
  EXPECT_EQ(p.features[0].parts[0].size(), 3u);
}

TEST(MapProjection, NothingFromBeyondThePlanesFaithfulDisc) {
  // The storms' plane is centred near Bermuda; the line runs on from there across Africa to the
  // Indian Ocean, where the azimuthal equidistant plane wraps round the antipode.
  const QcTable t = testing::allStormsTable();
  const LonLatBox world{};
  const PlaneLayer p = projectLayer(
      layerOf({feature(MapFeatureKind::Line, {{{-64.0, 26.0}, {60.0, -20.0}}}, "long line"),
               feature(MapFeatureKind::Point, {{{116.0, -26.0}}}, "antipode"),
               feature(MapFeatureKind::Area, {{{-70, 25}, {-60, 25}, {80, -25}}}, "long area")}),
      t.geo_frame, world, 0.25);
  ASSERT_EQ(p.features.size(), 1u);
  EXPECT_EQ(p.features[0].label, "long line");
  const auto& line = p.features[0].parts[0];
  ASSERT_GT(line.size(), 100u);
  double farthest = 0.0;
  for (const PlanePoint& v : line) {
    farthest = std::max(farthest,
                        std::hypot(v.x_m + t.geo_frame.shift_x_m, v.y_m + t.geo_frame.shift_y_m));
  }
  EXPECT_LT(farthest, 10000e3 * 1.005);
  EXPECT_GT(farthest, 9900e3);
}

}  // namespace
}  // namespace sharksim
