// The first vertical derivative of a 1024 × 1024 grid (1 m cells, a few dipoles and a regional
// slope): transformGrid in-process, `auvmag transform --op dz` and `gmt grdfft -D` as
// processes on the same GeoTIFF, timed in the same run. BM_DzVersusGmt times both processes in
// each iteration and reports their ratio, and the largest difference of the two results in
// the interior (GMT pads and tapers its own way, so the edges differ).

#include <benchmark/benchmark.h>
#include <gdal.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "export/geotiff.hpp"
#include "transforms/transforms.hpp"

namespace {

namespace fs = std::filesystem;
using auvmag::gridding::Grid;
using auvmag::transforms::Transform;

constexpr int kSize = 1024;

const Grid& input() {
  static const Grid grid = [] {
    Grid g;
    g.utm_zone = 31;
    g.west_m = 700000;
    g.north_m = 4770000;
    g.cell_m = 1;
    g.cols = g.rows = kSize;
    g.values.resize(static_cast<std::size_t>(kSize) * kSize);
    for (int r = 0; r < kSize; ++r) {
      for (int c = 0; c < kSize; ++c) {
        double v = 0.02 * c - 0.01 * r;
        for (int k = 0; k < 5; ++k) {
          const double x = c - 150.0 - 170 * k, y = r - 200.0 - 150 * k, z = 4.0 + k;
          v += 2000.0 * (2 * z * z - x * x - y * y) / std::pow(x * x + y * y + z * z, 2.5);
        }
        g.at(c, r) = v;
      }
    }
    return g;
  }();
  return grid;
}

fs::path workDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::path(AUVMAG_BENCH_WORK_DIR) / "transforms";
    fs::remove_all(d);
    fs::create_directories(d);
    auvmag::exporting::writeGeoTiff((d / "in.tif").string(), input());
    // GMT 6.4's grdfft reads a GDAL grid (in.tif=gd) wrongly (its peaks move and double):
    // it is given the same grid as netCDF.
    const std::string convert = "gmt grdconvert '" + (d / "in.tif").string() + "=gd' '" +
                                (d / "in.nc").string() + "' 2>/dev/null";
    if (std::system(convert.c_str()) != 0) fs::remove(d / "in.nc");
    return d;
  }();
  return dir;
}

double runTimed_s(const std::string& cmd) {
  const auto t0 = std::chrono::steady_clock::now();
  if (std::system(cmd.c_str()) != 0) return -1;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void BM_TransformGrid(benchmark::State& state) {
  const auto op = static_cast<Transform>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(auvmag::transforms::transformGrid(input(), op));
  state.SetLabel(auvmag::transforms::transformName(op));
  state.counters["cells"] = static_cast<double>(input().values.size());
}

// GMT's netCDF grid through GDAL, rows from the north; empty when it cannot be read.
std::vector<float> readNorthUp(const std::string& path) {
  GDALAllRegister();
  GDALDatasetH dataset = GDALOpen(path.c_str(), GA_ReadOnly);
  if (dataset == nullptr) return {};
  std::vector<float> v(static_cast<std::size_t>(kSize) * kSize);
  double transform[6] = {};
  const bool ok = GDALGetRasterXSize(dataset) == kSize && GDALGetRasterYSize(dataset) == kSize &&
                  GDALGetGeoTransform(dataset, transform) == CE_None &&
                  GDALRasterIO(GDALGetRasterBand(dataset, 1), GF_Read, 0, 0, kSize, kSize, v.data(),
                               kSize, kSize, GDT_Float32, 0, 0) == CE_None;
  GDALClose(dataset);
  if (!ok) return {};
  if (transform[5] > 0) {
    for (int r = 0; r < kSize / 2; ++r) {
      std::swap_ranges(v.begin() + r * kSize, v.begin() + (r + 1) * kSize,
                       v.begin() + (kSize - 1 - r) * kSize);
    }
  }
  return v;
}

// Largest |ours − GMT's| over the grid less a 128-cell margin, over the largest |ours| there.
double interiorDifference(const Grid& ours, const std::vector<float>& gmt) {
  if (gmt.size() != ours.values.size()) return NAN;
  double diff = 0, peak = 0;
  for (int r = 128; r < kSize - 128; ++r) {
    for (int c = 128; c < kSize - 128; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * kSize + c;
      diff = std::max(diff, std::abs(ours.values[i] - gmt[i]));
      peak = std::max(peak, std::abs(ours.values[i]));
    }
  }
  return diff / peak;
}

void BM_DzVersusGmt(benchmark::State& state) {
  if (std::system("command -v gmt >/dev/null 2>&1") != 0) {
    state.SkipWithError("gmt not on PATH");
    return;
  }
  const fs::path dir = workDir();
  if (!fs::exists(dir / "in.nc")) {
    state.SkipWithError("gmt grdconvert failed");
    return;
  }
  const std::string in = (dir / "in.tif").string();
  const std::string ours = std::string(AUVMAG_CLI) + " -q transform '" + in + "' --op dz --out '" +
                           (dir / "auvmag_dz.tif").string() + "' >/dev/null";
  const std::string gmt = "gmt grdfft '" + (dir / "in.nc").string() + "' -D -G'" +
                          (dir / "gmt_dz.nc").string() + "' 2>/dev/null";
  double auvmag_s = 0, gmt_s = 0;
  for (auto _ : state) {
    const double a = runTimed_s(ours), g = runTimed_s(gmt);
    if (a < 0 || g < 0) {
      state.SkipWithError("auvmag transform or gmt grdfft failed");
      return;
    }
    auvmag_s += a;
    gmt_s += g;
    state.SetIterationTime(a + g);
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["auvmag_ms"] = 1e3 * auvmag_s / n;
  state.counters["gmt_ms"] = 1e3 * gmt_s / n;
  state.counters["gmt/auvmag"] = gmt_s / auvmag_s;
  state.counters["interior_diff"] =
      interiorDifference(auvmag::exporting::readGeoTiff((dir / "auvmag_dz.tif").string()),
                         readNorthUp((dir / "gmt_dz.nc").string()));
}

}  // namespace

BENCHMARK(BM_TransformGrid)
    ->Arg(static_cast<int>(Transform::Dz))
    ->Arg(static_cast<int>(Transform::As))
    ->Arg(static_cast<int>(Transform::Rtp))
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DzVersusGmt)->UseManualTime()->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
