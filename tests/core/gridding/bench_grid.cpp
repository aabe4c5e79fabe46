// 750 000 survey-like samples (100 east-west lines 5 m apart over 1 km x 0.5 km, 0.13 m along
// track: an AUV at 1.3 m/s logging at 10 Hz) to a 1.5 m grid (667 x 334 cells), natural
// neighbour and linear (block medians, the default, and every sample), against the peer
// `gdal_grid -a linear` on the same points, extent and cell. Whole commands on a processed dive,
// with `gmt blockmedian | gmt surface` as well: bench_grid_peers.sh beside this file. gdal_grid's
// time includes reading the points (CSV through an OGR VRT); ours starts from the samples in
// memory, as the `grid` verb does after reading processed.csv. The ratios (gdal_grid time / ours,
// target >= 1) are printed after the table.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "gdal_grid_peer.hpp"
#include "gridding/interpolate.hpp"

using namespace auvmag::gridding;

namespace {

struct Survey {
  std::vector<double> e, n, v;
  Grid like;  ///< extent and cell of our grid, handed to gdal_grid
  auvmag::test::PeerPoints points;
};

constexpr double kCell_m = 1.5;

const Survey& survey() {
  static const Survey s = [] {
    Survey d;
    const double e0 = 690000.0, n0 = 4765000.0;
    for (int line = 0; line < 100; ++line) {
      for (int k = 0; k < 7500; ++k) {
        const double along = (line % 2 == 0 ? k : 7499 - k) * (1000.0 / 7499.0);
        d.e.push_back(e0 + along);
        // A track that wanders 0.4 m about the planned line, as a real one does.
        d.n.push_back(n0 + 2.5 + 5.0 * line + 0.4 * std::sin(along / 37.0 + line));
        const double x = d.e.back() - e0, y = d.n.back() - n0;
        d.v.push_back(60.0 * std::exp(-((x - 400) * (x - 400) + (y - 250) * (y - 250)) / 2.0e4) +
                      15.0 * std::sin(x / 120.0) * std::cos(y / 80.0));
      }
    }
    // The extent gridPoints chooses: the bounding box snapped outwards to whole cells.
    const auto [emin, emax] = std::minmax_element(d.e.begin(), d.e.end());
    const auto [nmin, nmax] = std::minmax_element(d.n.begin(), d.n.end());
    d.like.cell_m = kCell_m;
    d.like.west_m = std::floor(*emin / kCell_m) * kCell_m;
    d.like.north_m = std::ceil(*nmax / kCell_m) * kCell_m;
    d.like.cols = static_cast<int>(std::ceil(*emax / kCell_m) - std::floor(*emin / kCell_m));
    d.like.rows = static_cast<int>(std::ceil(*nmax / kCell_m) - std::floor(*nmin / kCell_m));
    d.like.values.assign(static_cast<std::size_t>(d.like.cols) * d.like.rows, 0.0);
    d.points = auvmag::test::writePeerPoints(AUVMAG_BENCH_WORK_DIR "/grid", d.e, d.n, d.v);
    return d;
  }();
  return s;
}

std::map<std::string, double> g_seconds;

template <class F>
void timed(benchmark::State& state, const std::string& name, F&& work) {
  double total = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    work();
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  g_seconds[name] = total / static_cast<double>(state.iterations());
}

void gridOurs(benchmark::State& state, Method method, Thinning thinning, const std::string& name) {
  const Survey& s = survey();
  GridOptions o;
  o.cell_m = kCell_m;
  o.method = method;
  o.thinning = thinning;
  std::size_t finite = 0;
  Grid g;
  timed(state, name, [&] {
    g = gridPoints(s.e, s.n, s.v, o);
    benchmark::DoNotOptimize(g.values.data());
  });
  for (double v : g.values) finite += std::isfinite(v);
  state.counters["samples"] = static_cast<double>(s.e.size());
  state.counters["cells"] = static_cast<double>(g.values.size());
  state.counters["filled"] = static_cast<double>(finite);
}

void BM_natural_neighbour(benchmark::State& state) {
  gridOurs(state, Method::NaturalNeighbour, Thinning::BlockMedian, "natural-neighbour");
}
void BM_linear(benchmark::State& state) {
  gridOurs(state, Method::Linear, Thinning::BlockMedian, "linear");
}
void BM_natural_neighbour_every_sample(benchmark::State& state) {
  gridOurs(state, Method::NaturalNeighbour, Thinning::None, "nn, every sample");
}
void BM_linear_every_sample(benchmark::State& state) {
  gridOurs(state, Method::Linear, Thinning::None, "linear, every sample");
}

void gdalGrid(benchmark::State& state, const std::string& env, const std::string& name) {
  const Survey& s = survey();
  const std::string out = AUVMAG_BENCH_WORK_DIR "/grid/gdal_linear.tif";
  const std::string cmd = auvmag::test::gdalGridCommand(s.points, s.like, out, env);
  timed(state, name, [&] {
    if (std::system(cmd.c_str()) != 0) state.SkipWithError(("failed: " + cmd).c_str());
  });
  state.counters["cells"] = static_cast<double>(s.like.values.size());
}

void BM_gdal_grid_linear(benchmark::State& state) { gdalGrid(state, "", "gdal_grid"); }
void BM_gdal_grid_linear_1_thread(benchmark::State& state) {
  gdalGrid(state, "GDAL_NUM_THREADS=1 ", "gdal_grid 1 thread");
}

}  // namespace

BENCHMARK(BM_natural_neighbour)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_linear)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_natural_neighbour_every_sample)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
BENCHMARK(BM_linear_every_sample)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_gdal_grid_linear)->Unit(benchmark::kMillisecond)->Iterations(2)->UseRealTime();
BENCHMARK(BM_gdal_grid_linear_1_thread)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  survey();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  for (const char* peer : {"gdal_grid", "gdal_grid 1 thread"}) {
    if (!g_seconds.count(peer)) continue;
    for (const char* ours :
         {"natural-neighbour", "linear", "nn, every sample", "linear, every sample"}) {
      if (!g_seconds.count(ours)) continue;
      std::printf("%-20s %7.3f s  vs %-18s %7.3f s  ratio %.2fx\n", ours, g_seconds[ours], peer,
                  g_seconds[peer], g_seconds[peer] / g_seconds[ours]);
    }
  }
  return 0;
}
