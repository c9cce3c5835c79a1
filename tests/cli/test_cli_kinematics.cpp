#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "CliRunner.h"

namespace sharksim::testing {
namespace {

TEST(CliKinematics, RegularStepsWithTheDocumentedColumns) {
  const CliResult r = runCli({"kinematics", dataFile("sample_leopard_shark_auv.csv"), "--dt", "0.5",
                              "--from", "10", "--to", "20"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = csvRows(r.out);
  ASSERT_EQ(rows.size(), 22u);  // header + 21 steps
  const std::vector<std::string> header{"t_s",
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
  EXPECT_EQ(rows[0], header);
  EXPECT_EQ(rows[1][0], "10.000");
  EXPECT_EQ(rows[21][0], "20.000");
  double previous_marker = -1;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size());
    const double marker = std::stod(rows[i][1]);
    EXPECT_GE(marker, previous_marker);
    previous_marker = marker;
    const double speed = std::stod(rows[i][5]);
    EXPECT_GT(speed, 0.1);  // the sample swims at 0.3-1 m/s
    EXPECT_LT(speed, 1.5);
    EXPECT_EQ(rows[i][9], "holding");  // no depth
    // Table 4.1, 91-121 cm class for the default 1 m shark: 0.75-1.20 Hz.
    const double f = std::stod(rows[i][11]);
    EXPECT_GE(f, 0.75);
    EXPECT_LE(f, 1.20);
    EXPECT_LE(std::stod(rows[i][12]), 0.2);  // tail amplitude at most a fifth of the body
  }
}

TEST(CliKinematics, AtFixesPassesThroughTheQcPositions) {
  const std::string file = dataFile("sample_leopard_shark_auv.csv");
  const CliResult kin = runCli({"kinematics", file, "--at-fixes"});
  const CliResult qc = runCli({"qc", file});
  ASSERT_EQ(kin.exit_status, 0) << kin.err;
  ASSERT_EQ(qc.exit_status, 0) << qc.err;
  const auto k = csvRows(kin.out);
  const auto q = csvRows(qc.out);
  std::vector<std::vector<std::string>> used;
  for (std::size_t i = 1; i < q.size(); ++i) {
    if (q[i].back() == "1") used.push_back(q[i]);
  }
  ASSERT_EQ(k.size() - 1, used.size());
  for (std::size_t i = 0; i < used.size(); ++i) {
    // Same time origin and frame as qc: t_s, x_m, y_m agree.
    EXPECT_NEAR(std::stod(k[i + 1][0]), std::stod(used[i][3]), 1e-3);
    EXPECT_NEAR(std::stod(k[i + 1][2]), std::stod(used[i][4]), 1e-3);
    EXPECT_NEAR(std::stod(k[i + 1][3]), std::stod(used[i][5]), 1e-3);
    EXPECT_NEAR(std::stod(k[i + 1][1]), static_cast<double>(i), 1e-6);
  }
}

TEST(CliKinematics, SplineChoiceAndAtomicOutput) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/kin.csv";
  for (const std::string spline : {"thesis", "catmull-rom", "centripetal"}) {
    const CliResult r = runCli({"kinematics", dataFile("thesis_appendix_a.csv"), "--preset", "none",
                                "--spline", spline, "--out", out});
    ASSERT_EQ(r.exit_status, 0) << spline << r.err;
    EXPECT_EQ(csvRows(readFile(out)).size(), 64u) << spline;  // 0 .. 6.2 s every 0.1 s + header
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  EXPECT_EQ(
      runCli({"kinematics", dataFile("thesis_appendix_a.csv"), "--spline", "bezier"}).exit_status,
      2);
  EXPECT_EQ(runCli({"kinematics", dataFile("thesis_appendix_a.csv"), "--from", "5", "--to", "1"})
                .exit_status,
            2);
  std::filesystem::remove_all(dir);
}

TEST(CliKinematics, IllegalSpeedsFollowTheVmax) {
  // The thesis's points imply up to 3.3 m/s: with vmax 1 m/s some rows are illegal, with 100 none.
  const std::string file = dataFile("thesis_appendix_a.csv");
  const auto strict = csvRows(runCli({"kinematics", file, "--preset", "none", "--vmax", "1"}).out);
  const auto loose = csvRows(runCli({"kinematics", file, "--preset", "none", "--vmax", "100"}).out);
  std::size_t illegal_strict = 0, illegal_loose = 0;
  for (std::size_t i = 1; i < strict.size(); ++i) illegal_strict += strict[i][10] == "1";
  for (std::size_t i = 1; i < loose.size(); ++i) illegal_loose += loose[i][10] == "1";
  EXPECT_GT(illegal_strict, 10u);
  EXPECT_EQ(illegal_loose, 0u);
}

TEST(CliInfo, PathStageTimings) {
  const CliResult r = runCli({"info", dataFile("sample_leopard_shark_auv.csv"), "--json"});
  ASSERT_EQ(r.exit_status, 0);
  for (const char* stage : {"time_curve", "space_curve", "arc_length"}) {
    EXPECT_NE(r.out.find(std::string("\"") + stage + "\""), std::string::npos) << stage;
  }
}

}  // namespace
}  // namespace sharksim::testing
