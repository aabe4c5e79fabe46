// Upward continuation of a grid against the exact field of a point dipole at the higher level.
// The anomaly is computed as t̂·b (the first-order total-field anomaly, exactly harmonic), so
// the comparison measures the continuation alone and not the |B_main + b| − |B_main|
// non-linearity.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <thread>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/units.hpp"
#include "continuation/upward.hpp"
#include "simulation/field.hpp"

using auvmag::gridding::Grid;
using namespace auvmag::continuation;
using auvmag::degToRad;

namespace {

// IGRF-like main-field direction (NED): inclination 60°, declination 2°.
Eigen::Vector3d mainFieldDirection() {
  const double inc = degToRad(60), dec = degToRad(2);
  return {std::cos(inc) * std::cos(dec), std::cos(inc) * std::sin(dec), std::sin(inc)};
}

struct Source {
  double north_m, east_m, depth_m;  ///< depth below the grid's lowest level (positive down)
  Eigen::Vector3d moment_Am2;
};

// Induced moment of 190 A·m²: a 241 nT peak 5 m above it.
Source wreck(const Grid& g) {
  const double north = g.north_m - 0.5 * g.rows * g.cell_m + 0.3;
  const double east = g.west_m + 0.5 * g.cols * g.cell_m - 0.4;
  return {north, east, 5.0, 190.0 * mainFieldDirection()};
}

Grid emptyGrid(int cols, int rows, double cell_m) {
  Grid g;
  g.utm_zone = 32;
  g.west_m = 500000;
  g.north_m = 6000000;
  g.cell_m = cell_m;
  g.cols = cols;
  g.rows = rows;
  g.values.assign(static_cast<std::size_t>(cols) * rows, 0.0);
  return g;
}

// Anomaly t̂·b at `above_m` metres above the grid's level (level 0 is 5 m above the source).
Grid dipoleAnomaly(Grid g, const Source& s, double above_m) {
  const Eigen::Vector3d t = mainFieldDirection();
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector3d offset(g.centreNorth(r) - s.north_m, g.centreEast(c) - s.east_m,
                                   -(s.depth_m + above_m));
      g.at(c, r) = t.dot(auvmag::simulation::dipoleField_nT(s.moment_Am2, offset));
    }
  }
  return g;
}

struct Errors {
  double max_nT = 0, rms_nT = 0, peak_nT = 0;
};

// Over the cells where `computed` has data.
Errors compare(const Grid& computed, const Grid& truth) {
  Errors e;
  double sum2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < truth.values.size(); ++i) {
    e.peak_nT = std::max(e.peak_nT, std::abs(truth.values[i]));
    if (std::isnan(computed.values[i])) continue;
    const double d = computed.values[i] - truth.values[i];
    e.max_nT = std::max(e.max_nT, std::abs(d));
    sum2 += d * d;
    ++n;
  }
  e.rms_nT = std::sqrt(sum2 / static_cast<double>(n));
  return e;
}

void report(const char* what, double dh, const Errors& e) {
  std::printf(
      "%-28s dh %4.0f m: peak %8.3f nT  max error %7.4f nT (%.3f %%)  RMS %7.4f nT "
      "(%.4f %%)\n",
      what, dh, e.peak_nT, e.max_nT, 100 * e.max_nT / e.peak_nT, e.rms_nT,
      100 * e.rms_nT / e.peak_nT);
}

}  // namespace

TEST_CASE("upward continuation of a dipole anomaly matches the field at the higher level") {
  // 400 m east-west by 300 m north-south at 1 m: not square, so rows and columns cannot be
  // swapped unnoticed (the inclined, slightly declined dipole is not symmetric).
  const Grid base = emptyGrid(400, 300, 1.0);
  const Source s = wreck(base);
  const Grid low = dipoleAnomaly(base, s, 0.0);
  REQUIRE(compare(low, low).peak_nT == Approx(241.2).epsilon(0.001));
  for (double dh : {5.0, 10.0, 20.0}) {
    const Grid up = continueUpward(low, dh);
    const Errors e = compare(up, dipoleAnomaly(base, s, dh));
    report("dipole", dh, e);
    CHECK(e.max_nT < 0.02 * e.peak_nT);
    CHECK(e.rms_nT < 0.002 * e.peak_nT);
    // The field really changed: the peak at the higher level is several times smaller.
    CHECK(e.peak_nT < 0.3 * compare(low, low).peak_nT);
  }
}

