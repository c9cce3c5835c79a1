// Parse + geo-reference + QC of a generated 1,000,000-fix CSV (issue: under 0.3 s on 2 cores,
// at most half of pandas read_csv + SciPy PchipInterpolator on the same file, which
// bench/pandas_pchip_baseline.py measures).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>

#include "core/path/Path.h"
#include "core/sim/TrackLoader.h"

namespace {

// The same layout as bench/pandas_pchip_baseline.py writes: header t,x,y, "%.3f" columns, t
// rising by 1-5 s, a correlated random walk of 1-2 m steps. (The random numbers differ from
// Python's; the size and shape of the file are what matter.)
std::string generateTrack(std::size_t fixes) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("sharksim-bench-" + std::to_string(fixes) + ".csv"))
                               .string();
  if (std::filesystem::exists(path)) return path;
  const std::string partial = path + ".partial";
  std::FILE* out = std::fopen(partial.c_str(), "w");
  if (!out) throw std::runtime_error("cannot write " + partial);
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> interval(1.0, 5.0), step(1.0, 2.0);
  std::normal_distribution<double> turn(0.0, 0.3);
  double t = 0, x = 0, y = 0, heading = 0;
  std::fprintf(out, "t,x,y\n");
  for (std::size_t i = 0; i < fixes; ++i) {
    std::fprintf(out, "%.3f,%.3f,%.3f\n", t, x, y);
    t += interval(rng);
    heading += turn(rng);
    const double s = step(rng);
    x += s * std::cos(heading);
    y += s * std::sin(heading);
  }
  std::fclose(out);
  std::filesystem::rename(partial, path);
  return path;
}

void BM_ParseGeorefQc(benchmark::State& state) {
  const std::string path = generateTrack(static_cast<std::size_t>(state.range(0)));
  sharksim::AnalysisOptions options;
  double parse_ms = 0, qc_ms = 0;
  for (auto _ : state) {
    sharksim::PipelineTimings timings;
    sharksim::TrackFile file = sharksim::loadTrackFile(path, options, &timings);
    sharksim::QcTable table = sharksim::takeAndAnalyseIndividual(file, 0, options, &timings);
    benchmark::DoNotOptimize(table.summary.used);
    parse_ms += timings.parse_ms;
    qc_ms += timings.qc_ms + timings.georef_ms;
  }
  state.counters["parse_ms"] = benchmark::Counter(parse_ms / state.iterations());
  state.counters["qc_ms"] = benchmark::Counter(qc_ms / state.iterations());
  state.counters["fixes_per_s"] = benchmark::Counter(static_cast<double>(state.range(0)),
                                                     benchmark::Counter::kIsIterationInvariantRate);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_mb"] = benchmark::Counter(usage.ru_maxrss / 1024.0);
}
BENCHMARK(BM_ParseGeorefQc)->Arg(1000000)->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Issue 16's whole load as `sharksim-cli info` does it: parse, geo-reference, QC, time curve,
// space curve and arc length, at a million and ten million fixes (a 330 MB CSV, a year of 3 s
// fixes), to show that time and memory grow linearly. bytes_per_fix is what the loaded track
// holds (QC table + path); peak_rss_mb is the process's, every earlier benchmark included.
void BM_LoadWithPath(benchmark::State& state) {
  const auto fixes = static_cast<std::size_t>(state.range(0));
  const std::string path = generateTrack(fixes);
  sharksim::AnalysisOptions options;
  double parse_ms = 0, qc_ms = 0, path_ms = 0, bytes_per_fix = 0;
  double time_curve_ms = 0, space_curve_ms = 0, arc_length_ms = 0;
  for (auto _ : state) {
    sharksim::PipelineTimings timings;
    sharksim::TrackFile file = sharksim::loadTrackFile(path, options, &timings);
    const sharksim::QcTable table = sharksim::takeAndAnalyseIndividual(file, 0, options, &timings);
    sharksim::PathTimings stages;
    const sharksim::Path reconstructed(table, sharksim::SpaceCurveOptions{}, &stages);
    benchmark::DoNotOptimize(reconstructed.totalLength_m());
    parse_ms += timings.parse_ms;
    qc_ms += timings.qc_ms + timings.georef_ms;
    path_ms += stages.time_curve_ms + stages.space_curve_ms + stages.arc_length_ms;
    time_curve_ms += stages.time_curve_ms;
    space_curve_ms += stages.space_curve_ms;
    arc_length_ms += stages.arc_length_ms;
    bytes_per_fix = static_cast<double>(table.memoryBytes() + reconstructed.memoryBytes()) /
                    static_cast<double>(fixes);
  }
  const auto per_iteration = [&](double total) {
    return benchmark::Counter(total / static_cast<double>(state.iterations()));
  };
  state.counters["parse_ms"] = per_iteration(parse_ms);
  state.counters["qc_ms"] = per_iteration(qc_ms);
  state.counters["path_ms"] = per_iteration(path_ms);
  state.counters["time_curve_ms"] = per_iteration(time_curve_ms);
  state.counters["space_curve_ms"] = per_iteration(space_curve_ms);
  state.counters["arc_length_ms"] = per_iteration(arc_length_ms);
  state.counters["bytes_per_fix"] = benchmark::Counter(bytes_per_fix);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_mb"] = benchmark::Counter(usage.ru_maxrss / 1024.0);
}
BENCHMARK(BM_LoadWithPath)->Arg(1000000)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoadWithPath)->Arg(10000000)->Iterations(2)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
