// One frame of playback under Xvfb + Mesa llvmpipe at 1280x720 (issue: the 1,000,000-fix track
// with the shark at most 1.3 x the five-point track's median frame, and the thesis's 18,900
// fixes faster than its 56 frames/s): the clock step, shark skinning, path colouring, levels
// of detail, HUD and the render itself, waited for with glFinish. Needs DISPLAY.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <map>
#include <memory>
#include <vector>

#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>

#include <cstdio>

#include "BenchTracks.h"
#include "core/map/MapContext.h"
#include "core/sim/TrackLoader.h"
#include "core/track/QcFlags.h"
#include "render/CloseUp.h"
#include "render/OffscreenView.h"
#include "render/PathLod.h"
#include "render/PlaybackScene.h"
#include "render/StillLayer.h"

namespace {

using namespace sharksim;

// A random walk with one fix in 500 flagged as too fast (and excluded), as QC leaves a track.
QcTable benchTable(std::size_t n) {
  if (n <= 5) {
    const AnalysisOptions options;
    TrackFile file =
        loadTrackFile(std::string(SHARKSIM_DATA_DIR) + "/thesis_appendix_a.csv", options);
    return takeAndAnalyseIndividual(file, 0, options);
  }
  QcTable table = bench::randomWalkTable(n, 11, 1.0, 2.0, 0.05);
  for (std::size_t i = 250; i < n; i += 500) {
    table.fixes[i].flags |= kSpeed;
    table.used[i] = 0;
    --table.summary.used;
  }
  table.summary.start_time_s = table.fixes[0].time_s;
  table.summary.end_time_s = table.fixes[n - 1].time_s;
  table.summary.duration_s = table.summary.end_time_s - table.summary.start_time_s;
  table.summary.median_step_m = 1.5;
  table.summary.median_interval_s = 3.0;
  table.summary.gap_threshold_s = 30.0;
  table.options.vmax_m_s = 2.0;
  return table;
}

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1))];
}

// SHARKSIM_BENCH_PROP_COST=1: what each visible prop adds to the frame, to stderr. Every prop is
// drawn with and without, alternating frame by frame (30 pairs), so a drift of the machine's
// speed does not pass for a prop's cost. This found where the overview's million-fix frame
// goes (docs/performance.md, "Per-view frame ratio").
void reportPropCosts(render::OffscreenView& view) {
  auto frame_ms = [&view] {
    const auto start = std::chrono::steady_clock::now();
    view.render();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
        .count();
  };
  std::vector<vtkProp*> props;
  vtkPropCollection* all = view.renderer()->GetViewProps();
  all->InitTraversal();
  while (vtkProp* prop = all->GetNextProp()) props.push_back(prop);
  std::fprintf(stderr, "%zu props\n", props.size());
  for (vtkProp* prop : props) {
    if (!prop->GetVisibility()) continue;
    std::vector<double> with, without;
    for (int k = 0; k < 30; ++k) {
      with.push_back(frame_ms());
      prop->VisibilityOff();
      without.push_back(frame_ms());
      prop->VisibilityOn();
    }
    long long points = -1;
    auto* actor = vtkActor::SafeDownCast(prop);
    if (actor != nullptr && actor->GetMapper() != nullptr) {
      if (auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInputDataObject(0, 0)))
        points = data->GetNumberOfPoints();
    }
    std::fprintf(stderr, "  %-28s %6.2f ms  points %lld\n", prop->GetClassName(),
                 percentile(with, 0.5) - percentile(without, 0.5), points);
  }
}

// The frames of `table` played from 37 % in, `clock_dt_s` of clock per frame.
void playFrames(benchmark::State& state, const QcTable& table, render::CameraMode mode,
                double clock_dt_s, std::shared_ptr<const MapContext> map = {},
                bool graticule = true, bool keep_still = true) {
  Simulation sim(table);
  render::OffscreenView view(1280, 720);
  render::PlaybackScene scene;
  render::PlaybackOptions options;
  options.camera = mode;
  options.title = "benchmark";
  options.map = std::move(map);
  options.show_graticule = graticule;
  scene.build(sim, table, view.renderer(), options);
  scene.stillLayer().setEnabled(keep_still);
  view.render();
  const double wall_dt = 1.0 / 30.0;
  double t = sim.startTime_s() + 0.37 * (sim.endTime_s() - sim.startTime_s());
  std::vector<double> frame_ms, step_ms;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    scene.setTime(std::min(t, sim.endTime_s()), wall_dt);
    const auto t1 = std::chrono::steady_clock::now();
    view.render();
    frame_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    step_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    t += clock_dt_s;
  }
  if (std::getenv("SHARKSIM_BENCH_PROP_COST")) reportPropCosts(view);
  // The scene's own work before the render (clock, pose, skinning, view-dependent parts).
  state.counters["step_ms"] = percentile(step_ms, 0.5);
  state.counters["median_ms"] = percentile(frame_ms, 0.5);
  state.counters["p95_ms"] = percentile(frame_ms, 0.95);
  state.counters["fixes"] = static_cast<double>(table.size());
  state.counters["close_ups"] = static_cast<double>(scene.closeUp().rebuilds());
  state.counters["close_up_ms"] = scene.closeUp().longestRebuild_ms();
  // Frames that copied the still part in instead of drawing it (StillLayer), and how many
  // props it held at the end.
  const render::StillLayerStats& still = scene.stillLayer().stats();
  state.counters["reused"] = static_cast<double>(still.reuse_frames);
  state.counters["captures"] = static_cast<double>(still.capture_frames);
  state.counters["kept_props"] = static_cast<double>(still.kept_props);
  state.counters["drawn_3d"] = static_cast<double>(still.drawn_3d_props);
  state.counters["path_points"] = static_cast<double>(scene.pathLod().drawnPointCount());
  state.counters["mapped_pieces"] = static_cast<double>(scene.pathLod().colourMappedPieceCount());
}

