// One ISO 8601 stamp through TimeParse, the per-row cost of every date-time CSV: the number
// docs/architecture.md weighs date.h's stream-based date::parse against.
#include <benchmark/benchmark.h>

#include <string>
#include <vector>

#include "core/track/TimeParse.h"

namespace {

void BM_ParseUtcDateTime(benchmark::State& state) {
  // Movebank's form, an offset and a fraction, and a stamp without a zone: a mix as files have.
  const std::vector<std::string> stamps = {"2011-06-16 22:55:10.000", "2011-06-16T22:55:10Z",
                                           "2013-02-28T07:01:02.25+02:00", "2019-12-31T23:59:59"};
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(sharksim::parseUtcDateTime(stamps[k++ & 3]));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_ParseUtcDateTime);

}  // namespace
