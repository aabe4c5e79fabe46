// Speed of the simulator: the default presets (the unit tests' data, meant to take well under
// a second) and a day-long NemoSens dive of ~770,000 samples (the processing chain's test
// data), simulated and written.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"

using namespace auvmag::simulation;

namespace {

SimulationConfig dayLong() {
  SimulationConfig c = preset("nemosens");
  c.survey.lines = 60;
  c.survey.line_length_m = 1700;
  c.survey.tie_lines = 6;
  return c;
}

void BM_SimulatePreset(benchmark::State& state, const char* name) {
  const SimulationConfig c = preset(name);
  std::size_t n = 0;
  for (auto _ : state) {
    const SimulatedDive d = simulate(c, 1);
    n = d.log.size();
    benchmark::DoNotOptimize(d.log.mag_x_nT.data());
  }
  state.counters["samples"] = static_cast<double>(n);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void BM_SimulateDayLong(benchmark::State& state) {
  const SimulationConfig c = dayLong();
  std::size_t n = 0;
  for (auto _ : state) {
    const SimulatedDive d = simulate(c, 7);
    n = d.log.size();
    benchmark::DoNotOptimize(d.log.mag_x_nT.data());
  }
  state.counters["samples"] = static_cast<double>(n);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * n));
}

void BM_WriteDayLong(benchmark::State& state) {
  const SimulatedDive d = simulate(dayLong(), 7);
  const std::string dir = (std::filesystem::path(AUVMAG_BENCH_WORK_DIR) / "simulate-day").string();
  for (auto _ : state) writeSimulation(d, dir);
  state.counters["samples"] = static_cast<double>(d.log.size());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * d.log.size()));
  std::filesystem::remove_all(dir);
}

}  // namespace

BENCHMARK_CAPTURE(BM_SimulatePreset, nemosens, "nemosens")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulatePreset, sentry, "sentry")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_SimulatePreset, hugin, "hugin")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SimulateDayLong)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK(BM_WriteDayLong)->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_MAIN();
