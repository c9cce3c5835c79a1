// readStationCsv: receivers and stations from CSV, and every refusal naming line and column.
#include <gtest/gtest.h>

#include <filesystem>

#include "MapFixtures.h"
#include "core/map/MapLayerReader.h"

namespace sharksim {
namespace {

using testing::TempDir;

std::string errorOf(const std::string& path) {
  try {
    const MapLayer layer = readStationCsv(path);
    ADD_FAILURE() << path << " was read: " << layer.features.size() << " stations";
  } catch (const MapLayerError& e) {
    return e.what();
  }
  return "";
}

TEST(StationCsv, ReadsNamesAndPositionsInAnyColumnOrder) {
  TempDir dir;
  const std::string path = dir.file("receivers.csv",
                                    "\xEF\xBB\xBF# receivers of the 2011 array\n"
                                    "\n"
                                    "Latitude,\"Station Name\",LONGITUDE,depth_m\n"
                                    "36.5,\"Buoy 3, north\",-122.25,12\n"
                                    "\n"
                                    "-10.125,R2,200.5,\n"
                                    "0,\"say \"\"hi\"\"\",-180,3\r\n");
  const MapLayer layer = readStationCsv(path);
  EXPECT_EQ(layer.name, "receivers.csv");
  EXPECT_EQ(layer.source, path);
  ASSERT_EQ(layer.features.size(), 3u);
  for (const MapFeature& f : layer.features) {
    EXPECT_EQ(f.kind, MapFeatureKind::Point);
    ASSERT_EQ(f.parts.size(), 1u);
    ASSERT_EQ(f.parts[0].size(), 1u);
  }
  EXPECT_EQ(layer.features[0].label, "Buoy 3, north");  // the comma in quotes is the name's
  EXPECT_DOUBLE_EQ(layer.features[0].parts[0][0].lon_deg, -122.25);
  EXPECT_DOUBLE_EQ(layer.features[0].parts[0][0].lat_deg, 36.5);
  EXPECT_EQ(layer.features[1].label, "R2");
  EXPECT_DOUBLE_EQ(layer.features[1].parts[0][0].lon_deg, -159.5);  // 200.5 E wraps
  EXPECT_DOUBLE_EQ(layer.features[1].parts[0][0].lat_deg, -10.125);
  EXPECT_EQ(layer.features[2].label, "say \"hi\"");
  EXPECT_DOUBLE_EQ(layer.features[2].parts[0][0].lon_deg, -180.0);
}

TEST(StationCsv, SemicolonsTabsAndOtherColumnNames) {
  TempDir dir;
  const MapLayer semi = readStationCsv(dir.file("a.csv", "receiver;y;x\nR1;1.5;2.5\n"));
  ASSERT_EQ(semi.features.size(), 1u);
  EXPECT_EQ(semi.features[0].label, "R1");
  EXPECT_DOUBLE_EQ(semi.features[0].parts[0][0].lon_deg, 2.5);
  const MapLayer tabs = readStationCsv(dir.file("b.csv", "id\tlong\tlat\n7\t-3\t4\n"));
  ASSERT_EQ(tabs.features.size(), 1u);
  EXPECT_EQ(tabs.features[0].label, "7");
  EXPECT_DOUBLE_EQ(tabs.features[0].parts[0][0].lat_deg, 4.0);
  // "name" is preferred to "id" wherever they stand; no name column at all is fine.
  const MapLayer both = readStationCsv(dir.file("c.csv", "id,lon,lat,name\n7,1,2,North\n"));
  EXPECT_EQ(both.features[0].label, "North");
  const MapLayer none = readStationCsv(dir.file("d.csv", "lon,lat\n1,2\n"));
  EXPECT_EQ(none.features[0].label, "");
}

TEST(StationCsv, MissingColumns) {
  TempDir dir;
  const std::string no_lon = dir.file("nolon.csv", "# note\nname,lat\nR1,3\n");
  EXPECT_EQ(errorOf(no_lon), no_lon +
                                 ": line 2: no longitude column: expected one of lon, longitude, "
                                 "long, x; the header has name, lat");
  const std::string no_lat = dir.file("nolat.csv", "name,lng,lon\nR1,3,4\n");
  EXPECT_EQ(errorOf(no_lat), no_lat +
                                 ": line 1: no latitude column: expected one of lat, latitude, y; "
                                 "the header has name, lng, lon");
}

TEST(StationCsv, BadNumbers) {
  TempDir dir;
  const std::string word = dir.file("word.csv", "name,lat,lon\nR1,3,4\nR2,5,abc\n");
  EXPECT_EQ(errorOf(word), word + ": line 3, column 3 (lon): expected a number, found 'abc'");
  const std::string empty = dir.file("empty.csv", "name,lat,lon\nR1,,4\n");
  EXPECT_EQ(errorOf(empty), empty + ": line 2, column 2 (lat): expected a number, found ''");
  const std::string nan = dir.file("nan.csv", "name,lat,lon\nR1,nan,4\n");
  EXPECT_EQ(errorOf(nan), nan + ": line 2, column 2 (lat): expected a number, found 'nan'");
  // A quoted line break counts: the record starts on line 2, the bad value is its.
  const std::string multi = dir.file("multi.csv", "name,lat,lon\n\"two\nlines\",1x,4\n");
  EXPECT_EQ(errorOf(multi), multi + ": line 2, column 2 (lat): expected a number, found '1x'");
}

TEST(StationCsv, CoordinatesOutOfRange) {
  TempDir dir;
  const std::string lat = dir.file("lat.csv", "name,lat,lon\nR1,3,4\nR2,-90.5,4\n");
  EXPECT_EQ(errorOf(lat), lat + ": line 3, column 2 (lat): latitude -90.5 is outside -90..90");
  const std::string east = dir.file("east.csv", "lon,lat,name\n360.25,0,R1\n");
  EXPECT_EQ(errorOf(east),
            east + ": line 2, column 1 (lon): longitude 360.25 is outside -180..360");
  const std::string west = dir.file("west.csv", "lon,lat,name\n-181,0,R1\n");
  EXPECT_EQ(errorOf(west), west + ": line 2, column 1 (lon): longitude -181 is outside -180..360");
}

TEST(StationCsv, EmptyFilesAndNoRows) {
  TempDir dir;
  const std::string empty = dir.file("empty.csv", "");
  EXPECT_EQ(errorOf(empty), empty + ": empty file: expected a header naming name, lon and lat");
  const std::string blank = dir.file("blank.csv", "\n  \n# only a comment\n");
  EXPECT_EQ(errorOf(blank), blank + ": empty file: expected a header naming name, lon and lat");
  const std::string header = dir.file("header.csv", "# stations\nname,lat,lon\n\n");
  EXPECT_EQ(errorOf(header), header + ": line 2: no data rows after the header");
}

TEST(StationCsv, RowsThatDoNotFitTheHeader) {
  TempDir dir;
  const std::string extra = dir.file("extra.csv", "name,lat,lon\nR1,3,4\nBuoy 3, north,1,2\n");
  EXPECT_EQ(errorOf(extra), extra + ": line 3: expected 3 fields as in the header, found 4");
  const std::string short_row = dir.file("short.csv", "name,lat,lon\nR1,3\n");
  EXPECT_EQ(errorOf(short_row),
            short_row + ": line 2: expected 3 fields as in the header, found 2");
  const std::string quote = dir.file("quote.csv", "name,lat,lon\nR1,3,4\n\"R2,5,6\n");
  EXPECT_EQ(errorOf(quote), quote + ": line 3: a quote opened on this line is never closed");
}

TEST(StationCsv, NotAStationFile) {
  TempDir dir;
  const std::string missing = dir.path() + "/absent.csv";
  EXPECT_EQ(errorOf(missing), missing + ": no such file");
  EXPECT_EQ(errorOf(dir.path()), dir.path() + ": a directory, not a station CSV file");
  const std::string binary = dir.file("bin.csv", std::string("name,lat\0\x01\x02", 11));
  EXPECT_EQ(errorOf(binary), binary + ": a binary file, not a station CSV file");
}

}  // namespace
}  // namespace sharksim
