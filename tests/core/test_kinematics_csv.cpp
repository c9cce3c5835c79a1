// The kinematics CSV: the columns kept in their order, timestamp and lon/lat added after them for
// date-time and geographic input, the display's lift left out, and the progress / cancel hook.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "PathFixtures.h"
#include "core/sim/KinematicsCsv.h"

namespace sharksim {
namespace {

const char* kFlatTrack = "t,x,y\n0,0,0\n10,6,0\n20,12,2\n30,16,8\n40,18,14\n50,24,18\n60,30,18\n";
// Five fixes a few hundred metres apart off Alaska (a tangent-plane frame), whole seconds.
const char* kGeoTrack =
    "timestamp,lon,lat\n"
    "2011-06-16T22:55:10Z,-163.03,66.7\n"
    "2011-06-16T23:16:53Z,-163.0364,66.7012\n"
    "2011-06-16T23:40:00Z,-163.041,66.7031\n"
    "2011-06-17T00:05:31Z,-163.0433,66.7057\n"
    "2011-06-17T00:31:02Z,-163.0421,66.7088\n";

const std::string kOldColumns =
    "t_s,marker,x_m,y_m,z_m,speed_m_s,speed_bl_s,heading_deg,turn_deg,vertical,illegal,"
    "tail_beat_hz,tail_amplitude_bl,tail_lateral_deg,pitch_deg,pectoral_alpha_deg,"
    "pectoral_centre_deg,pectoral_beta_deg";

SimulationOptions smallMesh() {
  SimulationOptions options;
  options.mesh_vertices = 3000;
  return options;
}

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    for (std::string c; std::getline(l, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

TEST(KinematicsCsv, LocalSecondsKeepTheColumnsTheyHad) {
  const QcTable table = testing::tableFrom(kFlatTrack);
  EXPECT_EQ(kinematicsCsvHeader(table), kOldColumns);
  const Simulation sim(table, smallMesh());
  std::ostringstream out;
  ASSERT_TRUE(writeKinematicsCsv(out, sim, table, regularTimes(0.0, 60.0, 0.5)));
  const auto rows = csvRows(out.str());
  ASSERT_EQ(rows.size(), 122u);
  for (const auto& row : rows) EXPECT_EQ(row.size(), 18u);
}

TEST(KinematicsCsv, DateTimesAndLonLatComeAfterEveryOldColumn) {
  const QcTable table = testing::tableFrom(kGeoTrack);
  ASSERT_EQ(table.coordinates, CoordinateKind::Geographic);
  ASSERT_EQ(table.time_kind, TimeKind::UtcDateTime);
  ASSERT_EQ(table.geo_frame.projection, GeoProjection::LocalCartesian);
  EXPECT_EQ(kinematicsCsvHeader(table), kOldColumns + ",timestamp,lon,lat");
  const Simulation sim(table, smallMesh());
  std::ostringstream out;
  ASSERT_TRUE(writeKinematicsCsv(out, sim, table, knotTimes(sim, table, 0.0, 1e9)));
  const auto rows = csvRows(out.str());
  ASSERT_EQ(rows.size(), 6u);
  const std::vector<std::string> stamps{"2011-06-16T22:55:10Z", "2011-06-16T23:16:53Z",
                                        "2011-06-16T23:40:00Z", "2011-06-17T00:05:31Z",
                                        "2011-06-17T00:31:02Z"};
  const double lon[] = {-163.03, -163.0364, -163.041, -163.0433, -163.0421};
  const double lat[] = {66.7, 66.7012, 66.7031, 66.7057, 66.7088};
  for (std::size_t i = 0; i < stamps.size(); ++i) {
    const auto& row = rows[i + 1];
    ASSERT_EQ(row.size(), 21u);
    EXPECT_EQ(row[18], stamps[i]);
    // The path passes through every knot, and the inverse projection takes it back to the fix.
    EXPECT_NEAR(std::stod(row[19]), lon[i], 2e-7);
    EXPECT_NEAR(std::stod(row[20]), lat[i], 2e-7);
    EXPECT_EQ(row[19].size() - row[19].find('.'), 8u);  // 7 decimals, as the QC CSV
  }
}

TEST(KinematicsCsv, TimestampsKeepOneFormatDownTheColumn) {
  const QcTable table = testing::tableFrom(kGeoTrack);
  const Simulation sim(table, smallMesh());
  std::ostringstream whole, fractional;
  writeKinematicsCsv(whole, sim, table, {0.0, 60.0});
  writeKinematicsCsv(fractional, sim, table, {0.0, 60.25});
  EXPECT_EQ(csvRows(whole.str())[1][18], "2011-06-16T22:55:10Z");
  EXPECT_EQ(csvRows(whole.str())[2][18], "2011-06-16T22:56:10Z");
  // pandas 2 reads a column of one ISO format; with a fraction anywhere every row has one.
  EXPECT_EQ(csvRows(fractional.str())[1][18], "2011-06-16T22:55:10.000Z");
  EXPECT_EQ(csvRows(fractional.str())[2][18], "2011-06-16T22:56:10.250Z");
}

TEST(KinematicsCsv, PositionsAreThePathsWithoutTheDisplayLift) {
  const QcTable table = testing::tableFrom(kFlatTrack);
  SimulationOptions lifted = smallMesh();
  lifted.lift = DisplayLift::On;
  const Simulation sim(table, lifted);
  ASSERT_TRUE(sim.liftsDisplay());
  std::ostringstream out;
  writeKinematicsCsv(out, sim, table, regularTimes(0.0, 60.0, 1.0));
  const auto rows = csvRows(out.str());
  double largest_lift_m = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double marker = std::stod(rows[i][1]);
    largest_lift_m = std::max(largest_lift_m, std::fabs(sim.displayLiftAt_m(marker)));
    EXPECT_EQ(rows[i][4], "0.0000") << rows[i][0];  // the data's z, not the drawn one
  }
  EXPECT_GT(largest_lift_m, 0.1);  // the display does lift these markers
}

TEST(KinematicsCsv, ProgressCountsRowsAndCanStopTheWriter) {
  const QcTable table = testing::tableFrom(kFlatTrack);
  const Simulation sim(table, smallMesh());
  const std::vector<double> times = regularTimes(0.0, 60.0, 0.005);  // 12,001 rows
  std::vector<std::pair<std::size_t, std::size_t>> calls;
  std::ostringstream all;
  ASSERT_TRUE(writeKinematicsCsv(all, sim, table, times, [&](std::size_t done, std::size_t total) {
    calls.emplace_back(done, total);
    return true;
  }));
  ASSERT_GE(calls.size(), 3u);
  EXPECT_EQ(calls.front(), (std::pair<std::size_t, std::size_t>{0, times.size()}));
  EXPECT_EQ(calls.back(), (std::pair<std::size_t, std::size_t>{times.size(), times.size()}));
  for (std::size_t k = 1; k < calls.size(); ++k) EXPECT_GT(calls[k].first, calls[k - 1].first);
  EXPECT_EQ(csvRows(all.str()).size(), times.size() + 1);

  std::ostringstream stopped;
  std::size_t asked = 0;
  EXPECT_FALSE(writeKinematicsCsv(stopped, sim, table, times, [&](std::size_t, std::size_t) {
    return ++asked < 2;  // stop at the second call
  }));
  const std::size_t written = csvRows(stopped.str()).size() - 1;
  EXPECT_GT(written, 0u);
  EXPECT_LT(written, times.size() / 2);
}

}  // namespace
}  // namespace sharksim