TEST_CASE("continuation keeps the georeferencing") {
  const Grid base = emptyGrid(120, 80, 1.5);
  const Grid up = continueUpward(dipoleAnomaly(base, wreck(base), 0.0), 10.0);
  CHECK(up.utm_zone == 32);
  CHECK(up.northern);
  CHECK(up.west_m == base.west_m);
  CHECK(up.north_m == base.north_m);
  CHECK(up.cell_m == base.cell_m);
  CHECK(up.cols == 120);
  CHECK(up.rows == 80);
  CHECK(up.values.size() == base.values.size());
}

TEST_CASE("a grid with a no-data border and a missing line continues like the full one") {
  const Grid base = emptyGrid(400, 300, 1.0);
  const Source s = wreck(base);
  Grid low = dipoleAnomaly(base, s, 0.0);
  // Survey footprint: an ellipse of 180 m by 130 m semi-axes, and a line 2 cells wide missing
  // 30 m north of the source.
  std::size_t holes = 0;
  for (int r = 0; r < low.rows; ++r) {
    for (int c = 0; c < low.cols; ++c) {
      const double e = (c - 199.5) / 180.0, n = (r - 149.5) / 130.0;
      if (e * e + n * n > 1 || r == 119 || r == 120) {
        low.at(c, r) = Grid::kNoData;
        ++holes;
      }
    }
  }
  REQUIRE(holes > 20000);
  for (double dh : {5.0, 10.0, 20.0}) {
    const Grid up = continueUpward(low, dh);
    for (std::size_t i = 0; i < low.values.size(); ++i) {
      REQUIRE(std::isnan(up.values[i]) == std::isnan(low.values[i]));
    }
    const Errors e = compare(up, dipoleAnomaly(base, s, dh));
    report("dipole, NaN border and gap", dh, e);
    CHECK(e.max_nT < 0.02 * e.peak_nT);
  }
}

TEST_CASE("the mean and a plane are carried through unchanged") {
  const Grid base = emptyGrid(300, 260, 1.0);
  const Source s = wreck(base);
  Grid low = dipoleAnomaly(base, s, 0.0);
  auto plane = [](int c, int r) { return 48000.0 + 0.05 * c - 0.08 * r; };
  for (int r = 0; r < low.rows; ++r) {
    for (int c = 0; c < low.cols; ++c) low.at(c, r) += plane(c, r);
  }
  const double dh = 10.0;
  Grid up = continueUpward(low, dh);
  for (int r = 0; r < up.rows; ++r) {
    for (int c = 0; c < up.cols; ++c) up.at(c, r) -= plane(c, r);
  }
  const Errors e = compare(up, dipoleAnomaly(base, s, dh));
  report("dipole on a plane", dh, e);
  CHECK(e.max_nT < 0.02 * e.peak_nT);
}

TEST_CASE("a constant grid stays constant, with or without gaps") {
  Grid g = emptyGrid(90, 70, 2.0);
  std::fill(g.values.begin(), g.values.end(), 51234.5);
  for (int r = 0; r < 10; ++r) g.at(3 * r, r) = Grid::kNoData;
  for (Detrend d : {Detrend::Mean, Detrend::Plane}) {
    ContinuationOptions options;
    options.detrend = d;
    const Grid up = continueUpward(g, 25.0, options);
    for (std::size_t i = 0; i < g.values.size(); ++i) {
      if (std::isnan(g.values[i])) {
        REQUIRE(std::isnan(up.values[i]));
      } else {
        REQUIRE(up.values[i] == Approx(51234.5).margin(1e-8));
      }
    }
  }
}

