// sharksim-cli batch against the single-file commands: the same bytes per individual, one
// summary row each, and a bad file reported and skipped while the rest finish.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "CliRunner.h"

namespace sharksim::testing {
namespace {

namespace fs = std::filesystem;

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// One CSV line's fields, RFC 4180 quotes understood (an error message may hold a comma), empty
// trailing fields kept.
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
      out.back() += '"';
      ++i;
    } else if (c == '"') {
      quoted = !quoted;
    } else if (c == ',' && !quoted) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

// summary.csv's rows by "file name|individual", as column name -> text.
std::map<std::string, std::map<std::string, std::string>> summaryRows(const std::string& dir) {
  std::istringstream text(readFile(dir + "/summary.csv"));
  std::string line;
  std::getline(text, line);
  const std::vector<std::string> header = fields(line);
  std::map<std::string, std::map<std::string, std::string>> out;
  while (std::getline(text, line)) {
    const std::vector<std::string> values = fields(line);
    EXPECT_EQ(values.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t c = 0; c < header.size() && c < values.size(); ++c) row[header[c]] = values[c];
    out[fs::path(row["file"]).filename().string() + "|" + row["individual"]] = row;
  }
  return out;
}

TEST(CliBatch, ABadFileIsReportedAndSkippedWhileTheRestGiveTheSingleCommandsBytes) {
  const std::string in = makeTempDir(), out = makeTempDir() + "/results";
  fs::copy_file(dataFile("sample_leopard_shark_auv.csv"), in + "/sample.csv");
  fs::copy_file(dataFile("bearded_seal_argos_alaska.csv"), in + "/seal.csv");
  write(in, "bad.csv", "t,x,y\n0,0,0\n1,abc,0\n");
  write(in, "notes.md", "not a track: not read\n");
  const CliResult r = runCli({"batch", in, "--out", out, "--dt", "3600", "--jobs", "3"});
  EXPECT_EQ(r.exit_status, 2) << r.err;  // the bad file, after the rest
  EXPECT_NE(r.err.find("bad.csv:3: column 'x': expected a number"), std::string::npos) << r.err;
  auto rows = summaryRows(out);
  ASSERT_EQ(rows.size(), 5u);  // the sample, the seal's three and bad.csv; notes.md is no track
  const auto bad = rows.at("bad.csv|");
  EXPECT_EQ(bad.at("status"), "failed");
  EXPECT_EQ(bad.at("error"), in + "/bad.csv:3: column 'x': expected a number, found 'abc'");
  EXPECT_EQ(bad.at("fixes"), "");  // unknown, not 0
  EXPECT_EQ(bad.at("qc_csv"), "");
  rows.erase("bad.csv|");
  for (const auto& [key, row] : rows) {
    EXPECT_EQ(row.at("status"), "ok") << key;
    const std::string input = in + "/" + key.substr(0, key.find('|'));
    std::vector<std::string> one{"--dt", "3600"};
    if (!row.at("individual").empty()) one = {"--individual", row.at("individual"), "--dt", "3600"};
    std::vector<std::string> qc{"qc", input, "--out", out + "/single.qc.csv"};
    if (!row.at("individual").empty()) qc.insert(qc.end(), {"--individual", row.at("individual")});
    ASSERT_EQ(runCli(qc).exit_status, 0);
    EXPECT_EQ(readFile(out + "/" + row.at("qc_csv")), readFile(out + "/single.qc.csv")) << key;
    std::vector<std::string> kinematics{"kinematics", input, "--out", out + "/single.k.csv"};
    kinematics.insert(kinematics.end(), one.begin(), one.end());
    ASSERT_EQ(runCli(kinematics).exit_status, 0);
    EXPECT_EQ(readFile(out + "/" + row.at("kinematics_csv")), readFile(out + "/single.k.csv"))
        << key;
  }
  // The counts are the QC table's (info --json gives the same per individual).
  const auto& seal = rows.at("seal.csv|EB2011_3000");
  EXPECT_EQ(seal.at("fixes"), "9701");
  EXPECT_EQ(seal.at("used"), "7714");
  EXPECT_EQ(seal.at("flag_speed"), "1404");
  EXPECT_EQ(seal.at("qc_csv"), "seal__EB2011_3000.qc.csv");
  EXPECT_EQ(rows.at("sample.csv|").at("qc_csv"), "sample.qc.csv");
}

// Speeds 1, 2, 3, 4 m/s into the used fixes 2-5: the percentiles by linear interpolation
// (numpy's default, R's type 7): p05 = 1 + 0.05 x 3 = 1.15, p50 = 2.5, p95 = 3.85.
TEST(CliBatch, SpeedPercentilesAreNumpysOfTheUsedFixesSpeeds) {
  const std::string in = makeTempDir(), out = makeTempDir();
  write(in, "walk.csv", "t,x,y\n0,0,0\n1,1,0\n2,3,0\n3,6,0\n4,10,0\n");
  const CliResult r = runCli(
      {"batch", in + "/walk.csv", "--out", out, "--vmax", "100", "--no-kinematics", "--quiet"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(r.err, "");  // --quiet
  const auto row = summaryRows(out).at("walk.csv|");
  EXPECT_EQ(row.at("used"), "5");
  EXPECT_DOUBLE_EQ(std::stod(row.at("speed_p05_m_s")), 1.15);
  EXPECT_DOUBLE_EQ(std::stod(row.at("speed_p50_m_s")), 2.5);
  EXPECT_DOUBLE_EQ(std::stod(row.at("speed_p95_m_s")), 3.85);
  EXPECT_DOUBLE_EQ(std::stod(row.at("speed_max_m_s")), 4.0);
  EXPECT_DOUBLE_EQ(std::stod(row.at("path_length_m")), 10.0);
  EXPECT_DOUBLE_EQ(std::stod(row.at("duration_s")), 4.0);
  EXPECT_EQ(row.at("kinematics_csv"), "");
  EXPECT_FALSE(fs::exists(out + "/walk.kinematics.csv"));
}

TEST(CliBatch, OneThreadAndManyGiveTheSameFilesAndSameNamesGetNumbers) {
  const std::string a = makeTempDir(), b = makeTempDir();
  const std::string text = "id,t,x,y\nA,0,0,0\nA,10,5,0\nB,0,0,0\nB,10,0,4\nB,20,0,9\n";
  write(a, "track.csv", text);
  write(b, "track.csv", text);  // the same name in another folder
  const std::string serial = makeTempDir(), parallel = makeTempDir();
  ASSERT_EQ(runCli({"batch", a, b + "/track.csv", "--out", serial, "-j", "1"}).exit_status, 0);
  ASSERT_EQ(runCli({"batch", a, b + "/track.csv", "--out", parallel, "-j", "4"}).exit_status, 0);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(serial))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  const std::vector<std::string> expected{"summary.csv",       "track_2__A.kinematics.csv",
                                          "track_2__A.qc.csv", "track_2__B.kinematics.csv",
                                          "track_2__B.qc.csv", "track__A.kinematics.csv",
                                          "track__A.qc.csv",   "track__B.kinematics.csv",
                                          "track__B.qc.csv"};
  std::vector<std::string> sorted_expected = expected;
  std::sort(sorted_expected.begin(), sorted_expected.end());
  EXPECT_EQ(names, sorted_expected);
  for (const auto& name : names)
    EXPECT_EQ(readFile(serial + "/" + name), readFile(parallel + "/" + name)) << name;
}

TEST(CliBatch, AnOutputThatIsAFileIsRefusedAndAnEmptyFolderGivesAnEmptySummary) {
  const std::string dir = makeTempDir();
  const std::string file = write(dir, "taken", "x");
  const CliResult r = runCli({"batch", dataFile("sample_leopard_shark_auv.csv"), "--out", file});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--out " + file + ": cannot make this directory"), std::string::npos)
      << r.err;
  EXPECT_EQ(readFile(file), "x");
  const std::string empty = makeTempDir(), out = makeTempDir();
  const CliResult none = runCli({"batch", empty, "--out", out});
  EXPECT_EQ(none.exit_status, 0) << none.err;
  EXPECT_EQ(csvRows(readFile(out + "/summary.csv")).size(), 1u);  // the header alone
}

// A run into its own input folder, twice: the second reads the tracks, not the first's tables.
TEST(CliBatch, ARunIntoItsInputFolderDoesNotReadItsOwnTablesNextTime) {
  const std::string dir = makeTempDir();
  write(dir, "walk.csv", "t,x,y\n0,0,0\n1,1,0\n2,3,0\n");
  ASSERT_EQ(runCli({"batch", dir, "--out", dir, "--quiet"}).exit_status, 0);
  const std::string first = readFile(dir + "/summary.csv");
  ASSERT_TRUE(fs::exists(dir + "/walk.qc.csv"));
  ASSERT_EQ(runCli({"batch", dir, "--out", dir, "--quiet"}).exit_status, 0);
  EXPECT_EQ(readFile(dir + "/summary.csv"), first);
  EXPECT_EQ(summaryRows(dir).size(), 1u);
}

}  // namespace
}  // namespace sharksim::testing
