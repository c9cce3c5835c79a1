// VideoEncoder: files read back with ffprobe / decoded with ffmpeg, failures that leave nothing
// behind. ffmpeg and ffprobe are project dependencies (scripts/setup.sh): without them these tests
// fail, they do not skip.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "render/VideoEncoder.h"

extern char** environ;

namespace sharksim::render {
namespace {

namespace fs = std::filesystem;

struct Rgb {
  int r, g, b;
};
constexpr Rgb kTop{220, 40, 40};     // upper half of every frame
constexpr Rgb kBottom{40, 40, 220};  // lower half
constexpr Rgb kBar{40, 200, 40};     // a vertical bar that moves right by 4 pixels a frame
constexpr int kBarWidth = 16;

int barLeft(int frame, int width) {
  return (frame * 4) % (width - kBarWidth);
}

// Frame `k` in the requested row order: the picture (top red, bottom blue, moving bar) is the
// same either way, so a wrong flip shows up as red at the bottom of the decoded frame.
std::vector<unsigned char> makeFrame(int width, int height, int k, bool bottom_row_first) {
  std::vector<unsigned char> rgb(static_cast<std::size_t>(width) * height * 3);
  for (int row = 0; row < height; ++row) {
    const int y = bottom_row_first ? height - 1 - row : row;  // y counts from the top
    for (int x = 0; x < width; ++x) {
      const bool bar = x >= barLeft(k, width) && x < barLeft(k, width) + kBarWidth;
      const Rgb c = bar ? kBar : (y < height / 2 ? kTop : kBottom);
      unsigned char* p = &rgb[(static_cast<std::size_t>(row) * width + x) * 3];
      p[0] = static_cast<unsigned char>(c.r);
      p[1] = static_cast<unsigned char>(c.g);
      p[2] = static_cast<unsigned char>(c.b);
    }
  }
  return rgb;
}

struct Run {
  int status = -1;
  std::string out;
};

// Runs a program without a shell and returns its exit status and stdout.
Run run(const std::vector<std::string>& args) {
  int out[2];
  if (::pipe(out) != 0) throw std::runtime_error("pipe failed");
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int spawned = ::posix_spawnp(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  Run result;
  if (spawned != 0) {
    ::close(out[0]);
    return result;
  }
  char buffer[65536];
  ssize_t n;
  while ((n = ::read(out[0], buffer, sizeof buffer)) > 0) result.out.append(buffer, n);
  ::close(out[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

// Fails the test (returns false) when a tool the project depends on is missing.
bool haveTool(const char* name) {
  if (!VideoEncoder::findFfmpeg(name).empty()) return true;
  ADD_FAILURE() << name << " not found on PATH; it is a project dependency (scripts/setup.sh)";
  return false;
}

// An empty directory for one test, kept afterwards so a human can play the videos. The name has
// a space and quotes: no shell may ever see it.
fs::path freshDir(const std::string& name) {
  const fs::path dir = fs::path(SHARKSIM_RENDER_OUTPUT_DIR) / "video" / (name + " 'q\" dir");
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::vector<std::string> listDir(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

void encode(const fs::path& path, VideoOptions options, int frames) {
  VideoEncoder encoder(path.string(), options);
  for (int k = 0; k < frames; ++k) {
    encoder.addFrame(makeFrame(options.width, options.height, k, options.bottom_row_first).data());
  }
  encoder.finish();
}

struct Probe {
  int width = 0, height = 0, frames = 0;
  double duration = 0;
  std::string codec, pix_fmt;
};

Probe probe(const fs::path& path) {
  const Run r = run({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
                     "-show_entries", "stream=width,height,nb_read_frames,codec_name,pix_fmt",
                     "-show_entries", "format=duration", "-of", "json", path.string()});
  if (r.status != 0) throw std::runtime_error("ffprobe failed on " + path.string());
  const auto json = nlohmann::json::parse(r.out);
  const auto& stream = json.at("streams").at(0);
  Probe p;
  p.width = stream.at("width").get<int>();
  p.height = stream.at("height").get<int>();
  p.frames = std::stoi(stream.at("nb_read_frames").get<std::string>());
  p.codec = stream.at("codec_name").get<std::string>();
  p.pix_fmt = stream.at("pix_fmt").get<std::string>();
  p.duration = std::stod(json.at("format").at("duration").get<std::string>());
  return p;
}

// Frame `n` decoded to top-row-first RGB.
std::vector<unsigned char> decodeFrame(const fs::path& path, int n) {
  const Run r = run({"ffmpeg", "-v", "error", "-i", path.string(), "-vf",
                     "select=eq(n\\," + std::to_string(n) + ")", "-frames:v", "1", "-f", "rawvideo",
                     "-pix_fmt", "rgb24", "-"});
  if (r.status != 0) throw std::runtime_error("ffmpeg could not decode " + path.string());
  return {r.out.begin(), r.out.end()};
}

void expectColourAt(const std::vector<unsigned char>& rgb, int width, int x, int y, const Rgb& want,
                    const char* what) {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  ASSERT_LT(i + 2, rgb.size());
  const int tolerance = 20;  // 4:2:0 chroma and quantisation, sampled away from edges
  EXPECT_NEAR(rgb[i], want.r, tolerance) << what << " at " << x << "," << y;
  EXPECT_NEAR(rgb[i + 1], want.g, tolerance) << what << " at " << x << "," << y;
  EXPECT_NEAR(rgb[i + 2], want.b, tolerance) << what << " at " << x << "," << y;
}

// Frame 15 of a 160x120 video: top red, bottom blue, bar at barLeft(15).
void expectFrame15(const fs::path& path, int width, int height) {
  const auto rgb = decodeFrame(path, 15);
  ASSERT_EQ(rgb.size(), static_cast<std::size_t>(width) * height * 3);
  const int bar = barLeft(15, 160) + kBarWidth / 2;
  expectColourAt(rgb, width, 130, 20, kTop, "upper half");
  expectColourAt(rgb, width, 130, 100, kBottom, "lower half");
  expectColourAt(rgb, width, bar, 20, kBar, "bar");
  expectColourAt(rgb, width, bar, 100, kBar, "bar");
  expectColourAt(rgb, width, bar + kBarWidth, 20, kTop, "right of the bar");
}

VideoOptions small(bool bottom_row_first = true) {
  VideoOptions options;
  options.width = 160;
  options.height = 120;
  options.fps = 10;
  options.bottom_row_first = bottom_row_first;
  return options;
}

TEST(VideoEncoder, Mp4HasTheSizeFrameCountDurationAndCodecAsked) {
  if (!haveTool("ffmpeg") || !haveTool("ffprobe")) return;
  const fs::path path = freshDir("mp4") / "moving bar 'x'.mp4";
  VideoEncoder encoder(path.string(), small());
  EXPECT_EQ(encoder.backend(), "ffmpeg");
  for (int k = 0; k < 30; ++k) encoder.addFrame(makeFrame(160, 120, k, true).data());
  EXPECT_EQ(encoder.framesWritten(), 30u);
  EXPECT_FALSE(fs::exists(path)) << "the video must not appear before finish()";
  encoder.finish();
  ASSERT_TRUE(fs::exists(path));
  EXPECT_EQ(listDir(path.parent_path()).size(), 1u) << "temporary file left behind";
  const Probe p = probe(path);
  EXPECT_EQ(p.width, 160);
  EXPECT_EQ(p.height, 120);
  EXPECT_EQ(p.frames, 30);
  EXPECT_NEAR(p.duration, 3.0, 0.1);
  EXPECT_EQ(p.codec, "h264");
  EXPECT_EQ(p.pix_fmt, "yuv420p");
}

TEST(VideoEncoder, Mp4ColoursAndRowOrderSurviveBothInputOrders) {
  if (!haveTool("ffmpeg")) return;
  for (const bool bottom_first : {true, false}) {
    SCOPED_TRACE(bottom_first ? "bottom row first" : "top row first");
    const fs::path path = freshDir(bottom_first ? "mp4 bottom" : "mp4 top") / "bar.mp4";
    encode(path, small(bottom_first), 30);
    expectFrame15(path, 160, 120);
  }
}

TEST(VideoEncoder, OgvIsTheoraWithEveryFrameAndTheRightColours) {
  if (!haveTool("ffmpeg") || !haveTool("ffprobe")) return;
  for (const bool bottom_first : {true, false}) {
    SCOPED_TRACE(bottom_first ? "bottom row first" : "top row first");
    const fs::path path = freshDir(bottom_first ? "ogv bottom" : "ogv top") / "bar.ogv";
    VideoEncoder encoder(path.string(), small(bottom_first));
    EXPECT_EQ(encoder.backend(), "vtk-ogg");
    for (int k = 0; k < 30; ++k) encoder.addFrame(makeFrame(160, 120, k, bottom_first).data());
    encoder.finish();
    EXPECT_EQ(listDir(path.parent_path()).size(), 1u) << "temporary file left behind";
    const Probe p = probe(path);
    EXPECT_EQ(p.codec, "theora");
    EXPECT_EQ(p.width, 160);
    EXPECT_EQ(p.height, 120);
    EXPECT_EQ(p.frames, 30);
    EXPECT_EQ(p.pix_fmt, "yuv420p");
    expectFrame15(path, 160, 120);
  }
}

TEST(VideoEncoder, OddSizesArePaddedForMp4AndKeptForOgv) {
  if (!haveTool("ffmpeg") || !haveTool("ffprobe")) return;
  VideoOptions options = small();
  options.width = 161;
  options.height = 121;
  const fs::path dir = freshDir("odd");
  {
    VideoEncoder encoder((dir / "odd.mp4").string(), options);
    EXPECT_EQ(encoder.encodedWidth(), 162);
    EXPECT_EQ(encoder.encodedHeight(), 122);
  }
  encode(dir / "odd.mp4", options, 30);
  const Probe mp4 = probe(dir / "odd.mp4");
  EXPECT_EQ(mp4.width, 162);
  EXPECT_EQ(mp4.height, 122);
  EXPECT_EQ(mp4.frames, 30);
  // The picture sits top-left, unscaled; the padding column and row are black.
  const auto rgb = decodeFrame(dir / "odd.mp4", 15);
  ASSERT_EQ(rgb.size(), 162u * 122u * 3u);
  expectColourAt(rgb, 162, 150, 2, kTop, "top-right corner of the picture");
  expectColourAt(rgb, 162, 150, 118, kBottom, "bottom-right corner of the picture");
  // The padding is black in luma; its chroma is shared (4:2:0) with the picture's last row.
  for (const auto& [x, y] : {std::pair{80, 121}, std::pair{161, 30}}) {
    const unsigned char* p = &rgb[(static_cast<std::size_t>(y) * 162 + x) * 3];
    EXPECT_LT(0.299 * p[0] + 0.587 * p[1] + 0.114 * p[2], 24) << "padding at " << x << "," << y;
  }

  encode(dir / "odd.ogv", options, 30);
  const Probe ogv = probe(dir / "odd.ogv");
  EXPECT_EQ(ogv.width, 161);
  EXPECT_EQ(ogv.height, 121);
  EXPECT_EQ(ogv.frames, 30);
}

TEST(VideoEncoder, UnwritableOutputThrowsBeforeAnyFrameAndLeavesNothing) {
  const fs::path dir = freshDir("unwritable");
  const fs::path missing = dir / "no such dir" / "out.mp4";
  try {
    VideoEncoder encoder(missing.string(), small());
    FAIL() << "a missing directory was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("No such file"), std::string::npos) << e.what();
  }
  // root writes through any permission bit: /sys refuses new files even to root.
  fs::path locked = dir / "read only";
  if (::geteuid() == 0) {
    locked = "/sys";
  } else {
    fs::create_directory(locked);
    fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  }
  const auto before = listDir(locked);
  for (const char* name : {"out.mp4", "out.ogv"}) {
    EXPECT_THROW(VideoEncoder((locked / name).string(), small()), std::runtime_error) << name;
  }
  EXPECT_EQ(listDir(locked), before);
  if (::geteuid() != 0) fs::permissions(locked, fs::perms::owner_all);
  EXPECT_EQ(listDir(dir).size(), ::geteuid() == 0 ? 0u : 1u);
}

TEST(VideoEncoder, BadArgumentsAreInvalid) {
  const std::string mp4 = (freshDir("arguments") / "x.mp4").string();
  auto with = [](auto change) {
    VideoOptions options = small();
    change(options);
    return options;
  };
  EXPECT_THROW(VideoEncoder(mp4, with([](VideoOptions& o) { o.width = 0; })),
               std::invalid_argument);
  EXPECT_THROW(VideoEncoder(mp4, with([](VideoOptions& o) { o.height = -2; })),
               std::invalid_argument);
  EXPECT_THROW(VideoEncoder(mp4, with([](VideoOptions& o) { o.fps = 0; })), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(mp4, with([](VideoOptions& o) { o.fps = -10; })),
               std::invalid_argument);
  EXPECT_THROW(VideoEncoder(mp4, with([](VideoOptions& o) { o.fps = std::nan(""); })),
               std::invalid_argument);
  EXPECT_THROW(VideoEncoder(mp4, with([](VideoOptions& o) { o.crf = 52; })), std::invalid_argument);
  EXPECT_THROW(VideoEncoder(fs::path(mp4).replace_extension(".avi").string(), small()),
               std::invalid_argument);
  EXPECT_THROW(VideoEncoder(fs::path(mp4).replace_extension(".ogv").string(),
                            with([](VideoOptions& o) { o.fps = 29.97; })),
               std::invalid_argument);
  EXPECT_TRUE(listDir(fs::path(mp4).parent_path()).empty());
}

TEST(VideoEncoder, FfmpegThatFailsGivesAnExceptionAndNoFile) {
  const fs::path dir = freshDir("false");
  VideoOptions options = small();
  options.ffmpeg_program = "/bin/false";
  EXPECT_THROW(encode(dir / "out.mp4", options, 30), std::runtime_error);
  EXPECT_TRUE(listDir(dir).empty());
}

// ffmpeg dying while a frame is half written: EPIPE, never a SIGPIPE that kills the test.
TEST(VideoEncoder, FfmpegDyingMidStreamBecomesAnExceptionWithItsMessage) {
  const fs::path dir = freshDir("dying");
  const fs::path script = dir / "fake ffmpeg 'it\"s'";
  std::ofstream(script) << "#!/bin/sh\nhead -c 1000 >/dev/null\necho 'fake: disk on fire' >&2\n"
                           "exit 3\n";
  fs::permissions(script, fs::perms::owner_all);
  VideoOptions options;
  options.width = 1280;  // 2.7 MB frames: far more than a pipe holds
  options.height = 720;
  options.ffmpeg_program = script.string();
  std::string message;
  try {
    encode(dir / "out.mp4", options, 10);
  } catch (const std::runtime_error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("fake: disk on fire"), std::string::npos) << message;
  EXPECT_NE(message.find("exit status 3"), std::string::npos) << message;
  EXPECT_EQ(listDir(dir).size(), 1u) << "only the script may remain";
}

TEST(VideoEncoder, MissingFfmpegForMp4NamesTheFix) {
  const fs::path dir = freshDir("no ffmpeg");
  VideoOptions options = small();
  options.ffmpeg_program = (dir / "not-ffmpeg").string();
  try {
    VideoEncoder encoder((dir / "out.mp4").string(), options);
    FAIL() << "a missing ffmpeg was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("install"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".ogv"), std::string::npos) << e.what();
  }
  // The environment override reaches the same check; .ogv does not need ffmpeg at all.
  ::setenv("SHARKSIM_FFMPEG", (dir / "also-not-ffmpeg").c_str(), 1);
  EXPECT_THROW(VideoEncoder((dir / "out.mp4").string(), small()), std::runtime_error);
  EXPECT_NO_THROW(encode(dir / "out.ogv", small(), 3));
  ::unsetenv("SHARKSIM_FFMPEG");
  EXPECT_EQ(listDir(dir), std::vector<std::string>{"out.ogv"});
}

TEST(VideoEncoder, AbandonedOrEmptyVideosLeaveNothingBehind) {
  if (!haveTool("ffmpeg")) return;
  const fs::path dir = freshDir("abandoned");
  for (const char* name : {"a.mp4", "a.ogv"}) {
    SCOPED_TRACE(name);
    {
      VideoEncoder encoder((dir / name).string(), small());
      for (int k = 0; k < 5; ++k) encoder.addFrame(makeFrame(160, 120, k, true).data());
    }
    EXPECT_TRUE(listDir(dir).empty());
    VideoEncoder empty((dir / name).string(), small());
    EXPECT_THROW(empty.finish(), std::runtime_error);
    EXPECT_THROW(empty.addFrame(makeFrame(160, 120, 0, true).data()), std::runtime_error);
    EXPECT_TRUE(listDir(dir).empty());
  }
}

}  // namespace
}  // namespace sharksim::render
