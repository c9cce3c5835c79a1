// sharksim-cli kinematics on real tracks: the step chosen for the track when --dt is not given
// (bounded rows on a long, dense track), --dt as before, and the timestamp and lon/lat columns
// added after the old ones.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "CliRunner.h"

namespace sharksim::testing {
namespace {

const std::vector<std::string> kOldColumns{"t_s",
                                           "marker",
                                           "x_m",
                                           "y_m",
                                           "z_m",
                                           "speed_m_s",
                                           "speed_bl_s",
                                           "heading_deg",
                                           "turn_deg",
                                           "vertical",
                                           "illegal",
                                           "tail_beat_hz",
                                           "tail_amplitude_bl",
                                           "tail_lateral_deg",
                                           "pitch_deg",
                                           "pectoral_alpha_deg",
                                           "pectoral_centre_deg",
                                           "pectoral_beta_deg"};

std::vector<std::string> withNewColumns() {
  std::vector<std::string> header = kOldColumns;
  for (const char* c : {"timestamp", "lon", "lat"}) header.push_back(c);
  return header;
}

std::size_t lineCount(const std::string& path) {
  std::ifstream in(path);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

TEST(CliKinematicsTracks, OldColumnsKeepTheirOrderAndTheNewOnesFollow) {
  // Local metres and seconds: nothing to add.
  const CliResult sample =
      runCli({"kinematics", dataFile("sample_leopard_shark_auv.csv"), "--to", "30"});
  ASSERT_EQ(sample.exit_status, 0) << sample.err;
  EXPECT_EQ(csvRows(sample.out)[0], kOldColumns);
  // Argos lon/lat with UTC date-times, and 6-hourly storm fixes.
  for (const std::string file :
       {"bearded_seal_argos_alaska.csv", "atlantic_storm_tracks_hurdat2.csv"}) {
    const CliResult r = runCli({"kinematics", dataFile(file), "--dt", "600"});
    ASSERT_EQ(r.exit_status, 0) << file << r.err;
    const auto rows = csvRows(r.out);
    ASSERT_GT(rows.size(), 2u) << file;
    EXPECT_EQ(rows[0], withNewColumns()) << file;
    for (std::size_t i = 1; i < rows.size(); ++i) {
      ASSERT_EQ(rows[i].size(), 21u) << file << " row " << i;
      EXPECT_EQ(rows[i][18].size(), 20u) << rows[i][18];  // 2011-06-16T22:55:10Z
      EXPECT_EQ(rows[i][18].back(), 'Z');
    }
  }
}

// The used fixes of `qc`'s table: individual,row,timestamp,t_s,x_m,y_m,z_m,lon,lat,...,used.
std::vector<std::vector<std::string>> usedFixes(const std::vector<std::string>& args) {
  std::vector<std::string> qc_args{"qc"};
  qc_args.insert(qc_args.end(), args.begin(), args.end());
  const CliResult qc = runCli(qc_args);
  EXPECT_EQ(qc.exit_status, 0) << qc.err;
  std::vector<std::vector<std::string>> used;
  const auto rows = csvRows(qc.out);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].back() == "1") used.push_back(rows[i]);
  }
  return used;
}

void expectRowsAtTheirFixes(const std::vector<std::string>& args, std::size_t min_fixes) {
  std::vector<std::string> kin_args{"kinematics"};
  kin_args.insert(kin_args.end(), args.begin(), args.end());
  kin_args.push_back("--at-fixes");
  const CliResult kin = runCli(kin_args);
  ASSERT_EQ(kin.exit_status, 0) << kin.err;
  const auto k = csvRows(kin.out);
  const auto used = usedFixes(args);
  ASSERT_GE(used.size(), min_fixes);
  ASSERT_EQ(k.size() - 1, used.size());
  double worst_deg = 0.0;
  for (std::size_t i = 0; i < used.size(); ++i) {
    const auto& row = k[i + 1];
    ASSERT_EQ(row.size(), 21u);
    EXPECT_EQ(row[18], used[i][2]) << "line " << used[i][1];  // the fix's own time stamp
    EXPECT_NEAR(std::stod(row[0]), std::stod(used[i][3]), 1e-3);
    // Both files round to 7 decimals; the path passes through the fix, the inverse
    // projection is exact to 1e-9 degrees.
    worst_deg = std::max({worst_deg, std::fabs(std::stod(row[19]) - std::stod(used[i][7])),
                          std::fabs(std::stod(row[20]) - std::stod(used[i][8]))});
  }
  EXPECT_LT(worst_deg, 1.5e-7);
}

