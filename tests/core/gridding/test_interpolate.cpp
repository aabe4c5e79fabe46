#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "gridding/interpolate.hpp"

using namespace auvmag::gridding;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Real UTM magnitudes, so that the test also covers the precision at large coordinates.
constexpr double kE0 = 712000.0, kN0 = 4770000.0;

double linearField(double e, double n) { return 120.0 + 0.02 * (e - kE0) - 0.05 * (n - kN0); }

struct Samples {
  std::vector<double> e, n, v;
};

/// Uniform random points over [0, w] × [0, h] (offset by kE0, kN0), values of linearField.
Samples randomSamples(std::size_t count, double w, double h, std::uint32_t seed) {
  std::mt19937 gen(seed);
  Samples s;
  for (std::size_t i = 0; i < count; ++i) {
    s.e.push_back(kE0 + w * (gen() / 4294967296.0));
    s.n.push_back(kN0 + h * (gen() / 4294967296.0));
    s.v.push_back(linearField(s.e.back(), s.n.back()));
  }
  return s;
}

/// Compares the finite cells with linearField; returns how many there were.
std::size_t checkLinear(const Grid& g, double relative) {
  std::size_t finite = 0;
  double worst = 0;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const double v = g.at(c, r);
      if (std::isnan(v)) continue;
      ++finite;
      const double truth = linearField(g.centreEast(c), g.centreNorth(r));
      worst = std::max(worst, std::abs(v - truth) / std::abs(truth));
    }
  }
  CHECK(worst < relative);
  return finite;
}

}  // namespace

TEST_CASE("natural neighbour reproduces a linear field exactly inside the hull") {
  const Samples s = randomSamples(4000, 200.0, 100.0, 7);
  GridOptions o;
  o.cell_m = 2.0;
  o.max_distance_m = 50.0;
  // The interpolant itself: a block median of three samples is off their plane.
  o.thinning = Thinning::None;
  const Grid g = gridPoints(s.e, s.n, s.v, o);
  CHECK(g.cols == 100);  // snapped to whole 2 m cells: 712000 to 712200
  CHECK(g.rows == 50);
  CHECK(g.west_m == 712000.0);
  CHECK(g.north_m == 4770100.0);
  // The hull of 4000 uniform points misses only a sliver along the edges.
  CHECK(checkLinear(g, 1e-9) > 0.95 * g.cols * g.rows);
}

TEST_CASE("linear (barycentric) reproduces a linear field exactly inside the hull") {
  const Samples s = randomSamples(4000, 200.0, 100.0, 11);
  GridOptions o;
  o.cell_m = 2.0;
  o.method = Method::Linear;
  o.max_distance_m = 50.0;
  o.thinning = Thinning::None;
  const Grid g = gridPoints(s.e, s.n, s.v, o);
  CHECK(checkLinear(g, 1e-9) > 0.95 * g.cols * g.rows);
}

TEST_CASE("cells farther than max_distance from every sample are no data") {
  // Two dense lines 100 m apart: the middle is inside the hull but far from any sample.
  Samples s;
  for (int i = 0; i <= 1000; ++i) {
    for (double y : {0.0, 100.0}) {
      s.e.push_back(kE0 + 0.1 * i);
      s.n.push_back(kN0 + y);
      s.v.push_back(linearField(s.e.back(), s.n.back()));
    }
  }
  for (Method m : {Method::NaturalNeighbour, Method::Linear}) {
    GridOptions o;
    o.cell_m = 1.0;  // default max distance 3 m
    o.method = m;
    const Grid g = gridPoints(s.e, s.n, s.v, o);
    REQUIRE(g.rows == 100);
    for (int c = 1; c < g.cols - 1; ++c) {
      CHECK(std::isfinite(g.at(c, 0)));   // 0.5 m from the northern line
      CHECK(std::isfinite(g.at(c, 2)));   // 2.5 m
      CHECK(std::isnan(g.at(c, 3)));      // 3.5 m
      CHECK(std::isnan(g.at(c, 50)));     // 49.5 m
      CHECK(std::isfinite(g.at(c, 97)));  // 2.5 m from the southern line
    }
    o.max_distance_m = 60.0;
    const Grid wide = gridPoints(s.e, s.n, s.v, o);
    REQUIRE(wide.cols == 100);
    CHECK(std::isfinite(wide.at(50, 50)));
    CHECK(wide.at(50, 50) == Approx(linearField(wide.centreEast(50), wide.centreNorth(50))));
  }
}

