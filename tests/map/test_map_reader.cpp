// readMapLayerFile on the formats users bring: GeoJSON, KML, shapefiles with a .prj, GeoPackages.
#include <gtest/gtest.h>

#include <GeographicLib/UTMUPS.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "MapFixtures.h"
#include "core/map/MapLayerReader.h"

namespace sharksim {
namespace {

using testing::TempDir;

const char* kGeoJson = R"({"type": "FeatureCollection", "features": [
 {"type": "Feature", "properties": {"id": 7, "name": "Receiver 1"},
  "geometry": {"type": "Point", "coordinates": [-166.8, 68.35]}},
 {"type": "Feature", "properties": {"name": "Transect"},
  "geometry": {"type": "LineString",
               "coordinates": [[-170.5, 66.25], [-169.0, 66.5], [-168.125, 67.0]]}},
 {"type": "Feature", "properties": {"name": "Lagoon"},
  "geometry": {"type": "Polygon", "coordinates": [
    [[-165, 60], [-160, 60], [-160, 64], [-165, 64], [-165, 60]],
    [[-163, 61], [-162, 61], [-162, 62], [-163, 61]]]}}
]})";

void expectVertex(const LonLat& p, double lon, double lat) {
  EXPECT_DOUBLE_EQ(p.lon_deg, lon);
  EXPECT_DOUBLE_EQ(p.lat_deg, lat);
}

TEST(MapLayerReader, GeoJsonPointLineAndPolygonWithHole) {
  TempDir dir;
  const MapLayer layer = readMapLayerFile(dir.file("sites.geojson", kGeoJson));
  EXPECT_EQ(layer.name, "sites.geojson");
  EXPECT_EQ(layer.source, dir.path() + "/sites.geojson");
  ASSERT_EQ(layer.features.size(), 3u);

  const MapFeature& point = layer.features[0];
  EXPECT_EQ(point.kind, MapFeatureKind::Point);
  EXPECT_EQ(point.label, "Receiver 1");  // "name" is preferred to "id", which comes first
  ASSERT_EQ(point.parts.size(), 1u);
  ASSERT_EQ(point.parts[0].size(), 1u);
  expectVertex(point.parts[0][0], -166.8, 68.35);

  const MapFeature& line = layer.features[1];
  EXPECT_EQ(line.kind, MapFeatureKind::Line);
  EXPECT_EQ(line.label, "Transect");
  ASSERT_EQ(line.parts.size(), 1u);
  ASSERT_EQ(line.parts[0].size(), 3u);
  expectVertex(line.parts[0][0], -170.5, 66.25);
  expectVertex(line.parts[0][2], -168.125, 67.0);

  const MapFeature& area = layer.features[2];
  EXPECT_EQ(area.kind, MapFeatureKind::Area);
  EXPECT_EQ(area.label, "Lagoon");
  ASSERT_EQ(area.parts.size(), 2u);
  ASSERT_EQ(area.parts[0].size(), 4u);  // open: the closing vertex is not repeated
  expectVertex(area.parts[0][0], -165, 60);
  expectVertex(area.parts[0][3], -165, 64);
  ASSERT_EQ(area.parts[1].size(), 3u);
  expectVertex(area.parts[1][1], -162, 61);
}

TEST(MapLayerReader, MultiPartsCollectionsAndThreeDimensions) {
  TempDir dir;
  const std::string path = dir.file("parts.geojson", R"({"type": "FeatureCollection", "features": [
 {"type": "Feature", "properties": {"Title": "Islands"},
  "geometry": {"type": "MultiPolygon", "coordinates": [
    [[[10, 50], [11, 50], [11, 51], [10, 50]]],
    [[[12, 50], [13, 50], [13, 51], [12, 50]]]]}},
 {"type": "Feature", "properties": {"other": 1},
  "geometry": {"type": "GeometryCollection", "geometries": [
    {"type": "Point", "coordinates": [200, 10, 5]},
    {"type": "MultiLineString", "coordinates": [[[1, 2, 3], [4, 5, 6]], [[7, 8], [9, 10]]]}]}}
]})");
  const MapLayer layer = readMapLayerFile(path);
  ASSERT_EQ(layer.features.size(), 5u);
  EXPECT_EQ(layer.features[0].kind, MapFeatureKind::Area);
  EXPECT_EQ(layer.features[1].kind, MapFeatureKind::Area);
  EXPECT_EQ(layer.features[0].label, "Islands");  // any case: Title
  EXPECT_EQ(layer.features[1].label, "Islands");
  expectVertex(layer.features[1].parts[0][0], 12, 50);
  EXPECT_EQ(layer.features[2].kind, MapFeatureKind::Point);
  EXPECT_EQ(layer.features[2].label, "");
  expectVertex(layer.features[2].parts[0][0], -160, 10);  // 200 E wraps to 160 W
  EXPECT_EQ(layer.features[3].kind, MapFeatureKind::Line);
  expectVertex(layer.features[3].parts[0][1], 4, 5);
  EXPECT_EQ(layer.features[4].kind, MapFeatureKind::Line);
  expectVertex(layer.features[4].parts[0][0], 7, 8);
}

