// The map's grid layer: setGrid projects every cell corner UTM -> lat/lon -> the map's local
// projection and builds one quad per finite cell, on the GUI thread. Measured for grids of
// 100 × 100, 400 × 400 and 1000 × 1000 cells of 5 m, and the saturation change that only
// recomputes the colour range.

#include <benchmark/benchmark.h>

#include <QApplication>
#include <cmath>
#include <memory>

#include "gridding/utm.hpp"
#include "map/TrackMapView.hpp"

namespace {

using auvmag::widgets::TrackMapView;

std::shared_ptr<const auvmag::gridding::Grid> makeGrid(int n) {
  auto g = std::make_shared<auvmag::gridding::Grid>();
  g->utm_zone = 31;
  g->northern = true;
  g->cell_m = 5;
  g->cols = g->rows = n;
  g->west_m = 740000;
  g->north_m = 4771000;
  g->values.resize(static_cast<std::size_t>(n) * n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) g->at(c, r) = std::sin(0.05 * c) * std::cos(0.03 * r) * 40;
  return g;
}

TrackMapView& view() {
  // Never deleted: a widget must not outlive the QApplication, which main() destroys first.
  static auto* v = new TrackMapView;
  return *v;
}

void BM_SetGrid(benchmark::State& state) {
  const auto grid = makeGrid(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    view().setGrid(grid, QStringLiteral("anomaly"), QStringLiteral("nT"));
    benchmark::DoNotOptimize(view().gridColourRange());
  }
  state.counters["cells"] = static_cast<double>(grid->values.size());
  state.counters["cells/s"] = benchmark::Counter(static_cast<double>(grid->values.size()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SetGrid)->Arg(100)->Arg(400)->Arg(1000)->Unit(benchmark::kMillisecond);

void BM_Saturation(benchmark::State& state) {
  const auto grid = makeGrid(static_cast<int>(state.range(0)));
  view().setGrid(grid, QStringLiteral("anomaly"), QStringLiteral("nT"));
  double low = 1;
  for (auto _ : state) {
    view().setSaturationPercentiles(low, 100 - low);
    low = low == 1 ? 2 : 1;
  }
  state.counters["cells"] = static_cast<double>(grid->values.size());
}
BENCHMARK(BM_Saturation)->Arg(1000)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