TEST_CASE("duplicate positions are averaged, NaN samples skipped") {
  Samples s;
  s.e = {0, 10, 0, 10, 5, 5, kNaN, 3};
  s.n = {0, 0, 10, 10, 5, 5, 3, 3};
  s.v = {0, 0, 0, 0, 10, 30, 99, kNaN};
  for (Method m : {Method::NaturalNeighbour, Method::Linear}) {
    GridOptions o;
    o.cell_m = 2.0;
    o.method = m;
    const Grid g = gridPoints(s.e, s.n, s.v, o);
    REQUIRE(g.cols == 5);
    REQUIRE(g.rows == 5);
    CHECK(g.at(2, 2) == Approx(20.0).margin(1e-12));  // the centre (5, 5): mean of 10 and 30
    CHECK(g.at(0, 4) >= 0.0);
    CHECK(g.at(0, 4) < 20.0);
  }
}

TEST_CASE("the extent is the bounding box snapped outwards to whole cells") {
  const Grid g = gridPoints({3.3, 17.9, 10.0}, {-4.1, 5.2, -3.0}, {1, 2, 3}, GridOptions{2.0});
  CHECK(g.west_m == 2.0);
  CHECK(g.cols == 8);  // 2 to 18
  CHECK(g.north_m == 6.0);
  CHECK(g.rows == 6);  // -6 to 6
}

TEST_CASE("too few or collinear samples, a bad cell and a cancel are refused") {
  CHECK_THROWS_AS(gridPoints({0, 1}, {0, 1}, {1, 2}, GridOptions{1.0}), auvmag::Error);
  CHECK_THROWS_AS(gridPoints({0, 1, 2}, {0, 1, 2}, {1, 2, 3}, GridOptions{1.0}), auvmag::Error);
  CHECK_THROWS_AS(gridPoints({0, 1, 0}, {0, 0, 1}, {1, 2, 3}, GridOptions{0.0}), auvmag::Error);
  CHECK_THROWS_AS(gridPoints({0, 1e6, 0}, {0, 0, 1e6}, {1, 2, 3}, GridOptions{0.01}),
                  auvmag::Error);
  auvmag::Progress progress;
  progress.cancel();
  const Samples s = randomSamples(100, 50, 50, 3);
  CHECK_THROWS_AS(gridPoints(s.e, s.n, s.v, GridOptions{1.0}, &progress), auvmag::Cancelled);
}

TEST_CASE("progress reaches 1 through the rows") {
  const Samples s = randomSamples(500, 40, 30, 5);
  double last = -1;
  int calls = 0;
  auvmag::Progress progress([&](double f, const std::string&) {
    CHECK(f >= last);
    last = f;
    ++calls;
  });
  const Grid g = gridPoints(s.e, s.n, s.v, GridOptions{1.0}, &progress);
  CHECK(last == 1.0);
  // The rows are shared out over the cores: a row finished while another thread reports goes
  // unreported, one reported at a time keeps the fractions in order.
  CHECK(calls >= g.rows / 2);
}

TEST_CASE("gridGeographic grids in the survey's UTM zone") {
  std::vector<double> lat, lon, v;
  for (int i = 0; i < 30; ++i) {
    for (int j = 0; j < 30; ++j) {
      lat.push_back(43.0 + 0.0001 * i);
      lon.push_back(6.0 + 0.0001 * j);
      v.push_back(1.0);
    }
  }
  const Grid g = gridGeographic(lat, lon, v, GridOptions{2.0});
  CHECK(g.utm_zone == 32);
  CHECK(g.northern);
  CHECK(g.epsg() == 32632);
  // 6E is 3 degrees west of zone 32's meridian (9E): 244.5 km at 43N, easting 255 466 m.
  CHECK(g.west_m > 255400.0);
  CHECK(g.west_m < 255500.0);
}

