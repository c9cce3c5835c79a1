// The shark model (SPEC 8): skinning a 10,000-vertex mesh once per frame (target: far under
// 0.2 ms on one core), posing the 25-bone skeleton, and building the mesh at start-up (target:
// well under 50 ms). No main(): linked into sharksim_bench beside the other bench files.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "core/shark/SharkMesh.h"
#include "core/shark/Skeleton.h"
#include "core/shark/SkinWeights.h"

namespace {

// A swimming pose: every spine bone bent a little about y, the pectoral fins at the holding
// hedral angles. Only the timing matters; the angles just keep every matrix non-trivial.
std::vector<glm::dquat> swimmingPose(const sharksim::Skeleton& skeleton, double phase) {
  std::vector<glm::dquat> delta(static_cast<std::size_t>(skeleton.boneCount()),
                                glm::dquat(1.0, 0.0, 0.0, 0.0));
  for (int k = 0; k < sharksim::bones::kSpineCount; ++k) {
    const double angle = 0.08 * std::sin(phase + 0.9 * k) * (k + 1) / 10.0;
    delta[sharksim::bones::kSpine[k]] = glm::angleAxis(angle, glm::dvec3(0.0, 1.0, 0.0));
  }
  for (int side : {sharksim::bones::kLeft, sharksim::bones::kRight}) {
    const glm::dvec3 axis(side == sharksim::bones::kLeft ? -1.0 : 1.0, 0.0, 0.0);
    delta[sharksim::bones::kPectoralCentre[side]] = glm::angleAxis(glm::radians(-23.0), axis);
  }
  return delta;
}

void BM_SkinMesh(benchmark::State& state) {
  const sharksim::Skeleton skeleton(1.0);
  const sharksim::SharkMesh mesh =
      sharksim::buildSkinnedSharkMesh(skeleton, static_cast<std::size_t>(state.range(0)));
  std::vector<glm::mat4> matrices;
  skeleton.poseModelMatrices(swimmingPose(skeleton, 0.3), matrices);
  sharksim::SkinnedVertices out;
  sharksim::skinMesh(mesh, matrices, out);  // sizes the outputs once, as a player would
  for (auto _ : state) {
    sharksim::skinMesh(mesh, matrices, out);
    benchmark::DoNotOptimize(out.x_m.data());
    benchmark::ClobberMemory();
  }
  state.counters["vertices"] = static_cast<double>(mesh.vertexCount());
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(mesh.vertexCount()));
}
BENCHMARK(BM_SkinMesh)->Arg(10000)->Arg(12000)->Unit(benchmark::kMicrosecond);

void BM_PoseSkeleton(benchmark::State& state) {
  const sharksim::Skeleton skeleton(1.0);
  const std::vector<glm::dquat> pose = swimmingPose(skeleton, 0.3);
  std::vector<glm::mat4> matrices;
  for (auto _ : state) {
    skeleton.poseModelMatrices(pose, matrices);
    benchmark::DoNotOptimize(matrices.data());
  }
}
BENCHMARK(BM_PoseSkeleton)->Unit(benchmark::kMicrosecond);

void BM_BuildSharkMesh(benchmark::State& state) {
  const sharksim::Skeleton skeleton(1.0);
  for (auto _ : state) {
    sharksim::SharkMesh mesh =
        sharksim::buildSkinnedSharkMesh(skeleton, static_cast<std::size_t>(state.range(0)));
    benchmark::DoNotOptimize(mesh.x_m.data());
  }
}
BENCHMARK(BM_BuildSharkMesh)->Arg(12000)->Unit(benchmark::kMillisecond);

}  // namespace
