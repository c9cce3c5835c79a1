// One displayed frame of the shark (issue: pose + keyframe + skinning of a 10,000-vertex model
// under 0.2 ms on one core): keyframe queue (locomotion on the path), bone deltas, skeleton
// matrices, CPU skinning.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "core/shark/KeyframeQueue.h"
#include "core/shark/SharkMesh.h"
#include "core/shark/SharkRig.h"
#include "core/shark/SkinWeights.h"

namespace {

sharksim::QcTable auvLikeTable(std::size_t n) {
  sharksim::QcTable table;
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> interval(1.0, 5.0), step(1.0, 2.0);
  std::normal_distribution<double> turn(0.0, 0.3);
  table.fixes.resize(n);
  double t = 0, x = 0, y = 0, heading = 0;
  for (std::size_t i = 0; i < n; ++i) {
    table.fixes[i].time_s = t;
    table.fixes[i].x_m = x;
    table.fixes[i].y_m = y;
    t += interval(rng);
    heading += turn(rng);
    const double s = step(rng);
    x += s * std::cos(heading);
    y += s * std::sin(heading);
  }
  table.speed_m_s.assign(n, 0.0);
  table.overrides.assign(n, sharksim::UseOverride::Automatic);
  table.used.assign(n, 1);
  table.summary.fixes = table.summary.used = n;
  return table;
}

void BM_SharkFrame(benchmark::State& state) {
  const sharksim::QcTable table = auvLikeTable(2000);
  const sharksim::Path path(table, sharksim::SpaceCurveOptions{});
  sharksim::LocomotionOptions options;
  const sharksim::Locomotion locomotion(options);
  const sharksim::PhaseTable phases(path, options);
  sharksim::KeyframeQueue queue(locomotion, path, phases, sharksim::PathAnalysisOptions{});
  const sharksim::Skeleton skeleton(options.body_length_m);
  const sharksim::SharkMesh mesh =
      sharksim::buildSkinnedSharkMesh(skeleton, static_cast<std::size_t>(state.range(0)));
  std::vector<glm::dquat> deltas;
  std::vector<glm::mat4> matrices;
  sharksim::SkinnedVertices skinned;
  double t = path.startTime_s();
  for (auto _ : state) {
    const sharksim::SharkPose pose = queue.poseAt(t);
    sharksim::poseDeltas(skeleton, pose, deltas);
    skeleton.poseModelMatrices(deltas, matrices);
    sharksim::skinMesh(mesh, matrices, skinned);
    benchmark::ClobberMemory();
    t += 1.0 / 60.0;
    if (t > path.endTime_s()) t = path.startTime_s();
  }
  state.counters["vertices"] = static_cast<double>(mesh.vertexCount());
}
BENCHMARK(BM_SharkFrame)->Arg(10000)->Unit(benchmark::kMicrosecond);

}  // namespace