TEST_CASE("method words") {
  CHECK(parseMethod("natural-neighbour") == Method::NaturalNeighbour);
  CHECK(parseMethod("linear") == Method::Linear);
  CHECK_THROWS_AS(parseMethod("kriging"), auvmag::Error);
}

TEST_CASE("an empty grid is refused, saying why; a sparse one is warned about") {
  // One straight profile with 2 cm of jitter across: a strip far narrower than the cell.
  Samples line;
  for (int i = 0; i < 100; ++i) {
    line.e.push_back(kE0 + i);
    line.n.push_back(kN0 + 0.5 * i + (i % 2 == 0 ? 0.02 : -0.02));
    line.v.push_back(1.0);
  }
  REQUIRE_THROWS_WITH(gridPoints(line.e, line.n, line.v, GridOptions{1.5}),
                      Catch::StartsWith("all samples lie within a strip 0.037 m wide, narrower "
                                        "than the 1.5 m cell (a single straight profile?): a "
                                        "natural-neighbour grid needs samples spread in two "
                                        "directions"));
  // Samples on a 10 m lattice, cell centres 5 m from every one of them.
  Samples lattice;
  for (int i = 0; i < 5; ++i) {
    for (int j = 0; j < 5; ++j) {
      lattice.e.push_back(10.0 * i);
      lattice.n.push_back(10.0 * j);
      lattice.v.push_back(i + j);
    }
  }
  GridOptions tiny{10.0};
  tiny.max_distance_m = 4.0;
  // The samples where they are: a block median would move the east and south edges' pairs
  // of samples (one 10 m cell each) to their midpoints, 5 m inside.
  tiny.thinning = Thinning::None;
  REQUIRE_THROWS_WITH(gridPoints(lattice.e, lattice.n, lattice.v, tiny),
                      "no cell of the grid has a value: the maximum distance 4 m (--max-distance, "
                      "project key grid.max_distance_m) is too small for the 10 m cell, no cell "
                      "centre lies within it of a sample; raise it (the default is 3 x the cell, "
                      "30 m)");
  tiny.max_distance_m = 7.1;  // just above 5√2 m: every cell centre is that far from a sample
  const Grid full = gridPoints(lattice.e, lattice.n, lattice.v, tiny);
  CHECK(filledCells(full) == 16);
  CHECK(coverageWarning(full, tiny).empty());
  GridOptions fine{0.5};
  // Only the cells touching a sample (centres 0.354 m away): 4 around each inner sample, 2
  // beside each edge one, 1 at each corner, 64 of 80 x 80.
  fine.max_distance_m = 0.4;
  const Grid sparse = gridPoints(lattice.e, lattice.n, lattice.v, fine);
  CHECK(filledCells(sparse) == 64);
  CHECK(coverageWarning(sparse, fine) ==
        "only 1.0 % of the grid's 6400 cells have a value (the rest lie outside the samples' "
        "hull or farther than 0.400 m from every sample): check --max-distance "
        "(grid.max_distance_m) and --cell");
}

TEST_CASE("valueRange: the extremes of the cells with a value, holes and infinities skipped") {
  auvmag::gridding::Grid g;
  g.cols = 3;
  g.rows = 2;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  g.values = {nan, -2.5, 7.25, std::numeric_limits<double>::infinity(), 0.5, nan};
  const auvmag::gridding::ValueRange r = auvmag::gridding::valueRange(g);
  CHECK(r.min == -2.5);
  CHECK(r.max == 7.25);
  CHECK(r.cells == 3);
  g.values.assign(6, nan);
  const auvmag::gridding::ValueRange empty = auvmag::gridding::valueRange(g);
  CHECK(empty.cells == 0);
  CHECK(std::isnan(empty.min));
  CHECK(std::isnan(empty.max));
}
