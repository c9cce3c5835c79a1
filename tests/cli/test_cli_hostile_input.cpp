// What fuzzing and hostile input found (issue 14), each as its reproducer: exit 2 naming the
// file, or a correct result; never memory in an output, a replaced input or device, or a hang.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "CliRunner.h"

namespace sharksim::testing {
namespace {

// Every cell of a CSV is empty or a number (or one of the known text columns), and no byte is
// a NUL or other control character.
void expectCleanCsv(const std::string& text, std::size_t text_columns_from = 99) {
  for (char c : text) {
    ASSERT_TRUE(c == '\n' || static_cast<unsigned char>(c) >= 0x20) << "control byte in output";
  }
  EXPECT_EQ(text.find("nan"), std::string::npos);
  const auto rows = csvRows(text);
  for (std::size_t r = 1; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < rows[r].size() && c < text_columns_from; ++c) {
      const std::string& cell = rows[r][c];
      if (cell.empty()) continue;
      std::size_t used = 0;
      EXPECT_NO_THROW((void)std::stod(cell, &used)) << "row " << r << " column " << c;
      EXPECT_EQ(used, cell.size()) << cell;
    }
  }
}

// A small valid track in `dir`, for tests about outputs.
std::string threeFixTrack(const std::string& dir) {
  const std::string track = dir + "/track.csv";
  writeFile(track, "t,x,y\n0,0,0\n1,1,0\n2,2,0\n");
  return track;
}

TEST(CliHostileInput, HugeNumbersAreWrittenAsNumbersNeverAsMemory) {
  const std::string dir = makeTempDir();
  writeFile(dir + "/x.csv", "t,x,y\n0,1e61,0\n1,1e61,1\n2,3,4\n3,4,5\n");
  writeFile(dir + "/t.csv", "t,x,y\n0,0,0\n1e61,1,1\n2,2,2\n3,3,3\n");
  writeFile(dir + "/lon.csv",
            "timestamp,lon,lat\n2020-01-01T00:00:00Z,-1e300,10\n"
            "2020-01-01T01:00:00Z,10,10\n2020-01-01T02:00:00Z,10.1,10\n");
  for (const char* name : {"/x.csv", "/t.csv"}) {
    const CliResult qc = runCli({"qc", dir + name});
    ASSERT_EQ(qc.exit_status, 0) << qc.err;
    expectCleanCsv(qc.out, 10);  // flags, used and station are text
    const CliResult k = runCli({"kinematics", dir + name});
    ASSERT_EQ(k.exit_status, 0) << k.err;
    expectCleanCsv(k.out, 9);  // vertical is text
  }
  const CliResult lon = runCli({"qc", dir + "/lon.csv"});
  ASSERT_EQ(lon.exit_status, 0) << lon.err;
  EXPECT_NE(lon.out.find(",-1e+300,"), std::string::npos) << lon.out;  // flagged, and shown
  EXPECT_NE(lon.out.find("invalid"), std::string::npos);
  const CliResult info = runCli({"info", dir + "/x.csv", "--json"});
  ASSERT_EQ(info.exit_status, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["individuals"][0]["flags"]["invalid"], 2);
}

TEST(CliHostileInput, RenderAndVideoRefuseToReplaceTheirInput) {
  const std::string dir = makeTempDir();
  const std::string track = dir + "/track.csv";
  const std::string text = "t,x,y\n0,0,0\n1,1,0\n2,2,0\n3,3,1\n";
  writeFile(track, text);
  std::filesystem::create_symlink(track, dir + "/alias.png");
  for (const std::string& out :
       {track, dir + "/alias.png",
        dir + "/../" + std::filesystem::path(dir).filename().string() + "/track.csv"}) {
    const CliResult render = runCli({"render", track, "--out", out, "--size", "64x48"});
    EXPECT_EQ(render.exit_status, 2) << out << render.err;
    EXPECT_NE(render.err.find("refusing to overwrite the input"), std::string::npos) << render.err;
    const CliResult video = runCli({"video", track, "--out", out, "--size", "64x48"});
    EXPECT_EQ(video.exit_status, 2) << out << video.err;
    EXPECT_EQ(readFile(track), text);
  }
}

TEST(CliHostileInput, AHugeTimeIsInvalidNotAnEndlessIntegral) {
  const std::string dir = makeTempDir();
  writeFile(dir + "/hang.csv", "t,x,y\n0,0,0\n1,1,1\n1e19,2,2\n");
  writeFile(dir + "/span.csv", "t,x,y\n-1e308,0,0\n0,1,1\n1e308,2,2\n3,3,3\n");
  const CliResult k = runCli({"kinematics", dir + "/hang.csv", "--at-fixes"});
  ASSERT_EQ(k.exit_status, 0) << k.err;
  EXPECT_EQ(csvRows(k.out).size(), 3u);  // the two valid fixes
  const CliResult span = runCli({"kinematics", dir + "/span.csv", "--at-fixes"});
  ASSERT_EQ(span.exit_status, 0) << span.err;
  EXPECT_EQ(csvRows(span.out).size(), 3u);
  expectCleanCsv(span.out, 9);
}

TEST(CliHostileInput, LocalCoordinatesBeyondTheEarthAreInvalid) {
  const std::string dir = makeTempDir();
  writeFile(dir + "/far.csv", "t,x,y\n0,0,0\n1,1e308,0\n2,2,0\n3,3,0\n4,4,1e9\n5,5,0\n");
  const CliResult info = runCli({"info", dir + "/far.csv", "--json"});
  ASSERT_EQ(info.exit_status, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["individuals"][0]["flags"]["invalid"], 2);
  const CliResult k = runCli({"kinematics", dir + "/far.csv"});
  ASSERT_EQ(k.exit_status, 0) << k.err;
  expectCleanCsv(k.out, 9);
  // UTM northings (up to 10,000 km) stay valid.
  writeFile(dir + "/utm.csv", "t,x,y\n0,500000,9999000\n1,500001,9999000\n2,500002,9999001\n");
  const CliResult utm = runCli({"info", dir + "/utm.csv", "--json"});
  EXPECT_EQ(nlohmann::json::parse(utm.out)["individuals"][0]["flags"]["invalid"], 0);
}

TEST(CliHostileInput, InfoJsonSurvivesBytesThatAreNotUtf8) {
  const std::string dir = makeTempDir();
  const std::string name = dir +
                           "/tr\xff\xfe"
                           "ck.csv";
  writeFile(name, "t,x,y,id\n0,0,0,\xc3\x28\n1,1,0,\xc3\x28\n2,2,0,\xc3\x28\n");
  const CliResult info = runCli({"info", name, "--json"});
  ASSERT_EQ(info.exit_status, 0) << info.err;
  const auto j = nlohmann::json::parse(info.out);
  EXPECT_EQ(j["individuals"][0]["id"], "\xef\xbf\xbd(");  // U+FFFD for the bad byte
}

TEST(CliHostileInput, DevicesAndFifosAreNeverReplaced) {
  const std::string dir = makeTempDir();
  const std::string track = threeFixTrack(dir);
  const std::string fifo = dir + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& out : {std::string("/dev/null"), fifo}) {
    const CliResult qc = runCli({"qc", track, "--out", out});
    EXPECT_EQ(qc.exit_status, 2) << out;
    EXPECT_NE(qc.err.find("not a regular file"), std::string::npos) << qc.err;
  }
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  ASSERT_EQ(::stat(fifo.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
}

TEST(CliHostileInput, TheLongestLegalOutputNameWorks) {
  const std::string dir = makeTempDir();
  const std::string track = threeFixTrack(dir);
  const std::string out = dir + "/" + std::string(251, 'q') + ".csv";  // 255 bytes
  const CliResult qc = runCli({"qc", track, "--out", out});
  ASSERT_EQ(qc.exit_status, 0) << qc.err;
  EXPECT_EQ(csvRows(readFile(out)).size(), 4u);
  std::size_t leftovers = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    leftovers += entry.path().filename().string().rfind(".sharksim-", 0) == 0;
  }
  EXPECT_EQ(leftovers, 0u);
}

// Finding 10: a FIFO input with no writer blocked for ever.
TEST(CliHostileInput, AFifoOrDeviceInputIsRefusedAtOnce) {
  const std::string dir = makeTempDir();
  const std::string fifo = dir + "/pipe.csv";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  for (const std::string& input : {fifo, std::string("/dev/zero")}) {
    const CliResult info = runCli({"info", input});
    EXPECT_EQ(info.exit_status, 2) << input;
    EXPECT_NE(info.err.find("is not a regular file"), std::string::npos) << info.err;
    EXPECT_NE(info.err.find(input), std::string::npos) << info.err;
  }
}

// Finding 13: a CSV whose first header cell begins with MATLAB is a CSV.
TEST(CliHostileInput, ACsvHeaderSayingMatlabIsReadAsCsv) {
  const std::string dir = makeTempDir();
  writeFile(dir + "/m.csv", "MATLAB_t,x,y,t\n0,0,0,0\n1,1,0,1\n2,2,0,2\n");
  const CliResult info = runCli({"info", dir + "/m.csv", "--json"});
  ASSERT_EQ(info.exit_status, 0) << info.err;
  EXPECT_EQ(nlohmann::json::parse(info.out)["format"], "csv");
}

// Finding 13: a NUL after the first 64 KiB cut the message short (and an id could carry one
// into every output, which the fuzz target found).
TEST(CliHostileInput, ANulByteAnywhereIsNamedByLine) {
  const std::string dir = makeTempDir();
  std::string text = "t,x,y,id\n";
  for (int k = 0; k < 8000; ++k) text += std::to_string(k) + ",1.5,2.5,a\n";  // > 64 KiB
  text += "8000,1,2,b";
  text += '\0';
  text += "c\n";
  writeFile(dir + "/nul.csv", text);
  const CliResult info = runCli({"info", dir + "/nul.csv"});
  EXPECT_EQ(info.exit_status, 2);
  EXPECT_NE(info.err.find(dir + "/nul.csv:8002: NUL byte at character 11"), std::string::npos)
      << info.err;
}

// Finding 7: out of memory was a bare std::bad_alloc, or std::terminate when one half of the
// two-thread parse failed. A machine too small for the file (here an address space of 200 MB,
// where the sample needs under 100 MB and this 3,000,000-fix file about 300 MB; sharksim-cli
// maps no VTK or GDAL, which took 250 MB of address space before the file) gets the file named,
// exit 2, and no output.
TEST(CliHostileInput, AFileLargerThanMemoryIsNamedNotACrash) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer reserves terabytes of address space: RLIMIT_AS cannot apply";
#else
  const std::string dir = makeTempDir();
  {
    std::ofstream out(dir + "/big.csv");
    out << "t,x,y\n";
    for (int k = 0; k < 3000000; ++k) out << k << ',' << 0.5 * k << ',' << (k % 100) * 0.3 << '\n';
  }
  const std::size_t limit = 200u << 20;
  const CliResult sample = runCli({"info", dataFile("sample_leopard_shark_auv.csv")}, limit);
  ASSERT_EQ(sample.exit_status, 0) << "the limit leaves room to start: " << sample.err;
  const CliResult qc = runCli({"qc", dir + "/big.csv", "--out", dir + "/qc.csv"}, limit);
  EXPECT_EQ(qc.exit_status, 2);
  EXPECT_NE(qc.err.find(dir + "/big.csv: not enough memory to read this file"), std::string::npos)
      << qc.err;
  EXPECT_EQ(qc.err.find("terminate"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir + "/qc.csv"));
#endif
}

