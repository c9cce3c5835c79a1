#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "TestFiles.h"
#include "core/track/QcFlags.h"
#include "core/track/TrackReader.h"

namespace sharksim {
namespace {

using testing::TempDir;

TrackFile read(const TempDir& dir, const std::string& content, ReadOptions options = {}) {
  return readTrackFile(dir.file("track.csv", content), options);
}

// Runs the reader on `content` and returns the error; fails the test if it read.
ReadError readError(const std::string& content, ReadOptions options = {}) {
  TempDir dir;
  try {
    read(dir, content, options);
  } catch (const ReadError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a ReadError for:\n" << content;
  return ReadError("", 0, "", "");
}

TEST(CsvReader, LocalMetres) {
  TempDir dir;
  const TrackFile f = read(dir, "t,x,y\n0,1.5,2\n1.25,-3,4e1\n");
  EXPECT_EQ(f.format, "csv");
  EXPECT_EQ(f.coordinates, CoordinateKind::LocalMetres);
  EXPECT_EQ(f.time_kind, TimeKind::Seconds);
  EXPECT_FALSE(f.has_depth);
  ASSERT_EQ(f.individuals.size(), 1u);
  const auto& fixes = f.individuals[0].fixes;
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_EQ(fixes[0].row, 2u);
  EXPECT_EQ(fixes[1].row, 3u);
  EXPECT_DOUBLE_EQ(fixes[1].time_s, 1.25);
  EXPECT_DOUBLE_EQ(fixes[1].x_m, -3.0);
  EXPECT_DOUBLE_EQ(fixes[1].y_m, 40.0);
  EXPECT_DOUBLE_EQ(fixes[1].z_m, 0.0);
}

TEST(CsvReader, EastingNorthingAndZ) {
  TempDir dir;
  const TrackFile f = read(dir, "time,easting,northing,z\n0,1,2,-3\n");
  EXPECT_TRUE(f.has_depth);
  const Fix& fix = f.individuals[0].fixes[0];
  EXPECT_DOUBLE_EQ(fix.x_m, 1.0);
  EXPECT_DOUBLE_EQ(fix.y_m, 2.0);
  EXPECT_DOUBLE_EQ(fix.z_m, -3.0);
}

TEST(CsvReader, GeographicWithDepthAndIsoTimes) {
  TempDir dir;
  const TrackFile f = read(dir,
                           "timestamp,latitude,longitude,depth\n"
                           "2011-06-16T22:55:10Z,66.7,-163.03,12.5\n"
                           "2011-06-16T23:55:10+01:00,66.8,-163.1,0\n");
  EXPECT_EQ(f.coordinates, CoordinateKind::Geographic);
  EXPECT_EQ(f.time_kind, TimeKind::UtcDateTime);
  const auto& fixes = f.individuals[0].fixes;
  EXPECT_DOUBLE_EQ(fixes[0].time_s, 1308264910.0);
  EXPECT_DOUBLE_EQ(fixes[1].time_s, 1308264910.0);  // +01:00 offset
  EXPECT_DOUBLE_EQ(fixes[0].lat_deg, 66.7);
  EXPECT_DOUBLE_EQ(fixes[0].lon_deg, -163.03);
  EXPECT_DOUBLE_EQ(fixes[0].z_m, -12.5);  // depth is down
}

TEST(CsvReader, SemicolonWithDecimalCommaBomAndCrlf) {
  TempDir dir;
  const TrackFile f = read(dir, "\xEF\xBB\xBFt;x;y\r\n0;1,5;2\r\n1;2;3,25\r\n");
  const auto& fixes = f.individuals[0].fixes;
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_DOUBLE_EQ(fixes[0].x_m, 1.5);
  EXPECT_DOUBLE_EQ(fixes[1].y_m, 3.25);
}

TEST(CsvReader, TabSeparatedWithQuotes) {
  TempDir dir;
  const TrackFile f =
      read(dir, "\"t\"\t\"x\"\t\"y\"\t\"note\"\n\"0\"\t\"1\"\t\"2\"\t\"a \"\"b\"\"\tc\"\n");
  const auto& fixes = f.individuals[0].fixes;
  ASSERT_EQ(fixes.size(), 1u);
  EXPECT_DOUBLE_EQ(fixes[0].y_m, 2.0);
}

TEST(CsvReader, QuotedFieldWithNewlineKeepsLineNumbers) {
  TempDir dir;
  const TrackFile f = read(dir, "t,x,y,note\n0,1,2,\"two\nlines\"\n1,2,3,x\n");
  const auto& fixes = f.individuals[0].fixes;
  ASSERT_EQ(fixes.size(), 2u);
  EXPECT_EQ(fixes[0].row, 2u);
  EXPECT_EQ(fixes[1].row, 4u);  // the quoted newline used up line 3
}

TEST(CsvReader, MovebankMultipleIndividualsAndMarks) {
  TempDir dir;
  const TrackFile f =
      read(dir,
           "event-id,visible,timestamp,location-long,location-lat,"
           "manually-marked-outlier,individual-local-identifier,tag-local-identifier\n"
           "1,true,2020-01-01 00:00:00.000,10,50,,A,T1\n"
           "2,false,2020-01-01 00:10:00.500,10.1,50,,B,T2\n"
           "3,true,2020-01-01 00:20:00.000,10.2,50,true,A,T1\n");
  EXPECT_EQ(f.format, "movebank-csv");
  ASSERT_EQ(f.individuals.size(), 2u);
  EXPECT_EQ(f.individuals[0].individual, "A");
  EXPECT_EQ(f.individuals[1].individual, "B");
  EXPECT_EQ(f.rows_read, 3);
  ASSERT_EQ(f.individuals[0].fixes.size(), 2u);
  EXPECT_EQ(f.individuals[0].fixes[1].flags, kMarkedOutlier);
  EXPECT_EQ(f.individuals[1].fixes[0].flags, kNotVisible);
  EXPECT_NEAR(f.individuals[1].fixes[0].time_s, 1577837400.5, 1e-6);
  EXPECT_EQ(f.findIndividual("B"), 1);
  EXPECT_EQ(f.findIndividual("C"), -1);
}

TEST(CsvReader, TagIdentifierWhenNoIndividual) {
  TempDir dir;
  const TrackFile f = read(dir,
                           "timestamp,location-long,location-lat,tag-local-identifier,id\n"
                           "2020-01-01T00:00:00Z,1,2,tagA,x\n2020-01-01T00:01:00Z,1,2,tagB,x\n");
  ASSERT_EQ(f.individuals.size(), 2u);
  EXPECT_EQ(f.individuals[1].individual, "tagB");
}

TEST(CsvReader, MissingValuesAreNaNNotErrors) {
  TempDir dir;
  const TrackFile f = read(dir, "t,x,y\n0,,2\n1,NA,3\n2,nan,4\n");
  for (const Fix& fix : f.individuals[0].fixes) EXPECT_TRUE(std::isnan(fix.x_m));
}

TEST(CsvReader, CommentsAndYUpFrame) {
  TempDir dir;
  const TrackFile f = read(dir, "# local metres, y is up\npoint,x,y,z,t\n1,1,0.5,2,0\n");
  const Fix& fix = f.individuals[0].fixes[0];
  EXPECT_EQ(fix.row, 3u);
  EXPECT_DOUBLE_EQ(fix.x_m, 1.0);
  EXPECT_DOUBLE_EQ(fix.y_m, 2.0);  // file z is horizontal
  EXPECT_DOUBLE_EQ(fix.z_m, 0.5);  // file y is up
  ReadOptions z_up;
  z_up.up_axis = UpAxis::Z;
  const TrackFile g = read(dir, "# y is up\nt,x,y,z\n0,1,0.5,2\n", z_up);
  EXPECT_DOUBLE_EQ(g.individuals[0].fixes[0].y_m, 0.5);
}

TEST(CsvReader, ErrorsNameFileLineAndColumn) {
  struct Case {
    std::string content;
    std::int64_t line;
    std::string column;
    std::string expected_text;
  };
  const std::vector<Case> cases{
      {"t,x,y\n0,1,2\n1,abc,3\n", 3, "x", "expected a number, found 'abc'"},
      {"t,x,y\n0,1,2\n1,2\n", 3, "", "expected 3 fields as in the header, found 2"},
      {"t,x,y\n0,1,2\n1,2,3,4\n", 3, "", "found 4"},
      {"t,x,y\n0,1,2\nnoon,2,3\n", 3, "t", "expected seconds"},
      {"timestamp,lat,lon\n2020-01-01T00:00:00Z,1,2\n2020-13-01T00:00:00Z,1,2\n", 3, "timestamp",
       "expected a date-time"},
      {"timestamp,lat,lon\n2020-01-01T00:00:00Z,1,2\n,1,2\n", 3, "timestamp", "empty field"},
      {"x,y\n1,2\n", 1, "", "no time column"},
      {"t,a,b\n1,2,3\n", 1, "", "no position columns"},
      {"t,x,y\n", 1, "", "no data rows"},
      {"t,x,y\n0,1,\"2\n", 2, "", "unterminated quoted field"},
      {"# only a comment\n", 0, "", "no header line"},
  };
  for (const Case& c : cases) {
    const ReadError e = readError(c.content);
    EXPECT_EQ(e.line(), c.line) << c.content;
    EXPECT_EQ(e.column(), c.column) << c.content;
    EXPECT_NE(e.detail().find(c.expected_text), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("track.csv"), std::string::npos) << e.what();
  }
}

TEST(CsvReader, AbsurdlyLongLine) {
  const std::string huge(100000, '1');
  const ReadError e = readError("t,x,y\n0,1,2\n1," + huge + ",2\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_NE(e.detail().find("bytes long"), std::string::npos) << e.what();
}

TEST(CsvReader, FileLevelErrors) {
  TempDir dir;
  auto message = [](const std::string& path) {
    try {
      readTrackFile(path);
    } catch (const ReadError& e) {
      EXPECT_EQ(e.path(), path);
      return e.detail();
    }
    return std::string("no error");
  };
  EXPECT_NE(message(dir.path() + "/missing.csv").find("no such file"), std::string::npos);
  EXPECT_NE(message(dir.path()).find("is a directory"), std::string::npos);
  EXPECT_NE(message(dir.file("empty.csv", "")).find("file is empty"), std::string::npos);
  EXPECT_NE(message(dir.file("bin.csv", std::string("t,x,y\n\0\x01\x02", 9))).find("binary"),
            std::string::npos);
}

TEST(CsvReader, SkipBadRowsReportsEachAndKeepsTheRest) {
  TempDir dir;
  ReadOptions options;
  options.skip_bad_rows = true;
  const TrackFile f = read(dir, "t,x,y\n0,1,2\n1,abc,3\n2,3\n3,4,5\n", options);
  ASSERT_EQ(f.individuals[0].fixes.size(), 2u);
  EXPECT_EQ(f.individuals[0].fixes[1].row, 5u);
  ASSERT_EQ(f.skipped_rows.size(), 2u);
  EXPECT_EQ(f.skipped_rows[0].line, 3);
  EXPECT_EQ(f.skipped_rows[1].line, 4);
  EXPECT_NE(f.skipped_rows[0].message.find("'abc'"), std::string::npos);
}

TEST(CsvReader, SkipBadRowsStillFailsWhenNothingIsLeft) {
  ReadOptions options;
  options.skip_bad_rows = true;
  const ReadError e = readError("t,x,y\nq,1,2\n", options);
  EXPECT_NE(e.detail().find("no readable data rows"), std::string::npos) << e.what();
}

TEST(CsvReader, InputIsNeverModified) {
  TempDir dir;
  const std::string content = "t,x,y,note\n0,1,2,\"a \"\"quoted\"\" note\"\n";
  const std::string path = dir.file("q.csv", content);
  readTrackFile(path);
  std::ifstream in(path, std::ios::binary);
  const std::string after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(after, content);
}

// The reader unescapes quoted fields in place, in its private map of the file: a large file with
// quoted fields on every page, and one quoted only in its header (parsed in two halves), are
// read right and left byte for byte as they were.
TEST(CsvReader, LargeQuotedInputIsReadAndNeverModified) {
  TempDir dir;
  for (const bool quoted_rows : {true, false}) {
    std::string content = "\"t\",\"x\",\"y\",\"note\"\n";
    constexpr int rows = 200000;  // about 6 MB: past the two-halves threshold
    for (int i = 0; i < rows; ++i) {
      content += std::to_string(i) + "," + std::to_string(i % 997) + ",-2,";
      content += quoted_rows ? "\"a \"\"quoted\"\" note\"\n" : "plain note\n";
    }
    const std::string path = dir.file(quoted_rows ? "rows.csv" : "header.csv", content);
    const TrackFile file = readTrackFile(path);
    ASSERT_EQ(file.individuals.size(), 1u);
    const FixVector& fixes = file.individuals[0].fixes;
    ASSERT_EQ(fixes.size(), static_cast<std::size_t>(rows));
    EXPECT_EQ(fixes[123456].x_m, 123456 % 997);
    EXPECT_EQ(fixes[123456].row, 123458u);
    std::ifstream in(path, std::ios::binary);
    const std::string after((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_TRUE(after == content) << (quoted_rows ? "quoted rows" : "quoted header");
  }
}

}  // namespace
}  // namespace sharksim
