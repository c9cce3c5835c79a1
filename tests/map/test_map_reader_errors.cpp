// Files readMapLayerFile cannot use: each is a MapLayerError naming the file, never a crash and
// never GDAL's own printing on stderr.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>

#include "MapFixtures.h"
#include "core/map/MapLayerReader.h"

namespace sharksim {
namespace {

using testing::TempDir;

// The message of the MapLayerError reading `path` throws; fails the test when nothing is thrown.
std::string errorOf(const std::string& path) {
  try {
    const MapLayer layer = readMapLayerFile(path);
    ADD_FAILURE() << path << " was read: " << layer.features.size() << " features";
  } catch (const MapLayerError& e) {
    std::cout << "MSG " << e.what() << "\n";
    return e.what();
  }
  return "";
}

void expectStartsWith(const std::string& message, const std::string& start) {
  EXPECT_EQ(message.rfind(start, 0), 0u) << message;
}

std::string randomBytes(std::size_t n) {
  std::mt19937 random(2011);
  std::string bytes(n, '\0');
  for (char& c : bytes) c = static_cast<char>(random() & 0xff);
  return bytes;
}

TEST(MapLayerErrors, MissingFile) {
  TempDir dir;
  const std::string path = dir.path() + "/absent.shp";
  EXPECT_EQ(errorOf(path), path + ": no such file");
}

// Issue 14: GDAL's fopen of a FIFO without a writer blocked the window for ever.
TEST(MapLayerErrors, FifosAndDevicesAreRefusedBeforeGdalOpensThem) {
  TempDir dir;
  const std::string fifo = dir.path() + "/layer.gpkg";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& path : {fifo, std::string("/dev/zero")}) {
    EXPECT_EQ(errorOf(path), path +
                                 ": is not a regular file (a FIFO, device or socket); "
                                 "expected a map layer file or a folder of shapefiles");
  }
  const std::string named_csv = dir.path() + "/stations.csv";
  ASSERT_EQ(::mkfifo(named_csv.c_str(), 0600), 0);
  expectStartsWith(errorOf(named_csv), named_csv + ": is not a regular file");
}

TEST(MapLayerErrors, EmptyFile) {
  TempDir dir;
  const std::string path = dir.file("empty.geojson", "");
  EXPECT_EQ(errorOf(path), path + ": empty file, not a map layer");
}

TEST(MapLayerErrors, BinaryJunk) {
  TempDir dir;
  const std::string path = dir.file("junk.bin", randomBytes(4096));
  EXPECT_EQ(errorOf(path),
            path + ": not a vector file GDAL can read: no GDAL driver recognises its format");
}

TEST(MapLayerErrors, BinaryJunkNamedGeoJson) {
  TempDir dir;
  const std::string path = dir.file("junk.geojson", randomBytes(4096));
  EXPECT_EQ(errorOf(path),
            path + ": not a vector file GDAL can read: no GDAL driver recognises its format");
}

TEST(MapLayerErrors, TextThatIsNotGeoJson) {
  TempDir dir;
  const std::string path = dir.file("broken.geojson", R"({"type": "FeatureCollection", "featu)");
  // GDAL's own reason follows.
  expectStartsWith(errorOf(path), path + ": not a vector file GDAL can read: JSON parsing error");
}

TEST(MapLayerErrors, Directory) {
  TempDir dir;
  std::filesystem::create_directory(dir.path() + "/folder");
  const std::string path = dir.path() + "/folder";
  EXPECT_EQ(errorOf(path), path +
                               ": a directory, and not one GDAL reads as vector data (a folder of "
                               "shapefiles, a File Geodatabase): no GDAL driver recognises its "
                               "format");
}

TEST(MapLayerErrors, NoFeatures) {
  TempDir dir;
  const std::string path =
      dir.file("none.geojson", R"({"type": "FeatureCollection", "features": []})");
  EXPECT_EQ(errorOf(path), path + ": no features in 1 layer");
}

TEST(MapLayerErrors, NoGeometry) {
  TempDir dir;
  const std::string path = dir.file("nogeom.geojson", R"({"type": "FeatureCollection",
 "features": [{"type": "Feature", "properties": {"name": "a"}, "geometry": null}]})");
  EXPECT_EQ(errorOf(path), path + ": 1 feature, none with a geometry to draw");
}