TEST(MapLayerReader, Kml) {
  TempDir dir;
  const std::string path = dir.file("stations.kml", R"(<?xml version="1.0" encoding="UTF-8"?>
<kml xmlns="http://www.opengis.net/kml/2.2"><Document>
<Placemark><name>Station A</name><Point><coordinates>-122.375,37.8125,0</coordinates></Point></Placemark>
<Placemark><name>Route</name><LineString><coordinates>-122.5,37.75,0 -122.25,37.875,0</coordinates></LineString></Placemark>
<Placemark><name>Reserve</name><Polygon><outerBoundaryIs><LinearRing><coordinates>
-122.5,37.5 -122,37.5 -122,38 -122.5,37.5</coordinates></LinearRing></outerBoundaryIs></Polygon></Placemark>
</Document></kml>)");
  const MapLayer layer = readMapLayerFile(path);
  ASSERT_EQ(layer.features.size(), 3u);
  EXPECT_EQ(layer.features[0].kind, MapFeatureKind::Point);
  EXPECT_EQ(layer.features[0].label, "Station A");
  expectVertex(layer.features[0].parts[0][0], -122.375, 37.8125);
  EXPECT_EQ(layer.features[1].kind, MapFeatureKind::Line);
  EXPECT_EQ(layer.features[1].label, "Route");
  ASSERT_EQ(layer.features[1].parts[0].size(), 2u);
  expectVertex(layer.features[1].parts[0][1], -122.25, 37.875);
  EXPECT_EQ(layer.features[2].kind, MapFeatureKind::Area);
  EXPECT_EQ(layer.features[2].label, "Reserve");
  EXPECT_EQ(layer.features[2].parts[0].size(), 3u);
}

TEST(MapLayerReader, ShapefileInUtmComesBackAsLonLat) {
  TempDir dir;
  // Receivers near Kodiak in UTM zone 5 north (EPSG:32605): the .prj says so.
  const std::vector<std::pair<double, double>> lon_lat{{-152.4, 57.79}, {-153.1, 57.2}};
  std::vector<testing::LabelledPoint> points;
  for (const auto& [lon, lat] : lon_lat) {
    int zone;
    bool north;
    double x, y;
    GeographicLib::UTMUPS::Forward(lat, lon, zone, north, x, y, 5);
    points.push_back({"R" + std::to_string(points.size() + 1), x, y});
  }
  const std::string path = dir.path() + "/receivers.shp";
  testing::writePointLayers(path, "ESRI Shapefile", 32605, {{"receivers", points}});
  ASSERT_TRUE(std::filesystem::exists(dir.path() + "/receivers.prj"));
  const MapLayer layer = readMapLayerFile(path);
  ASSERT_EQ(layer.features.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(layer.features[i].label, "R" + std::to_string(i + 1));
    const LonLat& p = layer.features[i].parts[0][0];
    EXPECT_NEAR(p.lon_deg, lon_lat[i].first, 1e-7);
    EXPECT_NEAR(p.lat_deg, lon_lat[i].second, 1e-7);
  }
}

TEST(MapLayerReader, AnotherGeographicCrsIsTransformedToo) {
  // NAD27 lon/lat is not WGS84: California moves about 100 m (PROJ's datum shift).
  TempDir dir;
  const std::string path = dir.path() + "/nad27.gpkg";
  testing::writePointLayers(path, "GPKG", 4267, {{"nad27", {{"P", -120.0, 40.0}}}});
  const LonLat p = readMapLayerFile(path).features.at(0).parts[0][0];
  const double moved_deg = std::hypot(p.lon_deg + 120.0, p.lat_deg - 40.0);
  EXPECT_GT(moved_deg, 1e-4);
  EXPECT_LT(moved_deg, 1e-2);
}

TEST(MapLayerReader, APointOutsideItsCrsIsNamed) {
  TempDir dir;
  const std::string path = dir.path() + "/far.shp";
  testing::writePointLayers(path, "ESRI Shapefile", 32605,
                            {{"far", {{"ok", 500000, 6000000}, {"far", 1e12, 1e12}}}});
  try {
    readMapLayerFile(path);
    FAIL() << "read a point outside UTM's domain";
  } catch (const MapLayerError& e) {
    EXPECT_EQ(std::string(e.what()),
              path +
                  ": feature 1: cannot transform its coordinates from 'WGS 84 / UTM zone 5N' "
                  "to WGS84 lon/lat: Point outside of projection domain");
  }
}

