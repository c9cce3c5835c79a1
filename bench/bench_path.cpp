// Path reconstruction on 1,000,000 fixes (issue: curves and arc length built in under 0.2 s;
// a state per frame under 1 microsecond while playing; path state under 200 bytes per fix).
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "BenchTracks.h"
#include "core/path/PathAnalysis.h"

namespace {

const sharksim::QcTable& millionFixes() {
  static const sharksim::QcTable table = sharksim::bench::randomWalkTable(1000000, 42);
  return table;
}

void BM_PathBuild(benchmark::State& state) {
  const sharksim::QcTable& table = millionFixes();
  sharksim::SpaceCurveOptions spline;
  spline.kind = static_cast<sharksim::SplineKind>(state.range(0));
  double time_ms = 0, space_ms = 0, arc_ms = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    sharksim::PathTimings timings;
    const sharksim::Path path(table, spline, &timings);
    benchmark::DoNotOptimize(path.totalLength_m());
    time_ms += timings.time_curve_ms;
    space_ms += timings.space_curve_ms;
    arc_ms += timings.arc_length_ms;
    bytes = path.memoryBytes();
  }
  const double n = static_cast<double>(state.iterations());
  state.SetLabel(sharksim::splineKindName(spline.kind));
  state.counters["time_curve_ms"] = time_ms / n;
  state.counters["space_curve_ms"] = space_ms / n;
  state.counters["arc_length_ms"] = arc_ms / n;
  state.counters["bytes_per_fix"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_PathBuild)->DenseRange(0, 2)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// One frame of playback at 60 frames/s: time curve, distance, position, heading, turn, speed
// and climb, with the cursor carried from frame to frame.
void BM_PathStatePerFrame(benchmark::State& state) {
  static const sharksim::Path path(millionFixes(), sharksim::SpaceCurveOptions{});
  sharksim::TimeCurve::Cursor cursor;
  sharksim::PathAnalysisOptions options;
  double t = path.startTime_s();
  for (auto _ : state) {
    const sharksim::PathState s = sharksim::analysePath(path, t, options, &cursor);
    benchmark::DoNotOptimize(s);
    t += 1.0 / 60.0;
    if (t > path.endTime_s()) t = path.startTime_s();
  }
}
BENCHMARK(BM_PathStatePerFrame)->Unit(benchmark::kNanosecond);

}  // namespace