TEST(MapLayerErrors, TruncatedShapefile) {
  TempDir dir;
  const std::string path = dir.path() + "/cut.shp";
  std::vector<testing::LabelledPoint> points;
  for (int i = 0; i < 20; ++i) points.push_back({"P" + std::to_string(i), -150.0 + i, 60.0});
  testing::writePointLayers(path, "ESRI Shapefile", 4326, {{"cut", points}});
  // Cut the .shp in the middle of its records: the index still promises all twenty.
  std::filesystem::resize_file(path, 100 + 28 * 10 + 7);
  const std::string m = errorOf(path);
  // Records 0-9 are whole (100 bytes of header, 28 per point); feature 10 is cut.
  EXPECT_EQ(m, path +
                   ": feature 10: unreadable: Error in fread() reading object of size 28 at "
                   "offset 380 from .shp file");
}

TEST(MapLayerErrors, ShapefileWithoutIndex) {
  TempDir dir;
  const std::string path = dir.path() + "/noindex.shp";
  testing::writePointLayers(path, "ESRI Shapefile", 4326, {{"noindex", {{"a", 1, 2}}}});
  std::filesystem::remove(dir.path() + "/noindex.shx");
  const std::string m = errorOf(path);
  expectStartsWith(m, path + ": not a vector file GDAL can read: Unable to open ");
  EXPECT_NE(m.find("noindex.shx"), std::string::npos) << m;
}

TEST(MapLayerErrors, TruncatedGeoPackage) {
  TempDir dir;
  const std::string path = dir.path() + "/cut.gpkg";
  testing::writePointLayers(path, "GPKG", 4326, {{"a", {{"a", 1, 2}}}});
  std::filesystem::resize_file(path, 2000);
  EXPECT_EQ(errorOf(path),
            path + ": not a vector file GDAL can read: database disk image is malformed");
}

// Every way of cutting a file short is a layer (what is left) or a MapLayerError, never a crash,
// another exception, or GDAL printing on stderr.
void expectReadOrRefused(const std::string& path, std::size_t& refused) {
  ::testing::internal::CaptureStderr();
  try {
    const MapLayer layer = readMapLayerFile(path);
    EXPECT_FALSE(layer.features.empty());
  } catch (const MapLayerError& e) {
    ++refused;
    EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << path;
}

std::string contentOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

TEST(MapLayerErrors, EveryTruncationOfAShapefile) {
  TempDir dir;
  const std::string path = dir.path() + "/three.shp";
  testing::writePointLayers(path, "ESRI Shapefile", 4326,
                            {{"three", {{"a", 1, 2}, {"b", 3, 4}, {"c", 5, 6}}}});
  const std::string whole = contentOf(path);
  ASSERT_EQ(whole.size(), 100u + 3 * 28);
  std::size_t refused = 0;
  for (std::size_t size = 1; size < whole.size(); ++size) {
    dir.file("three.shp", whole.substr(0, size));
    expectReadOrRefused(path, refused);
  }
  EXPECT_EQ(refused, whole.size() - 1);  // the index promises three points: none may be missing
}

TEST(MapLayerErrors, EveryTruncationOfAGeoJsonFile) {
  TempDir dir;
  const std::string whole = R"({"type": "FeatureCollection", "features": [
 {"type": "Feature", "properties": {"name": "a"}, "geometry": {"type": "Point", "coordinates": [1, 2]}},
 {"type": "Feature", "properties": {"name": "b"},
  "geometry": {"type": "Polygon", "coordinates": [[[0, 0], [1, 0], [1, 1], [0, 0]]]}}]})";
  std::size_t refused = 0;
  for (std::size_t size = 1; size < whole.size(); ++size) {
    expectReadOrRefused(dir.file("cut.geojson", whole.substr(0, size)), refused);
  }
  EXPECT_GT(refused, whole.size() / 2);
}

TEST(MapLayerErrors, DamagedGeoPackages) {
  TempDir dir;
  const std::string path = dir.path() + "/good.gpkg";
  testing::writePointLayers(path, "GPKG", 4326, {{"a", {{"a", 1, 2}}}});
  const std::string whole = contentOf(path);
  std::size_t refused = 0;
  for (std::size_t k = 1; k < 24; ++k) {
    // Cut at 24 places, and separately overwrite 64 bytes with junk at the same places.
    const std::size_t at = whole.size() * k / 24;
    expectReadOrRefused(dir.file("cut.gpkg", whole.substr(0, at)), refused);
    std::string damaged = whole;
    damaged.replace(at, 64, randomBytes(64));
    expectReadOrRefused(dir.file("damaged.gpkg", damaged), refused);
  }
  EXPECT_GE(refused, 23u);
}

}  // namespace
}  // namespace sharksim