TEST(MapLayerReader, GeoPackageWithTwoLayers) {
  TempDir dir;
  const std::string path = dir.path() + "/survey.gpkg";
  testing::writePointLayers(path, "GPKG", 4326,
                            {{"receivers", {{"R1", -120.5, 34.25}, {"R2", -120.75, 34.5}}},
                             {"buoys", {{"B1", -121.0, 35.125}}}});
  const MapLayer layer = readMapLayerFile(path);
  EXPECT_EQ(layer.name, "survey.gpkg");
  ASSERT_EQ(layer.features.size(), 3u);
  EXPECT_EQ(layer.features[0].label, "R1");
  EXPECT_EQ(layer.features[1].label, "R2");
  EXPECT_EQ(layer.features[2].label, "B1");
  expectVertex(layer.features[1].parts[0][0], -120.75, 34.5);
  expectVertex(layer.features[2].parts[0][0], -121.0, 35.125);
}

TEST(MapLayerReader, AFolderOfShapefiles) {
  TempDir dir;
  const std::string folder = dir.path() + "/array";
  std::filesystem::create_directory(folder);
  testing::writePointLayers(folder + "/north.shp", "ESRI Shapefile", 4326,
                            {{"north", {{"N1", 1, 2}}}});
  testing::writePointLayers(folder + "/south.shp", "ESRI Shapefile", 4326,
                            {{"south", {{"S1", 3, -4}}}});
  const MapLayer layer = readMapLayerFile(folder);
  EXPECT_EQ(layer.name, "array");
  ASSERT_EQ(layer.features.size(), 2u);
  std::vector<std::string> labels{layer.features[0].label, layer.features[1].label};
  std::sort(labels.begin(), labels.end());  // GDAL lists a folder in its own order
  EXPECT_EQ(labels, (std::vector<std::string>{"N1", "S1"}));
}

TEST(MapLayerReader, ShapefileInMetresWithoutCrsIsRefused) {
  TempDir dir;
  const std::string path = dir.path() + "/utm.shp";
  testing::writePointLayers(path, "ESRI Shapefile", 0, {{"utm", {{"R1", 612345.0, 6405678.0}}}});
  try {
    readMapLayerFile(path);
    FAIL() << "read a layer in metres without a CRS";
  } catch (const MapLayerError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(path + ": feature 0: coordinates x 612345 to 612345", 0), 0u) << m;
    EXPECT_NE(m.find("projected metres"), std::string::npos) << m;
    EXPECT_NE(m.find(".prj"), std::string::npos) << m;
  }
}

TEST(MapLayerReader, CurvesBecomeLines) {
  TempDir dir;
  const std::string path = dir.path() + "/arc.gpkg";
  {
    GDALAllRegister();
    GDALDatasetUniquePtr ds(GetGDALDriverManager()->GetDriverByName("GPKG")->Create(
        path.c_str(), 0, 0, 0, GDT_Unknown, nullptr));
    ASSERT_TRUE(ds);
    OGRSpatialReference srs;
    srs.importFromEPSG(4326);
    OGRLayer* layer = ds->CreateLayer("arc", &srs, wkbCircularString, nullptr);
    ASSERT_NE(layer, nullptr);
    OGRFeatureUniquePtr feature(OGRFeature::CreateFeature(layer->GetLayerDefn()));
    OGRGeometry* arc = nullptr;
    OGRGeometryFactory::createFromWkt("CIRCULARSTRING (-1 0, 0 1, 1 0)", nullptr, &arc);
    ASSERT_NE(arc, nullptr);
    feature->SetGeometryDirectly(arc);
    ASSERT_EQ(layer->CreateFeature(feature.get()), OGRERR_NONE);
  }
  const MapLayer layer = readMapLayerFile(path);
  ASSERT_EQ(layer.features.size(), 1u);
  EXPECT_EQ(layer.features[0].kind, MapFeatureKind::Line);
  const auto& line = layer.features[0].parts[0];
  ASSERT_GT(line.size(), 10u);  // the half circle in short chords
  expectVertex(line.front(), -1, 0);
  expectVertex(line.back(), 1, 0);
  for (const LonLat& p : line) EXPECT_NEAR(std::hypot(p.lon_deg, p.lat_deg), 1.0, 1e-9);
}

TEST(MapLayerReader, CsvGoesToTheStationReader) {
  TempDir dir;
  const MapLayer layer = readMapLayerFile(dir.file("r.CSV", "name,lat,lon\nR1,10.5,20.25\n"));
  ASSERT_EQ(layer.features.size(), 1u);
  EXPECT_EQ(layer.features[0].label, "R1");
  expectVertex(layer.features[0].parts[0][0], 20.25, 10.5);
}

}  // namespace
}  // namespace sharksim
