// sharksim-cli render and video: image size, frame count and duration read back from the files
// (PNG header, ffprobe), the benchmark's report, and exit status 2 with nothing written for bad
// input. These need an X display (the ctest run is under xvfb-run).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "CliRunner.h"

namespace sharksim::testing {
namespace {

const std::string kSample = std::string(SHARKSIM_DATA_DIR) + "/sample_leopard_shark_auv.csv";
const std::string kThesis = std::string(SHARKSIM_DATA_DIR) + "/thesis_appendix_a.csv";

// Width and height from a PNG's IHDR chunk (bytes 16-23, big-endian).
std::pair<int, int> pngSize(const std::string& path) {
  const std::string bytes = readFile(path);
  if (bytes.size() < 24 || bytes.compare(1, 3, "PNG") != 0) return {0, 0};
  auto be32 = [&](std::size_t at) {
    int v = 0;
    for (std::size_t k = 0; k < 4; ++k) v = (v << 8) | static_cast<unsigned char>(bytes[at + k]);
    return v;
  };
  return {be32(16), be32(20)};
}

std::string capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe.get())) out.append(buffer, n);
  return out;
}

nlohmann::json probe(const std::string& video) {
  const std::string out = capture(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=width,height,nb_read_frames,codec_name -show_entries format=duration -of json '" +
      video + "'");
  return out.empty() ? nlohmann::json() : nlohmann::json::parse(out);
}

TEST(CliRender, WritesAPngOfTheAskedSizeForEveryView) {
  const std::string dir = makeTempDir();
  for (const std::string view : {"follow", "orbit", "top", "overview"}) {
    const std::string out = dir + "/shot " + view + ".png";
    const CliResult r = runCli({"render", kSample, "--time", "300", "--view", view, "--size",
                                "321x207", "--out", out, "--title", "Leopard shark"});
    ASSERT_EQ(r.exit_status, 0) << r.err;
    EXPECT_EQ(pngSize(out), std::make_pair(321, 207)) << view;
  }
}

TEST(CliRender, BadSizeTimeOrOutputIsExitTwoAndWritesNothing) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/shot.png";
  for (const std::string size : {"0x100", "100", "12x-4", "axb", "20000x10"}) {
    const CliResult r = runCli({"render", kSample, "--size", size, "--out", out});
    EXPECT_EQ(r.exit_status, 2) << size;
    EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
  }
  CliResult r = runCli({"render", kSample, "--out", dir + "/missing/shot.png"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("missing"), std::string::npos) << r.err;
  r = runCli({"render", kSample});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--out"), std::string::npos) << r.err;
  r = runCli({"render", kSample, "--view", "sideways", "--out", out});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(CliRender, BenchmarkReportsMedianAndP95FrameTimes) {
  const CliResult r = runCli({"render", kThesis, "--benchmark", "12", "--size", "320x180"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_NE(r.out.find("frames 12\n"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("size 320x180\n"), std::string::npos) << r.out;
  const auto median_at = r.out.find("median_ms ");
  const auto p95_at = r.out.find("p95_ms ");
  ASSERT_NE(median_at, std::string::npos);
  ASSERT_NE(p95_at, std::string::npos);
  const double median = std::stod(r.out.substr(median_at + 10));
  const double p95 = std::stod(r.out.substr(p95_at + 7));
  EXPECT_GT(median, 0.0);
  EXPECT_GE(p95, median);
}

TEST(CliRender, SwimsARiggedGltfSharkOrSaysWhyNot) {
  const std::string dir = makeTempDir();
  const std::string model = dir + "/shark.glb";
  ASSERT_EQ(runCli({"model", "--out", model}).exit_status, 0);
  CliResult r = runCli(
      {"render", kThesis, "--model", model, "--size", "200x120", "--out", dir + "/with model.png"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_EQ(pngSize(dir + "/with model.png"), std::make_pair(200, 120));
  writeFile(dir + "/not a model.glb", "solid cube\n");
  r = runCli({"render", kThesis, "--model", dir + "/not a model.glb", "--out", dir + "/x.png"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--model"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not a model.glb"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}

TEST(CliVideo, FrameCountSizeAndDurationAsAsked) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/clip one.mp4";
  const CliResult r = runCli({"video", kSample, "--out", out, "--from", "100", "--to", "103",
                              "--fps", "10", "--size", "320x180"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  const nlohmann::json info = probe(out);
  ASSERT_TRUE(info.contains("streams")) << "ffprobe could not read " << out;
  const auto& stream = info["streams"][0];
  EXPECT_EQ(stream["codec_name"], "h264");
  EXPECT_EQ(stream["width"], 320);
  EXPECT_EQ(stream["height"], 180);
  EXPECT_EQ(std::stoi(stream["nb_read_frames"].get<std::string>()), 30);
  EXPECT_NEAR(std::stod(info["format"]["duration"].get<std::string>()), 3.0, 0.15);
}

TEST(CliVideo, SpeedDividesTheFramesAndOgvIsTheora) {
  const std::string dir = makeTempDir();
  const std::string out = dir + "/clip.ogv";
  const CliResult r = runCli({"video", kSample, "--out", out, "--from", "0", "--to", "40",
                              "--speed", "10", "--fps", "5", "--size", "160x96", "--quiet"});
  ASSERT_EQ(r.exit_status, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const nlohmann::json info = probe(out);
  ASSERT_TRUE(info.contains("streams"));
  EXPECT_EQ(info["streams"][0]["codec_name"], "theora");
  EXPECT_EQ(std::stoi(info["streams"][0]["nb_read_frames"].get<std::string>()), 20);
}

TEST(CliVideo, BadRangeOrNameIsExitTwoAndWritesNothing) {
  const std::string dir = makeTempDir();
  CliResult r = runCli({"video", kSample, "--out", dir + "/a.mp4", "--from", "50", "--to", "20"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find("--to"), std::string::npos) << r.err;
  r = runCli({"video", kSample, "--out", dir + "/a.avi"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_NE(r.err.find(".mp4 or .ogv"), std::string::npos) << r.err;
  r = runCli({"video", kSample, "--out", dir + "/no/such/dir/a.mp4", "--to", "1"});
  EXPECT_EQ(r.exit_status, 2);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace sharksim::testing
