// Tiles and thinning against the whole-grid triangulation of every sample, on survey-like
// samples: lines of a dive with the track's wander, rotated so that the hull's edges cross the
// tiles' halos at a slant, and tie lines across them.

#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "gridding/interpolate.hpp"

using namespace auvmag::gridding;

namespace {

constexpr double kE0 = 690000.0, kN0 = 4765000.0;

/// A smooth anomaly (m, nT): a 60 nT source and a gentle geology.
double field(double e, double n) {
  const double x = e - kE0, y = n - kN0;
  return 60.0 * std::exp(-((x - 150) * (x - 150) + (y - 90) * (y - 90)) / 800.0) +
         15.0 * std::sin(x / 60.0) * std::cos(y / 40.0);
}

struct Dive {
  std::vector<double> e, n, v;
};

/// 36 lines 5 m apart, 300 m long at 0.13 m along track, heading 30 degrees, plus 3 tie lines.
/// The values carry white noise of `noise_nT` averaged over `smooth` samples along the track
/// (1: raw), as processing's low-pass leaves it.
Dive dive(double noise_nT, int smooth = 1) {
  std::mt19937 gen(3);
  std::normal_distribution<double> noise(0.0, noise_nT);
  std::vector<double> window(static_cast<std::size_t>(smooth), 0.0);
  std::size_t next = 0;
  Dive d;
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  const auto add = [&](double along, double across) {
    window[next++ % window.size()] = noise(gen);
    double mean = 0;
    for (double w : window) mean += w / static_cast<double>(window.size());
    d.e.push_back(kE0 + 100.0 + along * s + across * c);
    d.n.push_back(kN0 + along * c - across * s);
    d.v.push_back(field(d.e.back(), d.n.back()) + mean);
  };
  for (int line = 0; line < 36; ++line) {
    for (int k = 0; k < 2300; ++k) {
      const double along = 0.13 * k;
      add(along, 5.0 * line + 0.4 * std::sin(along / 37.0 + line));
    }
  }
  for (int tie = 0; tie < 3; ++tie) {
    for (int k = 0; k < 1400; ++k) add(40.0 + 110.0 * tie + 0.3 * std::sin(k / 50.0), 0.13 * k);
  }
  return d;
}

}  // namespace

TEST_CASE("tiles give the cells of one whole-grid triangulation, to 1e-9 nT, within the tracks") {
  const Dive d = dive(1.0);
  for (Method method : {Method::NaturalNeighbour, Method::Linear}) {
    for (Thinning thinning : {Thinning::BlockMedian, Thinning::None}) {
      GridOptions o;
      o.cell_m = 1.5;
      o.method = method;
      o.thinning = thinning;
      o.tile_cells = 0;
      const Grid whole = gridPoints(d.e, d.n, d.v, o);
      o.tile_cells = 48;  // 5 x 6 tiles, each with a 32-cell halo
      const Grid tiled = gridPoints(d.e, d.n, d.v, o);
      REQUIRE(tiled.values.size() == whole.values.size());
      std::size_t filled = 0, differ = 0, outside_differ = 0;
      double worst = 0;
      for (int r = 0; r < whole.rows; ++r) {
        for (int c = 0; c < whole.cols; ++c) {
          const double a = whole.at(c, r), b = tiled.at(c, r);
          const bool same = std::isnan(a) ? std::isnan(b) : std::abs(a - b) <= 1e-9;
          // Between the outermost lines a cell's natural neighbours are near it; outside them,
          // in the slivers up to the hull (a track bending away from a hull edge, tie lines
          // overshooting the last line), they can lie along the track beyond the halo.
          const double x = whole.centreEast(c) - kE0 - 100.0, y = whole.centreNorth(r) - kN0;
          const double across = x * std::cos(M_PI / 6) - y * std::sin(M_PI / 6);
          if (across < 0.5 || across > 175.0) {
            outside_differ += !same;
            continue;
          }
          if (std::isnan(a) != std::isnan(b)) {
            ++differ;
          } else if (!std::isnan(a)) {
            ++filled;
            worst = std::max(worst, std::abs(a - b));
          }
        }
      }
      INFO(methodName(method) << ", " << thinningName(thinning) << ": " << filled
                              << " cells, worst " << worst << " nT; " << outside_differ
                              << " cells differ between the outermost track and the hull");
      CHECK(filled > 20000);
      CHECK(differ == 0);
      // Not bit for bit: CGAL walks the same natural neighbours in another order in another
      // triangulation's memory, so the sums round differently.
      CHECK(worst < 1e-9);
      CHECK(outside_differ < 40);
    }
  }
}

TEST_CASE("block median thinning is within 2 % of every sample's error from the truth") {
  // nemosens' 1.3 nT noise floor through processing's 0.3 Hz low-pass at 1.5 m/s: averaged
  // over about 5 m of track. (Raw white noise is averaged along the dense lines by the natural
  // neighbours of every sample better than by one median a cell.)
  const Dive d = dive(1.3, 39);
  GridOptions o;
  o.cell_m = 1.5;
  double rms[2] = {0, 0};
  std::size_t cells[2] = {0, 0};
  for (Thinning thinning : {Thinning::None, Thinning::BlockMedian}) {
    o.thinning = thinning;
    const Grid g = gridPoints(d.e, d.n, d.v, o);
    const int k = thinning == Thinning::BlockMedian;
    for (int r = 0; r < g.rows; ++r) {
      for (int c = 0; c < g.cols; ++c) {
        if (std::isnan(g.at(c, r))) continue;
        const double e = g.at(c, r) - field(g.centreEast(c), g.centreNorth(r));
        rms[k] += e * e;
        ++cells[k];
      }
    }
    rms[k] = std::sqrt(rms[k] / static_cast<double>(cells[k]));
  }
  INFO("every sample " << rms[0] << " nT rms over " << cells[0] << " cells, block median " << rms[1]
                       << " nT over " << cells[1]);
  CHECK(cells[1] > 0.99 * cells[0]);
  // Thinned, the samples lie a cell apart along the track instead of 0.13 m: the interpolation
  // error along it, h^2 |f''| / 8, grows with h (0.04 nT at 1.5 m on the source's flank).
  CHECK(rms[1] <= 1.02 * rms[0]);
  CHECK(rms[1] < 0.7);
}
