// sharksim-cli render: an annotated screenshot of the playback scene at one clock time, or
// (--benchmark N) the frame time of N frames of playback.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>
#include <vector>

#include "Commands.h"
#include "SceneArguments.h"
#include "SceneCommands.h"

namespace sharksim::cli {
namespace {

struct RenderArguments {
  SceneArguments scene;
  std::optional<double> time_s;
  std::string out;
  int benchmark_frames = 0;
  double benchmark_fps = 30.0;
};

double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = p * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(rank));
  const auto hi = std::min(lo + 1, values.size() - 1);
  return values[lo] + (rank - static_cast<double>(lo)) * (values[hi] - values[lo]);
}

int runBenchmark(OffscreenPlayback& playback, const RenderArguments& args) {
  const double start = playback.sim->startTime_s(), end = playback.sim->endTime_s();
  // Playback at the rate that crosses the whole track in the N frames, at least real time.
  const double step =
      std::max(1.0 / args.benchmark_fps, (end - start) / std::max(1, args.benchmark_frames));
  std::vector<double> frame_ms;
  frame_ms.reserve(static_cast<std::size_t>(args.benchmark_frames));
  playback.view->render();  // the first frame uploads everything: not a playback frame
  double t = start;
  for (int k = 0; k < args.benchmark_frames; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    playback.scene.setTime(t, 1.0 / args.benchmark_fps);
    playback.view->render();
    const auto t1 = std::chrono::steady_clock::now();
    frame_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    t += step;
    if (t > end) t = start;
  }
  std::cout << "frames " << args.benchmark_frames << "\n"
            << "size " << playback.view->width() << "x" << playback.view->height() << "\n"
            << "fixes " << playback.table.size() << "\n"
            << "median_ms " << percentile(frame_ms, 0.5) << "\n"
            << "p95_ms " << percentile(frame_ms, 0.95) << "\n"
            << "fps_median " << 1000.0 / std::max(1e-9, percentile(frame_ms, 0.5)) << "\n";
  return kExitOk;
}

}  // namespace

Runner addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArguments>();
  CLI::App* command = addSceneCommand(app, "render", kRenderHelp, args->scene);
  command->add_option("--time", args->time_s,
                      "Clock time, s since the individual's first fix (default: the middle)");
  command->add_option("--out", args->out, "Output PNG; written atomically");
  command
      ->add_option("--benchmark", args->benchmark_frames,
                   "Render N frames of playback and print the median and 95th-percentile "
                   "frame time in ms instead of writing an image")
      ->check(CLI::PositiveNumber);
  return [args]() {
    finishSceneArguments(args->scene);
    if (args->benchmark_frames == 0 && args->out.empty())
      throw UsageError("render: give --out SHOT.png (or --benchmark N)");
    std::unique_ptr<OffscreenPlayback> playback = buildOffscreenPlayback(args->scene);
    if (args->benchmark_frames > 0) return runBenchmark(*playback, *args);
    const double start = playback->sim->startTime_s(), end = playback->sim->endTime_s();
    const double t = args->time_s.value_or(0.5 * (start + end));
    if (!std::isfinite(t)) throw UsageError("--time must be a number of seconds");
    playback->scene.setTime(std::clamp(t, start, end));
    playback->view->render();
    playback->view->writePng(args->out);
    return kExitOk;
  };
}

}  // namespace sharksim::cli
