// Locomotion (SPEC 9) and keyframes (SPEC 4) on a 1,000,000-fix random walk: the phase table's
// build time and memory, one pose, one pose straight from the path, and one frame of playback
// through the keyframe queue. No main(): linked into sharksim_bench.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "BenchTracks.h"
#include "core/shark/KeyframeQueue.h"

namespace {

const sharksim::Path& millionFixPath() {
  static const sharksim::Path path(sharksim::bench::randomWalkTable(1000000, 7, 0.5, 3.0, 0.2),
                                   sharksim::SpaceCurveOptions{});
  return path;
}

const sharksim::PhaseTable& millionFixPhases() {
  static const sharksim::PhaseTable phases(millionFixPath(), sharksim::LocomotionOptions{});
  return phases;
}

void BM_PhaseTableBuild(benchmark::State& state) {
  const sharksim::Path& path = millionFixPath();
  std::size_t bytes = 0;
  for (auto _ : state) {
    const sharksim::PhaseTable phases(path, sharksim::LocomotionOptions{});
    bytes = phases.memoryBytes();
    benchmark::DoNotOptimize(bytes);
  }
  const double seconds = path.endTime_s() - path.startTime_s();
  state.counters["track_hours"] = seconds / 3600.0;
  state.counters["bytes_per_track_s"] = static_cast<double>(bytes) / seconds;
  state.counters["bytes_per_fix"] = static_cast<double>(bytes) / 1e6;
}
BENCHMARK(BM_PhaseTableBuild)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_PhaseAt(benchmark::State& state) {
  const sharksim::PhaseTable& phases = millionFixPhases();
  const sharksim::Path& path = millionFixPath();
  double t = path.startTime_s();
  for (auto _ : state) {
    benchmark::DoNotOptimize(phases.phase_rad(t));
    t += 1.0 / 60.0;
  }
}
BENCHMARK(BM_PhaseAt);

// The pose alone (ten bones, harmonics per mode), from given inputs.
void BM_PoseAt(benchmark::State& state) {
  sharksim::LocomotionOptions options;
  options.harmonics = static_cast<sharksim::HarmonicMode>(state.range(0));
  const sharksim::Locomotion loco(options);
  sharksim::PathState path_state;
  path_state.turn_deg = 1.5;
  sharksim::SmoothedInputs inputs;
  inputs.speed_m_s = 0.8;
  inputs.climb_m_s = 0.05;
  double phase = 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(loco.poseAt(path_state, phase, inputs));
    phase += 0.1;
  }
  state.SetLabel(sharksim::harmonicModeName(options.harmonics));
}
BENCHMARK(BM_PoseAt)->DenseRange(0, 3);

// Everything for one time from the path: analysis, smoothed inputs, phase, pose.
void BM_PoseAtTime(benchmark::State& state) {
  const sharksim::Path& path = millionFixPath();
  const sharksim::PhaseTable& phases = millionFixPhases();
  const sharksim::Locomotion loco;
  sharksim::TimeCurve::Cursor cursor;
  double t = path.startTime_s();
  for (auto _ : state) {
    benchmark::DoNotOptimize(loco.poseAtTime(path, phases, {}, t, &cursor));
    t += 1.0 / 60.0;
  }
}
BENCHMARK(BM_PoseAtTime);

// One displayed frame at 60 frames/s with keyframes every range(0) frames.
void BM_KeyframeFrame(benchmark::State& state) {
  const sharksim::Path& path = millionFixPath();
  const sharksim::PhaseTable& phases = millionFixPhases();
  const sharksim::Locomotion loco;
  sharksim::KeyframeQueue queue(loco, path, phases, {}, state.range(0) / 60.0);
  double t = path.startTime_s();
  for (auto _ : state) {
    benchmark::DoNotOptimize(queue.poseAt(t));
    t += 1.0 / 60.0;
  }
  state.counters["keyframes_per_frame"] =
      static_cast<double>(queue.keyframesPosed()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_KeyframeFrame)->Arg(1)->Arg(3);

}  // namespace
