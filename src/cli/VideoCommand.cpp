// sharksim-cli video: the playback scene from one clock time to another as an MP4 (through
// Debian's ffmpeg program) or OGV (VTK's Theora writer, used when ffmpeg is missing).
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <vector>

#include "Commands.h"
#include "SceneArguments.h"
#include "SceneCommands.h"
#include "core/util/TimeText.h"
#include "render/VideoEncoder.h"
#include "render/VideoFrames.h"

namespace sharksim::cli {
namespace {

struct VideoArguments {
  SceneArguments scene;
  std::string out;
  std::optional<double> from_s, to_s, speed;
  double fps = 30.0;
  bool quiet = false;
};

bool endsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// A bar on stderr when it is a terminal; a script's log gets only the summary line.
class ProgressBar {
 public:
  explicit ProgressBar(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) == 1) {}
  void show(std::size_t done) {
    if (!tty_) return;
    const int percent = static_cast<int>(100 * done / std::max<std::size_t>(total_, 1));
    if (percent == last_percent_ && done != total_) return;
    last_percent_ = percent;
    const int filled = percent * 40 / 100;
    std::fprintf(stderr, "\r[%s%s] %3d%% %zu/%zu frames", std::string(filled, '#').c_str(),
                 std::string(40 - filled, ' ').c_str(), percent, done, total_);
    if (done == total_) std::fputc('\n', stderr);
    std::fflush(stderr);
  }

 private:
  std::size_t total_;
  bool tty_;
  int last_percent_ = -1;
};

}  // namespace

Runner addVideoCommand(CLI::App& app) {
  auto args = std::make_shared<VideoArguments>();
  CLI::App* command = addSceneCommand(app, "video", kVideoHelp, args->scene);
  command->add_option("--out", args->out, "Output .mp4 or .ogv; written atomically")->required();
  command->add_option("--from", args->from_s,
                      "First clock time, s since the first fix (default: the first used fix)");
  command->add_option("--to", args->to_s, "Last clock time, s (default: the last used fix)");
  command->add_option("--fps", args->fps, "Frames per second of video (default 30)")
      ->check(CLI::Range(1.0, 240.0));
  command
      ->add_option("--speed", args->speed,
                   "Clock seconds per video second (default: 1, or faster so that the whole "
                   "range lasts at most 60 s)")
      ->check(CLI::Range(0.01, 1e7));
  command->add_flag("--quiet", args->quiet, "No progress bar or summary on stderr");
  return [args]() {
    finishSceneArguments(args->scene);
    std::string out = args->out;
    if (!endsWith(out, ".mp4") && !endsWith(out, ".ogv"))
      throw UsageError("--out: expected a .mp4 or .ogv file name, found '" + out + "'");
    if (endsWith(out, ".mp4") && render::VideoEncoder::findFfmpeg().empty()) {
      out = out.substr(0, out.size() - 4) + ".ogv";
      std::cerr << "sharksim-cli: warning: ffmpeg not found (apt-get install ffmpeg); writing "
                   "Theora video to "
                << out << " instead\n";
    }
    std::unique_ptr<OffscreenPlayback> playback = buildOffscreenPlayback(args->scene);
    const double start = playback->sim->startTime_s(), end = playback->sim->endTime_s();
    const double from = std::clamp(args->from_s.value_or(start), start, end);
    const double to = std::clamp(args->to_s.value_or(end), start, end);
    if (!(to > from)) throw UsageError("--to must be after --from (within the track's times)");
    const double speed = args->speed.value_or(std::max(1.0, (to - from) / 60.0));
    const render::VideoRange range{from, to, args->fps, speed};
    const std::size_t frames = render::videoFrameCount(range);
    if (frames > 1'000'000) throw UsageError("over a million frames: raise --speed");

    render::VideoEncoder encoder(out, render::videoOptionsFor(*playback->view, args->fps));
    if (!args->quiet) {
      std::cerr << "video: " << formatSpan(to - from) << " of track at " << formatRate(speed)
                << ", " << frames << " frames at " << args->fps << " fps, "
                << playback->view->width() << "x" << playback->view->height() << " ("
                << encoder.backend() << ")\n";
    }
    ProgressBar progress(frames);
    render::writeVideoFrames(playback->scene, *playback->view, range, encoder,
                             [&](std::size_t done, std::size_t) {
                               if (!args->quiet) progress.show(done);
                               return true;
                             });
    if (!args->quiet) std::cerr << "video: wrote " << out << "\n";
    return kExitOk;
  };
}

}  // namespace sharksim::cli
