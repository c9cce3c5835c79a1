// One displayed frame of the shark (issue: pose + keyframe + skinning of a 10,000-vertex model
// under 0.2 ms on one core): keyframe queue (locomotion on the path), bone deltas, skeleton
// matrices, CPU skinning.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "BenchTracks.h"
#include "core/shark/KeyframeQueue.h"
#include "core/shark/SharkMesh.h"
#include "core/shark/SharkRig.h"
#include "core/shark/SkinWeights.h"

namespace {

void BM_SharkFrame(benchmark::State& state) {
  const sharksim::QcTable table = sharksim::bench::randomWalkTable(2000, 7);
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
