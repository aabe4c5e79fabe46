// Crossing detection on a survey of 100 lines of 1 km and 20 tie lines at 10 Hz: the size
// GMT's x2sys_cross takes minutes on (tests/core/crossovers/bench_vs_x2sys.sh measures it).
#include <benchmark/benchmark.h>

#include "bench_survey.hpp"
#include "crossovers/crossovers.hpp"

namespace {

void BM_FindCrossovers(benchmark::State& state) {
  auvmag::bench::BenchSurveyPlan plan;
  plan.lines = static_cast<int>(state.range(0));
  const auvmag::bench::BenchSurvey b = auvmag::bench::makeBenchSurvey(plan);
  std::size_t crossings = 0;
  for (auto _ : state) {
    const auto r = auvmag::crossovers::findCrossovers(b.survey, "anomaly");
    crossings = r.crossings.size();
    benchmark::DoNotOptimize(crossings);
  }
  state.counters["samples"] = static_cast<double>(b.survey.size());
  state.counters["crossings"] = static_cast<double>(crossings);
  state.counters["samples_per_s"] = benchmark::Counter(
      static_cast<double>(b.survey.size()), benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_FindCrossovers)->Arg(30)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
