// A 1 km × 0.5 km survey map at 1.5 m (667 × 334 cells) continued 20 m up, as for a comparison
// with a surface survey.

#include <benchmark/benchmark.h>

#include <cmath>

#include "continuation/upward.hpp"

namespace {

void BM_ContinueGrid(benchmark::State& state) {
  auvmag::gridding::Grid g;
  g.cell_m = 1.5;
  g.cols = 667;
  g.rows = 334;
  g.values.resize(static_cast<std::size_t>(g.cols) * g.rows);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const double x = c * g.cell_m - 500, y = r * g.cell_m - 250;
      g.at(c, r) = 300.0 * std::exp(-(x * x + y * y) / 50.0) + 0.01 * x;
    }
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(auvmag::continuation::continueUpward(g, state.range(0)));
  }
  state.counters["cells"] = static_cast<double>(g.values.size());
}
BENCHMARK(BM_ContinueGrid)->Arg(5)->Arg(20)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
