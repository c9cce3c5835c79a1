// The time curve (SPEC 5) on a million irregular knots: building it (target: a fraction of
// 0.2 s, which the space curve shares), one marker per frame while playing at 60 fps with a
// Cursor (target: well under 1 us), a seek by binary search, and the inverse timeAt_s.
// No main(): this file is linked into sharksim_bench beside bench_track_pipeline.cpp.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <random>
#include <vector>

#include "core/path/TimeCurve.h"

namespace {

constexpr double kFrame_s = 1.0 / 60.0;

// Steps uniform 1-5 s, like the AUV fixes of the thesis (and bench_track_pipeline's file).
sharksim::BigVector<double> irregularKnots(std::size_t n) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> step_s(1.0, 5.0);
  sharksim::BigVector<double> t(n);
  for (std::size_t i = 1; i < n; ++i) t[i] = t[i - 1] + step_s(rng);
  return t;
}

const sharksim::TimeCurve& millionKnotCurve() {
  static const sharksim::TimeCurve curve(irregularKnots(1000000));
  return curve;
}

void BM_TimeCurveBuild(benchmark::State& state) {
  const sharksim::BigVector<double> knots =
      irregularKnots(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    state.PauseTiming();
    sharksim::BigVector<double> copy = knots;  // moved in, as the pipeline does
    state.ResumeTiming();
    sharksim::TimeCurve curve(std::move(copy));
    benchmark::DoNotOptimize(curve.knotTimes_s().data());
    state.PauseTiming();
    { const sharksim::TimeCurve gone = std::move(curve); }  // free outside the timing
    state.ResumeTiming();
  }
  state.counters["knots_per_s"] = benchmark::Counter(static_cast<double>(state.range(0)),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TimeCurveBuild)->Arg(1000000)->Unit(benchmark::kMillisecond);

// One frame: the clock advances 1/60 s and the marker follows. Wraps at the end of the track.
void BM_TimeCurvePlayForward(benchmark::State& state) {
  const sharksim::TimeCurve& curve = millionKnotCurve();
  sharksim::TimeCurve::Cursor cursor;
  double t_s = curve.startTime_s();
  for (auto _ : state) {
    benchmark::DoNotOptimize(curve.marker(t_s, cursor));
    t_s += kFrame_s;
    if (t_s > curve.endTime_s()) t_s = curve.startTime_s();
  }
}
BENCHMARK(BM_TimeCurvePlayForward);

void BM_TimeCurvePlayBackward(benchmark::State& state) {
  const sharksim::TimeCurve& curve = millionKnotCurve();
  sharksim::TimeCurve::Cursor cursor;
  double t_s = curve.endTime_s();
  for (auto _ : state) {
    benchmark::DoNotOptimize(curve.marker(t_s, cursor));
    t_s -= kFrame_s;
    if (t_s < curve.startTime_s()) t_s = curve.endTime_s();
  }
}
BENCHMARK(BM_TimeCurvePlayBackward);

// Random times anywhere on the track: the cost of a click on the time line.
std::vector<double> randomTimes(const sharksim::TimeCurve& curve) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> anywhere(curve.startTime_s(), curve.endTime_s());
  std::vector<double> times(1 << 16);
  for (double& t : times) t = anywhere(rng);
  return times;
}

void BM_TimeCurveSeek(benchmark::State& state) {
  const sharksim::TimeCurve& curve = millionKnotCurve();
  const std::vector<double> times = randomTimes(curve);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(curve.marker(times[i]));
    i = (i + 1) & (times.size() - 1);
  }
}
BENCHMARK(BM_TimeCurveSeek);

void BM_TimeCurveMarkerRate(benchmark::State& state) {
  const sharksim::TimeCurve& curve = millionKnotCurve();
  const std::vector<double> times = randomTimes(curve);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(curve.markerRate_per_s(times[i]));
    i = (i + 1) & (times.size() - 1);
  }
}
BENCHMARK(BM_TimeCurveMarkerRate);

void BM_TimeCurveTimeAt(benchmark::State& state) {
  const sharksim::TimeCurve& curve = millionKnotCurve();
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> anywhere(0.0, static_cast<double>(curve.size() - 1));
  std::vector<double> markers(1 << 16);
  for (double& m : markers) m = anywhere(rng);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(curve.timeAt_s(markers[i]));
    i = (i + 1) & (markers.size() - 1);
  }
}
BENCHMARK(BM_TimeCurveTimeAt);

}  // namespace