// range(1) = 0 draws every frame whole (the still layer off), for the ratio it gives.
void BM_PlaybackFrame(benchmark::State& state, render::CameraMode mode) {
  if (!std::getenv("DISPLAY")) {
    state.SkipWithError("no DISPLAY: run under xvfb-run");
    return;
  }
  playFrames(state, benchTable(static_cast<std::size_t>(state.range(0))), mode, 1.0 / 30.0, {},
             true, state.range(1) != 0);
}

// A real Argos track in the view it opens in (the map), played at x`state.range(0)`: the
// close-up of the path near the animal is resampled as it moves (counter close_ups).
void BM_SealFrame(benchmark::State& state, render::CameraMode mode) {
  if (!std::getenv("DISPLAY")) {
    state.SkipWithError("no DISPLAY: run under xvfb-run");
    return;
  }
  const AnalysisOptions options;
  TrackFile file =
      loadTrackFile(std::string(SHARKSIM_DATA_DIR) + "/bearded_seal_argos_alaska.csv", options);
  const QcTable table = takeAndAnalyseIndividual(file, 0, options);
  playFrames(state, table, mode, static_cast<double>(state.range(0)) / 30.0);
}

// The 1,000,000-fix walk (steps of 20-40 m, 300 km across) as a lon/lat track off Monterey
// Bay: its frame without the map (range(0) = 0), with Natural Earth's land (1), the graticule
// (2) or both (3), to show what the map costs (issue 12: within 10 %).
const QcTable& coastalMillion() {
  static const QcTable table = [] {
    QcTable t = benchTable(1000000);
    t.coordinates = CoordinateKind::Geographic;
    t.time_kind = TimeKind::Seconds;
    t.geo_frame.projection = GeoProjection::AzimuthalEquidistant;
    t.geo_frame.origin = t.geo_frame.centre = GeoOrigin{36.4, -122.6};
    for (Fix& f : t.fixes) {
      f.x_m *= 20.0;
      f.y_m *= 20.0;
      const LonLat p = lonLatOf(t.geo_frame, f.x_m, f.y_m);
      f.lon_deg = p.lon_deg;
      f.lat_deg = p.lat_deg;
    }
    t.summary.median_step_m = 30.0;
    return t;
  }();
  return table;
}

void BM_MapFrame(benchmark::State& state, render::CameraMode mode) {
  if (!std::getenv("DISPLAY")) {
    state.SkipWithError("no DISPLAY: run under xvfb-run");
    return;
  }
  const QcTable& table = coastalMillion();
  const bool land = state.range(0) & 1, graticule = state.range(0) & 2;
  std::shared_ptr<const MapContext> map;
  if (land) map = buildMapContext(table, MapContextOptions{});
  state.SetLabel(land && graticule ? "land and graticule"
                 : land            ? "land"
                 : graticule       ? "graticule"
                                   : "no map");
  playFrames(state, table, mode, 1.0 / 30.0, map, graticule);
  if (map) state.counters["land_features"] = static_cast<double>(map->land.features.size());
}

BENCHMARK_CAPTURE(BM_MapFrame, overview, render::CameraMode::Overview)
    ->DenseRange(0, 3)
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MapFrame, top, render::CameraMode::Top)
    ->DenseRange(0, 3)
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_MapFrame, follow, render::CameraMode::Follow)
    ->DenseRange(0, 3)
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);

// still: 1 with the still layer (as the window and videos draw), 0 with every frame whole.
BENCHMARK_CAPTURE(BM_PlaybackFrame, follow, render::CameraMode::Follow)
    ->ArgNames({"fixes", "still"})
    ->ArgsProduct({{5, 18900, 1000000}, {1}})
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlaybackFrame, overview, render::CameraMode::Overview)
    ->ArgNames({"fixes", "still"})
    ->ArgsProduct({{5, 18900, 1000000}, {1, 0}})
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlaybackFrame, top, render::CameraMode::Top)
    ->ArgNames({"fixes", "still"})
    ->ArgsProduct({{5, 1000000}, {1}})
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PlaybackFrame, orbit, render::CameraMode::Orbit)
    ->ArgNames({"fixes", "still"})
    ->ArgsProduct({{5, 1000000}, {1}})
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SealFrame, top, render::CameraMode::Top)
    ->Arg(1)
    ->Arg(1000)
    ->Arg(100000)
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SealFrame, follow, render::CameraMode::Follow)
    ->Arg(1000)
    ->Iterations(120)
    ->Unit(benchmark::kMillisecond);

}  // namespace
