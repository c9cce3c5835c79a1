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

// The same walk, steps of 100-200 m (150,000 km of track), read as lon/lat in the azimuthal
// equidistant plane about 40 N: its lengths are measured in the projection's metric.
const sharksim::QcTable& millionGeographicFixes() {
  static const sharksim::QcTable table = [] {
    sharksim::QcTable t = sharksim::bench::randomWalkTable(1000000, 42, 100.0, 200.0);
    t.coordinates = sharksim::CoordinateKind::Geographic;
    t.geo_frame.projection = sharksim::GeoProjection::AzimuthalEquidistant;
    t.geo_frame.origin = t.geo_frame.centre = sharksim::GeoOrigin{40.0, -30.0};
    return t;
  }();
  return table;
}

void BM_PathBuild(benchmark::State& state) {
  const sharksim::QcTable& table = state.range(1) ? millionGeographicFixes() : millionFixes();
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
  state.SetLabel(sharksim::splineKindName(spline.kind) + (state.range(1) ? " lon/lat" : ""));
  state.counters["time_curve_ms"] = time_ms / n;
  state.counters["space_curve_ms"] = space_ms / n;
  state.counters["arc_length_ms"] = arc_ms / n;
  state.counters["bytes_per_fix"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_PathBuild)
    ->ArgsProduct({{0, 1, 2}, {0}})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

// One frame of playback at 60 frames/s: time curve, distance, position, heading, turn, speed
// and climb, with the cursor carried from frame to frame.
void BM_PathStatePerFrame(benchmark::State& state) {
  static const sharksim::Path local(millionFixes(), sharksim::SpaceCurveOptions{});
  static const sharksim::Path geographic(millionGeographicFixes(), sharksim::SpaceCurveOptions{});
  const sharksim::Path& path = state.range(0) ? geographic : local;
  state.SetLabel(state.range(0) ? "lon/lat" : "local");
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
BENCHMARK(BM_PathStatePerFrame)->DenseRange(0, 1)->Unit(benchmark::kNanosecond);

}  // namespace