TEST(CliKinematicsTracks, AtFixesRowsAreWhereAndWhenTheFixesWere) {
  // A seal over 290 days and 1,000 km (azimuthal equidistant frame), and a hurricane.
  expectRowsAtTheirFixes({dataFile("bearded_seal_argos_alaska.csv"), "--individual", "EB2011_3001"},
                         5000);
  // Hurricane Ivan, 2004: 78 six-hourly fixes over 11,000 km; storms outrun the Argos preset's
  // 2 m/s, so no speed filter.
  expectRowsAtTheirFixes({dataFile("atlantic_storm_tracks_hurdat2.csv"), "--individual",
                          "Ivan_2004", "--preset", "none"},
                         75);
  // The sample has neither column: lon/lat and timestamp only exist for input that had them.
  const CliResult sample =
      runCli({"kinematics", dataFile("sample_leopard_shark_auv.csv"), "--at-fixes"});
  EXPECT_EQ(csvRows(sample.out)[1].size(), 18u);
}

TEST(CliKinematicsTracks, DefaultStepIsATenthOfTheMedianInterval) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/seal.csv";
  // EB2011_3000: median fix interval 1199 s -> 119.9 s -> 100 s on the 1-2-5 ladder.
  const CliResult r =
      runCli({"kinematics", dataFile("bearded_seal_argos_alaska.csv"), "--out", out});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.err.find("default --dt 100 s (median fix interval 1199 s), rows: 250631"),
            std::string::npos)
      << r.err;
  const auto rows = csvRows(readFile(out));
  ASSERT_EQ(rows.size(), 250632u);
  EXPECT_EQ(rows[1][0], "0.000");
  EXPECT_EQ(rows[2][0], "100.000");
  EXPECT_EQ(rows[2][18], "2011-06-16T22:56:50Z");  // 22:55:10 + 100 s
  EXPECT_EQ(rows.back()[0], "25063000.000");
  // The sample's fixes are 2.7 s apart (median): 0.2 s.
  const CliResult sample =
      runCli({"kinematics", dataFile("sample_leopard_shark_auv.csv"), "--to", "10"});
  ASSERT_EQ(sample.exit_status, 0) << sample.err;
  EXPECT_EQ(csvRows(sample.out).size(), 52u);  // 0 .. 10 s every 0.2 s, and the header
  EXPECT_EQ(csvRows(sample.out)[2][0], "0.200");
  std::filesystem::remove_all(dir);
}

TEST(CliKinematicsTracks, DefaultStepOnALongDenseTrackStaysUnderAMillionRows) {
  // 376 days: 2,000 fixes a second apart (the median interval is 1 s), then one a day. At a tenth
  // of the median that would be 3.2e8 rows, which --dt 0.1 refuses; the default climbs the
  // 1-2-5 ladder to 50 s: 649,729 rows.
  const std::string dir = makeTempDir();
  std::ostringstream csv;
  csv << "t,x,y\n";
  for (int i = 0; i < 2000; ++i) csv << i << "," << 0.5 * i << ",0\n";
  for (int day = 1; day <= 376; ++day) csv << day * 86400 << "," << 1000.0 + 500.0 * day << ",0\n";
  const std::string input = dir + "/long.csv";
  writeFile(input, csv.str());
  const std::string out = dir + "/long_kinematics.csv";
  const CliResult r = runCli({"kinematics", input, "--preset", "none", "--out", out});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.err.find("default --dt 50 s"), std::string::npos) << r.err;
  EXPECT_EQ(lineCount(out), 649'730u);
  const CliResult old_default =
      runCli({"kinematics", input, "--preset", "none", "--dt", "0.1", "--out", dir + "/no.csv"});
  EXPECT_EQ(old_default.exit_status, 2);
  EXPECT_NE(old_default.err.find("--dt is too small for this time range (over 5e7 rows)"),
            std::string::npos)
      << old_default.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/no.csv"));
  std::filesystem::remove_all(dir);
}

TEST(CliKinematicsTracks, AnExplicitDtIsHonoured) {
  const CliResult r =
      runCli({"kinematics", dataFile("bearded_seal_argos_alaska.csv"), "--dt", "3600"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err.find("default --dt"), std::string::npos) << r.err;  // nothing chosen
  const auto rows = csvRows(r.out);
  ASSERT_EQ(rows.size(), 6963u);  // 25,063,000 s / 3600 = 6961.9: 6,962 rows and the header
  for (std::size_t i = 2; i < rows.size(); ++i) {
    ASSERT_NEAR(std::stod(rows[i][0]) - std::stod(rows[i - 1][0]), 3600.0, 1e-6);
  }
  EXPECT_EQ(rows[2][18], "2011-06-16T23:55:10Z");
}

}  // namespace
}  // namespace sharksim::testing
