// The headless soak (issue 14): playback for hours of simulated wall time, the clock stepped at
// 60 frames/s as the window's timer steps it, the playback scene updated every frame and drawn
// (offscreen, Mesa) every `--render-every` frames. Per rate it reports whether memory stays
// flat, whether the clock keeps the requested rate, and whether frame times grow: the median
// of each simulated minute, first against last. Exit 1 when memory grows by more than 5 % after
// ten simulated minutes or the clock drifts by more than a microsecond per clock hour.
// Usage (needs DISPLAY: xvfb-run -a -s "-screen 0 1920x1080x24"):
//   sharksim_soak [--track FILE | --million] [--hours H] [--rates 1,100,top,fit]
//                 [--render-every N] [--size WxH] [--trace FILE.csv]
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "BenchTracks.h"
#include "ResidentMemory.h"
#include "core/sim/PlaybackClock.h"
#include "core/sim/Simulation.h"
#include "core/sim/TrackLoader.h"
#include "render/OffscreenView.h"
#include "render/PlaybackScene.h"

namespace {

using namespace sharksim;
using Clock = std::chrono::steady_clock;
using bench::residentMb;

// What malloc has handed out and not had back: flat while RSS grows means freed memory glibc
// keeps (fragmentation), not a leak.
double heapInUseMb() {
  return static_cast<double>(mallinfo2().uordblks) / (1024.0 * 1024.0);
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

constexpr std::size_t kWarmUpMinutes = 10;

struct Options {
  std::string track;  // empty: the million-fix random walk
  double hours = 1.0;
  std::vector<std::string> rates{"1", "100", "top", "fit"};
  int render_every = 60;
  int width = 960, height = 540;
  std::string trace;  // a CSV of every simulated minute: rate, minute, step and draw medians, RSS
};

struct RateResult {
  std::string rate_name;
  double rate = 0.0;
  long frames = 0, renders = 0, passes = 0;
  double rss_warm_mb = 0.0, rss_max_mb = 0.0, rss_end_mb = 0.0;
  double max_clock_error_s = 0.0;  // |clock - (pass start + frames x dt x rate)|
  double clock_s_played = 0.0;
  double first_step_ms = 0.0, last_step_ms = 0.0, max_step_ms = 0.0;        // minute medians
  double first_render_ms = 0.0, last_render_ms = 0.0, max_render_ms = 0.0;  // minute medians
};

double rateFor(const std::string& name, const PlaybackClock& clock) {
  if (name == "fit") return PlaybackClock::fitRate(clock.duration_s());
  if (name == "top") return clock.maxRate();
  return std::stod(name);
}

RateResult soak(Simulation& sim, const QcTable& table, const std::string& rate_name,
                const Options& options, std::FILE* trace) {
  render::OffscreenView view(options.width, options.height);
  render::PlaybackScene scene;
  render::PlaybackOptions scene_options;
  scene_options.title = "soak";
  scene.build(sim, table, view.renderer(), scene_options);
  PlaybackClock clock(sim.startTime_s(), sim.endTime_s());
  if (rate_name == "fit") {
    clock.setFit();
  } else {
    clock.setRate(rateFor(rate_name, clock));
  }
  RateResult r;
  r.rate_name = rate_name;
  r.rate = clock.rate();
  scene.setPlaybackRate(clock.rate());
  clock.play();
  scene.setTime(clock.time_s(), 0.0);
  view.render();

  const double wall_dt_s = 1.0 / 60.0;
  const long total_frames = std::lround(options.hours * 3600.0 / wall_dt_s);
  const long minute_frames = 3600;  // one simulated minute at 60 frames/s
  std::vector<double> step_ms, render_ms, step_minutes, render_minutes;
  double pass_start_s = clock.time_s();
  long pass_frames = 0;
  for (long frame = 0; frame < total_frames; ++frame) {
    const double before_s = clock.time_s();
    clock.advance(wall_dt_s);
    if (!clock.playing()) {  // the end: as the user pressing play again, from the start
      r.clock_s_played += clock.time_s() - before_s;
      ++r.passes;
      clock.play();
      pass_start_s = clock.time_s();
      pass_frames = 0;
    } else {
      r.clock_s_played += clock.time_s() - before_s;
      ++pass_frames;
      const double expected_s =
          pass_start_s + static_cast<double>(pass_frames) * wall_dt_s * clock.rate();
      r.max_clock_error_s = std::max(r.max_clock_error_s, std::abs(clock.time_s() - expected_s));
    }
    const auto step_start = Clock::now();
    scene.setTime(clock.time_s(), wall_dt_s);
    step_ms.push_back(msSince(step_start));
    if (frame % options.render_every == 0) {
      const auto render_start = Clock::now();
      view.render();
      render_ms.push_back(msSince(render_start));
      ++r.renders;
    }
    ++r.frames;
    if ((frame + 1) % minute_frames == 0) {
      step_minutes.push_back(median(step_ms));
      render_minutes.push_back(median(render_ms));
      step_ms.clear();
      render_ms.clear();
      const double rss = residentMb();
      // Memory is judged after a warm-up of kWarmUpMinutes (or the whole soak, if shorter):
      // allocator pools and caches settle within it (docs/performance.md, "Soak").
      const std::size_t minute = step_minutes.size();
      if (minute <= kWarmUpMinutes || r.rss_warm_mb == 0.0) r.rss_warm_mb = rss;
      if (minute >= kWarmUpMinutes) r.rss_max_mb = std::max(r.rss_max_mb, rss);
      if (trace != nullptr) {
        std::fprintf(trace, "%s,%zu,%.4f,%.3f,%.1f,%.1f\n", rate_name.c_str(), step_minutes.size(),
                     step_minutes.back(), render_minutes.back(), rss, heapInUseMb());
      }
    }
  }
  r.rss_end_mb = residentMb();
  if (r.rss_max_mb == 0.0) r.rss_max_mb = r.rss_warm_mb;  // a soak shorter than the warm-up
  if (!step_minutes.empty()) {
    r.first_step_ms = step_minutes.front();
    r.last_step_ms = step_minutes.back();
    r.max_step_ms = *std::max_element(step_minutes.begin(), step_minutes.end());
    r.first_render_ms = render_minutes.front();
    r.last_render_ms = render_minutes.back();
    r.max_render_ms = *std::max_element(render_minutes.begin(), render_minutes.end());
  }
  return r;
}

bool parse(int argc, char** argv, Options& options) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (arg == "--track") {
      options.track = value();
    } else if (arg == "--million") {
      options.track.clear();
    } else if (arg == "--hours") {
      options.hours = std::atof(value().c_str());
    } else if (arg == "--render-every") {
      options.render_every = std::max(1, std::atoi(value().c_str()));
    } else if (arg == "--size") {
      if (std::sscanf(value().c_str(), "%dx%d", &options.width, &options.height) != 2) return false;
    } else if (arg == "--trace") {
      options.trace = value();
    } else if (arg == "--rates") {
      options.rates.clear();
      std::stringstream list(value());
      for (std::string rate; std::getline(list, rate, ',');) options.rates.push_back(rate);
    } else {
      return false;
    }
  }
  // At least a simulated minute: memory and frame times are judged per minute.
  return options.hours >= 1.0 / 60.0 && !options.rates.empty();
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  if (!parse(argc, argv, options)) {
    std::fprintf(stderr,
                 "usage: %s [--track FILE | --million] [--hours H (a minute at least)] [--rates "
                 "1,100,top,fit] "
                 "[--render-every N] [--size WxH] [--trace FILE.csv]\n",
                 argv[0]);
    return 2;
  }
  QcTable table;
  if (options.track.empty()) {
    table = bench::randomWalkTable(1000000, 11, 1.0, 2.0, 0.05);
    table.summary.start_time_s = table.fixes.front().time_s;
    table.summary.end_time_s = table.fixes.back().time_s;
    table.summary.duration_s = table.summary.end_time_s - table.summary.start_time_s;
  } else {
    const AnalysisOptions analysis;
    TrackFile file = loadTrackFile(options.track, analysis);
    table = takeAndAnalyseIndividual(file, 0, analysis);
  }
  Simulation sim(table);
  const double rss_loaded_mb = residentMb();
  std::printf(
      "track %s: %zu fixes, %.0f s; RSS after load %.1f MB; %.2f h per rate, %d x %d, "
      "drawn every %d frames\n",
      options.track.empty() ? "(1,000,000-fix random walk)" : options.track.c_str(),
      table.fixes.size(), sim.endTime_s() - sim.startTime_s(), rss_loaded_mb, options.hours,
      options.width, options.height, options.render_every);
  std::printf("%-6s %10s %8s %6s %9s %9s %9s %8s %13s %17s %17s\n", "rate", "x", "frames", "passes",
              "rss10_MB", "rssmax_MB", "rssend_MB", "growth", "clock_err_s", "step_ms first/last",
              "draw_ms first/last");
  std::FILE* trace = options.trace.empty() ? nullptr : std::fopen(options.trace.c_str(), "w");
  if (trace != nullptr) std::fprintf(trace, "rate,minute,step_ms,draw_ms,rss_mb,heap_in_use_mb\n");
  bool ok = true;
  for (const std::string& rate : options.rates) {
    const RateResult r = soak(sim, table, rate, options, trace);
    const double growth = r.rss_max_mb / r.rss_warm_mb - 1.0;
    // The clock's error allowed: a microsecond per hour of clock played, and at least one.
    const double allowed_error_s = std::max(1e-6, 1e-6 * r.clock_s_played / 3600.0);
    std::printf(
        "%-6s %10.4g %8ld %6ld %9.1f %9.1f %9.1f %7.2f%% %13.3g %8.3f/%-8.3f %8.2f/%-8.2f\n",
        r.rate_name.c_str(), r.rate, r.frames, r.passes, r.rss_warm_mb, r.rss_max_mb, r.rss_end_mb,
        100.0 * growth, r.max_clock_error_s, r.first_step_ms, r.last_step_ms, r.first_render_ms,
        r.last_render_ms);
    std::fflush(stdout);
    if (growth > 0.05) {
      std::fprintf(stderr, "soak: memory grew by %.1f %% at rate %s\n", 100.0 * growth,
                   rate.c_str());
      ok = false;
    }
    if (r.max_clock_error_s > allowed_error_s) {
      std::fprintf(stderr, "soak: the clock drifted by %.3g s at rate %s\n", r.max_clock_error_s,
                   rate.c_str());
      ok = false;
    }
  }
  if (trace != nullptr) std::fclose(trace);
  return ok ? 0 : 1;
}
