#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "CliRunner.h"

namespace sharksim::testing {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(CliInfo, JsonOnTheSealFile) {
  const CliResult r = runCli({"info", dataFile("bearded_seal_argos_alaska.csv"), "--json"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["fixes"], 27547);
  ASSERT_EQ(j["individuals"].size(), 3u);
  const auto& seal = j["individuals"][0];
  EXPECT_EQ(seal["id"], "EB2011_3000");
  EXPECT_EQ(seal["fixes"], 9701);
  EXPECT_EQ(seal["start"], "2011-06-16T22:55:10Z");
  EXPECT_EQ(seal["end"], "2012-04-02T00:52:07Z");
  EXPECT_DOUBLE_EQ(seal["duration_s"].get<double>(), 25063017.0);  // Python datetime difference
  EXPECT_GT(seal["raw_length_m"].get<double>(), 1e6);
  // The used fixes' track is shorter than every valid fix's: the outliers' excursions are out.
  EXPECT_GT(seal["path_length_m"].get<double>(), 1e5);
  EXPECT_LT(seal["path_length_m"].get<double>(), seal["raw_length_m"].get<double>());
  EXPECT_GT(seal["median_interval_s"].get<double>(), 0.0);
  EXPECT_EQ(seal["flags"]["exact_duplicate"], 1);
  EXPECT_LT(seal["used"].get<int>(), 9701);
  for (const char* stage : {"parse", "georef", "qc"}) {
    EXPECT_TRUE(j["timings_ms"].contains(stage)) << stage;
    EXPECT_GE(j["timings_ms"][stage].get<double>(), 0.0);
  }
  EXPECT_GT(j["peak_rss_mb"].get<double>(), 1.0);
  // The largest individual's QC table and path: the fix and its QC columns (66 bytes), the path
  // (53) and the ground metric of a lon/lat track (24), less the knots QC excluded.
  EXPECT_GT(j["loaded_bytes_per_fix"].get<double>(), 66.0);
  EXPECT_LT(j["loaded_bytes_per_fix"].get<double>(), 143.5);
  EXPECT_GT(j["loaded_resident_mb"].get<double>(), 1.0);
  EXPECT_LE(j["loaded_resident_mb"].get<double>(), j["peak_rss_mb"].get<double>() + 1.0);
}

TEST(CliInfo, OneIndividualAndLocalTimes) {
  const CliResult r = runCli(
      {"info", dataFile("bearded_seal_argos_alaska.csv"), "--json", "--individual", "EB2011_3001"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["individuals"].size(), 1u);
  EXPECT_EQ(j["individuals"][0]["fixes"], 7581);

  const CliResult local = runCli({"info", dataFile("thesis_appendix_a.csv"), "--json"});
  ASSERT_EQ(local.exit_status, 0) << local.err;
  const auto k = nlohmann::json::parse(local.out);
  EXPECT_DOUBLE_EQ(k["individuals"][0]["start"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(k["individuals"][0]["end"].get<double>(), 6.254);
  EXPECT_DOUBLE_EQ(k["individuals"][0]["duration_s"].get<double>(), 6.254);
}

TEST(CliInfo, UnknownIndividualIsBadInput) {
  const CliResult r =
      runCli({"info", dataFile("bearded_seal_argos_alaska.csv"), "--individual", "nobody"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("EB2011_3000"), std::string::npos) << r.err;  // lists what there is
}

TEST(CliInfo, TextSummary) {
  const CliResult r = runCli({"info", dataFile("sample_leopard_shark_auv.csv")});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("678 fixes"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("exact_duplicate"), std::string::npos) << r.out;
}

TEST(CliQc, WritesOneRowPerFix) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/flags.csv";
  const CliResult r = runCli({"qc", dataFile("sample_leopard_shark_auv.csv"), "--out", out});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = lines(readFile(out));
  ASSERT_EQ(rows.size(), 679u);
  EXPECT_EQ(rows[0],
            "individual,row,timestamp,t_s,x_m,y_m,z_m,lon,lat,speed_m_s,flags,used,station");
  std::size_t unused = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    if (rows[i].compare(rows[i].size() - 2, 2, "0,") == 0) ++unused;  // used, then no station
  }
  EXPECT_EQ(unused, 9u);
  // Nothing but the output in the directory: the temporary file was renamed.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);
  std::filesystem::remove_all(dir);
}

TEST(CliQc, GeographicColumnsAndVmaxOverride) {
  const CliResult r = runCli({"qc", dataFile("bearded_seal_argos_alaska.csv"), "--individual",
                              "EB2011_3002", "--vmax", "1e9"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = lines(r.out);
  ASSERT_EQ(rows.size(), 10266u);
  EXPECT_EQ(rows[1].rfind("EB2011_3002,", 0), 0u) << rows[1];
  EXPECT_NE(rows[1].find("2011-06-18T03:37:50Z,0.000,0.000,0.000,0.000,-"), std::string::npos)
      << rows[1];
  EXPECT_EQ(r.out.find(",speed,"), std::string::npos);  // 1e9 m/s flags nothing
  const CliResult strict =
      runCli({"qc", dataFile("bearded_seal_argos_alaska.csv"), "--individual", "EB2011_3002"});
  EXPECT_NE(strict.out.find(",speed,"), std::string::npos);  // the 2 m/s default does
}

TEST(CliQc, BadInputExitsTwoAndWritesNothing) {
  const std::string dir = makeTempDir();
  const std::string bad = dir + "/bad.csv";
  writeFile(bad, "t,x,y\n0,1,2\n1,oops,3\n");
  const std::string out = dir + "/flags.csv";
  const CliResult r = runCli({"qc", bad, "--out", out});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("bad.csv:3: column 'x': expected a number, found 'oops'"), std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1);  // only bad.csv
  std::filesystem::remove_all(dir);
}

TEST(CliQc, SkipBadRowsWarnsPerRow) {
  const std::string dir = makeTempDir();
  const std::string bad = dir + "/bad.csv";
  writeFile(bad, "t,x,y\n0,1,2\n1,oops,3\n2,3\n3,4,5\n");
  const CliResult r = runCli({"qc", bad, "--skip-bad-rows"});
  EXPECT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.err.find("bad.csv:3"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("bad.csv:4"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.out).size(), 3u);
  std::filesystem::remove_all(dir);
}

TEST(CliQc, RefusesToOverwriteTheInput) {
  const std::string dir = makeTempDir();
  const std::string input = dir + "/track.csv";
  const std::string content = "t,x,y\n0,1,2\n1,2,3\n";
  writeFile(input, content);
  const CliResult r = runCli({"qc", input, "--out", input});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("input"), std::string::npos) << r.err;
  EXPECT_EQ(readFile(input), content);
  std::filesystem::remove_all(dir);
}

TEST(CliQc, UnwritableOutputIsAClearError) {
  const CliResult r =
      runCli({"qc", dataFile("thesis_appendix_a.csv"), "--out", "/nonexistent-dir/flags.csv"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("/nonexistent-dir/flags.csv"), std::string::npos) << r.err;
}

TEST(CliQc, FileErrorsExitTwo) {
  const std::string dir = makeTempDir();
  for (const auto& [path, text] : std::vector<std::pair<std::string, std::string>>{
           {dir + "/missing.csv", "no such file"},
           {dir, "is a directory"},
       }) {
    const CliResult r = runCli({"qc", path});
    EXPECT_EQ(r.exit_status, 2) << path;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
  }
  writeFile(dir + "/empty.csv", "");
  EXPECT_EQ(runCli({"info", dir + "/empty.csv"}).exit_status, 2);
  std::filesystem::remove_all(dir);
}

TEST(CliQc, OriginMovesTheLocalFrame) {
  // First seal fix is -163.03, 66.7; with the origin 0.001 deg of latitude south of it, the
  // first fix sits 111.52 m away (geodesic, python3-geographiclib). The seals span hundreds of
  // km, so the frame is the azimuthal equidistant one about the track centre, whose north is
  // not exactly +y here: check the distance, not the components.
  const CliResult r = runCli({"qc", dataFile("bearded_seal_argos_alaska.csv"), "--origin",
                              "66.699,-163.03", "--preset", "none"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const auto rows = lines(r.out);
  std::vector<std::string> cells;
  std::istringstream row(rows[1]);
  for (std::string c; std::getline(row, c, ',');) cells.push_back(c);
  ASSERT_GE(cells.size(), 6u);
  EXPECT_NEAR(std::hypot(std::stod(cells[4]), std::stod(cells[5])), 111.52, 0.05) << rows[1];
}

TEST(CliQc, BadOptionValuesAreUsageErrors) {
  const std::string file = dataFile("thesis_appendix_a.csv");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"qc", file, "--origin", "north"},
        std::vector<std::string>{"qc", file, "--origin", "95,0"},
        std::vector<std::string>{"qc", file, "--vmax", "-1"},
        std::vector<std::string>{"qc", file, "--preset", "seagull"},
        std::vector<std::string>{"qc", file, "--up-axis", "x"}}) {
    const CliResult r = runCli(args);
    EXPECT_EQ(r.exit_status, 2) << args[2] << " " << args[3];
    EXPECT_FALSE(r.err.empty());
  }
}

TEST(CliQc, PresetNoneAndGapOverride) {
  const std::string file = dataFile("sample_leopard_shark_auv.csv");
  const CliResult none = runCli({"info", file, "--json", "--preset", "none", "--gap", "1000"});
  ASSERT_EQ(none.exit_status, 0) << none.err;
  const auto j = nlohmann::json::parse(none.out)["individuals"][0];
  EXPECT_EQ(j["flags"]["speed"], 0);
  EXPECT_EQ(j["flags"]["gap_before"], 0);
  EXPECT_DOUBLE_EQ(j["gap_threshold_s"].get<double>(), 1000.0);
  EXPECT_EQ(j["qc"]["preset"], "none");
}

TEST(CliInfo, APresetThatDoesNotFitIsAWarningInTextJsonAndQc) {
  const std::string storms = dataFile("atlantic_storm_tracks_hurdat2.csv");
  const CliResult j = runCli({"info", storms, "--json", "--individual", "Nadine_2012"});
  ASSERT_EQ(j.exit_status, 0) << j.err;
  const auto storm = nlohmann::json::parse(j.out)["individuals"][0];
  ASSERT_EQ(storm["warnings"].size(), 1u);
  EXPECT_EQ(storm["warnings"][0]["code"], "speed_flags_implausible");
  const std::string message = storm["warnings"][0]["message"];
  EXPECT_NE(message.find("83 of 89 fixes"), std::string::npos) << message;
  EXPECT_NE(message.find("--vmax"), std::string::npos) << message;
  // The text says the same; qc says it on stderr and keeps stdout a clean CSV.
  const CliResult text = runCli({"info", storms, "--individual", "Nadine_2012"});
  EXPECT_NE(text.out.find("warning: " + message), std::string::npos) << text.out;
  const CliResult qc = runCli({"qc", storms, "--individual", "Nadine_2012"});
  ASSERT_EQ(qc.exit_status, 0);
  EXPECT_NE(qc.err.find("warning: Nadine_2012: " + message), std::string::npos) << qc.err;
  EXPECT_EQ(qc.out.find("warning"), std::string::npos);
  // The seals fit their preset: an empty list, not a missing key.
  const CliResult seal = runCli({"info", dataFile("bearded_seal_argos_alaska.csv"), "--json"});
  const auto seals = nlohmann::json::parse(seal.out);  // a temporary would die before the loop
  for (const auto& individual : seals["individuals"]) {
    ASSERT_TRUE(individual.contains("warnings"));
    EXPECT_TRUE(individual["warnings"].empty()) << individual["id"];
  }
}

TEST(CliInfo, TimesWithoutAZoneAreReadAsUtcAndSaidOnce) {
  const std::string dir = makeTempDir();
  writeFile(
      dir + "/plain.csv",
      "timestamp,lon,lat\n2011-06-16 22:55:10,-163.03,66.7\n2011-06-16 23:16:53,-163.06,66.71\n");
  writeFile(dir + "/zoned.csv",
            "timestamp,lon,lat\n2011-06-16T22:55:10Z,-163.03,66.7\n2011-06-16T23:16:53+00:00,-163."
            "06,66.71\n");
  const CliResult plain = runCli({"info", dir + "/plain.csv", "--json"});
  ASSERT_EQ(plain.exit_status, 0) << plain.err;
  const auto j = nlohmann::json::parse(plain.out);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_EQ(j["warnings"][0]["code"], "times_without_zone");
  EXPECT_EQ(j["individuals"][0]["start"], "2011-06-16T22:55:10Z");  // as UTC
  const CliResult text = runCli({"info", dir + "/plain.csv"});
  const std::string said = "warning: time stamps carry no time zone";
  const auto first = text.out.find(said);
  ASSERT_NE(first, std::string::npos) << text.out;
  EXPECT_EQ(text.out.find(said, first + 1), std::string::npos);  // once, not per fix
  const CliResult zoned = runCli({"info", dir + "/zoned.csv", "--json"});
  EXPECT_TRUE(nlohmann::json::parse(zoned.out)["warnings"].empty());
  // Movebank's times are UTC by definition: the seal file says nothing.
  const CliResult seal = runCli({"info", dataFile("bearded_seal_argos_alaska.csv"), "--json"});
  EXPECT_TRUE(nlohmann::json::parse(seal.out)["warnings"].empty());
}

}  // namespace
}  // namespace sharksim::testing