TEST_CASE("a plane stays the same plane") {
  Grid g = emptyGrid(64, 48, 1.0);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) g.at(c, r) = 3.0 + 0.7 * c - 0.2 * r;
  }
  const Grid up = continueUpward(g, 15.0);
  for (std::size_t i = 0; i < g.values.size(); ++i) {
    REQUIRE(up.values[i] == Approx(g.values[i]).margin(1e-8));
  }
}

TEST_CASE("continuation by 0 m returns the grid") {
  const Grid base = emptyGrid(50, 40, 1.0);
  Grid low = dipoleAnomaly(base, wreck(base), 0.0);
  low.at(0, 0) = Grid::kNoData;
  const Grid same = continueUpward(low, 0.0);
  REQUIRE(std::isnan(same.at(0, 0)));
  for (std::size_t i = 1; i < low.values.size(); ++i) REQUIRE(same.values[i] == low.values[i]);
}

TEST_CASE("a single row or column of data continues as a 1-cell-wide grid") {
  Grid g = emptyGrid(200, 1, 1.0);
  for (int c = 0; c < g.cols; ++c) g.at(c, 0) = 5.0 + 0.01 * c;
  const Grid up = continueUpward(g, 10.0);
  for (int c = 0; c < g.cols; ++c) REQUIRE(up.at(c, 0) == Approx(g.at(c, 0)).margin(1e-8));
}

TEST_CASE("bad requests are refused with a message") {
  const Grid base = emptyGrid(30, 20, 1.0);
  const Grid g = dipoleAnomaly(base, wreck(base), 0.0);
  CHECK_THROWS_WITH(continueUpward(g, -5.0), Catch::Contains("downward"));
  CHECK_THROWS_AS(continueUpward(g, std::nan("")), auvmag::Error);
  CHECK_THROWS_AS(continueUpward(g, INFINITY), auvmag::Error);
  CHECK_THROWS_WITH(continueUpward(emptyGrid(0, 0, 1.0), 5.0), Catch::Contains("empty"));
  Grid wrong = g;
  wrong.values.pop_back();
  CHECK_THROWS_WITH(continueUpward(wrong, 5.0), Catch::Contains("599 values"));
  Grid nodata = g;
  std::fill(nodata.values.begin(), nodata.values.end(), Grid::kNoData);
  CHECK_THROWS_WITH(continueUpward(nodata, 5.0), Catch::Contains("no data"));
  Grid infinite = g;
  infinite.at(4, 2) = INFINITY;
  CHECK_THROWS_WITH(continueUpward(infinite, 5.0), Catch::Contains("column 5, row 3"));
  Grid cell = g;
  cell.cell_m = 0;
  CHECK_THROWS_WITH(continueUpward(cell, 5.0), Catch::Contains("cell size"));
  CHECK_THROWS_WITH(continueUpward(g, 1e6), Catch::Contains("too many"));
}

TEST_CASE("a raised cancel flag stops the continuation") {
  const Grid base = emptyGrid(60, 50, 1.0);
  const Grid g = dipoleAnomaly(base, wreck(base), 0.0);
  std::vector<double> fractions;
  auvmag::Progress progress([&](double f, const std::string&) { fractions.push_back(f); });
  continueUpward(g, 5.0, {}, &progress);
  REQUIRE(!fractions.empty());
  CHECK(fractions.back() == 1.0);
  CHECK(std::is_sorted(fractions.begin(), fractions.end()));
  progress.cancel();
  CHECK_THROWS_AS(continueUpward(g, 5.0, {}, &progress), auvmag::Cancelled);
}

TEST_CASE("concurrent continuations give the same result as one at a time") {
  const Grid base = emptyGrid(150, 110, 1.0);
  const Grid g = dipoleAnomaly(base, wreck(base), 0.0);
  const Grid expected = continueUpward(g, 7.0);
  std::vector<Grid> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back([&g, &r] { r = continueUpward(g, 7.0); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) REQUIRE(r.values == expected.values);
}