// The memory rule (docs/reliability.md): no input under 1 MB takes the process past 300 MB.
// The densest 1 MB CSVs: the most fixes (6 bytes a row), the most individuals (one fix each;
// info held them all as one JSON document, 672 MB), the widest header (refused: a line is at
// most 64 KiB).
TEST(CliHostileInput, NoInputUnderAMegabyteTakesThreeHundredMegabytes) {
  const std::string dir = makeTempDir();
  std::string rows = "t,x,y\n", ids = "t,x,y,id\n", wide = "t,x,y";
  for (int k = 0; rows.size() < 1000000 - 16; ++k) rows += std::to_string(k) + ",1,0\n";
  for (int k = 0; ids.size() < 1000000 - 16; ++k) ids += "0,0,0," + std::to_string(k) + "\n";
  for (int k = 0; wide.size() < 1000000 - 32; ++k) wide += ",c" + std::to_string(k);
  wide += "\n0,0,0\n1,1,1\n";
  const std::vector<std::string> files = {dir + "/rows.csv", dir + "/ids.csv", dir + "/wide.csv"};
  writeFile(files[0], rows);
  writeFile(files[1], ids);
  writeFile(files[2], wide);
  for (const std::string& file : files) {
    const int expected_status = file == files[2] ? 2 : 0;
    const std::vector<std::vector<std::string>> commands = {
        {"info", file, "--json"},
        {"qc", file, "--out", dir + "/qc.csv"},
        {"kinematics", file, "--out", dir + "/k.csv"},
        {"render", file, "--out", dir + "/r.png", "--size", "320x240"}};
    for (const auto& command : commands) {
      const CliResult result = runCli(command);
      EXPECT_EQ(result.exit_status, expected_status)
          << command[0] << " " << file << ": " << result.err;
#if !defined(__SANITIZE_ADDRESS__)  // the sanitizers' shadow memory is not the product's
      EXPECT_LT(result.peak_rss_kb, 300 * 1024) << command[0] << " " << file;
#endif
    }
  }
}

}  // namespace
}  // namespace sharksim::testing
