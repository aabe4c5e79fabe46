// A smooth field gridded here and by GDAL's `gdal_grid -a linear` on the same points: our linear
// method is the same interpolant (Delaunay + barycentric), so it must agree to rounding; natural
// neighbour differs from it by the interpolation error only, far below the field's variation.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>

#include "gdal_grid_peer.hpp"
#include "gridding/interpolate.hpp"
#include "test_output.hpp"

using namespace auvmag::gridding;

namespace {

double smoothField(double e, double n) {
  return 40.0 * std::sin((e - 500000.0) / 90.0) * std::cos((n - 4760000.0) / 70.0) + 5.0;
}

}  // namespace

TEST_CASE("natural neighbour and linear agree with gdal_grid -a linear") {
  std::mt19937 gen(42);
  std::vector<double> e, n, v;
  for (int i = 0; i < 30000; ++i) {
    e.push_back(500000.0 + 300.0 * (gen() / 4294967296.0));
    n.push_back(4760000.0 + 200.0 * (gen() / 4294967296.0));
    v.push_back(smoothField(e.back(), n.back()));
  }
  GridOptions o;
  o.cell_m = 2.0;
  o.max_distance_m = 20.0;
  // gdal_grid's points, not their block medians: the same interpolant on the same points.
  o.thinning = Thinning::None;
  const Grid nn = gridPoints(e, n, v, o);
  o.method = Method::Linear;
  const Grid lin = gridPoints(e, n, v, o);

  const std::string dir = auvmag::testing::freshOutputDir("gridding_gdal_grid_peer").string();
  const auto points = auvmag::test::writePeerPoints(dir, e, n, v);
  const std::string out = dir + "/gdal_linear.tif";
  REQUIRE(std::system(auvmag::test::gdalGridCommand(points, nn, out).c_str()) == 0);
  const Grid peer = auvmag::test::readPeerGrid(out, nn);

  std::size_t both = 0;
  std::vector<double> diffs;
  double max_lin_truth = 0;
  double max_lin = 0, max_nn = 0, max_nn_truth = 0, max_peer_truth = 0;
  for (int r = 0; r < nn.rows; ++r) {
    for (int c = 0; c < nn.cols; ++c) {
      const double p = peer.at(c, r);
      if (std::isnan(p) || std::isnan(nn.at(c, r)) || std::isnan(lin.at(c, r))) continue;
      ++both;
      const double truth = smoothField(nn.centreEast(c), nn.centreNorth(r));
      max_lin = std::max(max_lin, std::abs(lin.at(c, r) - p));
      diffs.push_back(std::abs(lin.at(c, r) - p));
      max_lin_truth = std::max(max_lin_truth, std::abs(lin.at(c, r) - truth));
      max_nn = std::max(max_nn, std::abs(nn.at(c, r) - p));
      max_nn_truth = std::max(max_nn_truth, std::abs(nn.at(c, r) - truth));
      max_peer_truth = std::max(max_peer_truth, std::abs(p - truth));
    }
  }
  std::sort(diffs.begin(), diffs.end());
  const double median_lin = diffs[diffs.size() / 2];
  INFO("cells " << both << ", median |linear - gdal| " << median_lin << ", max " << max_lin
                << ", |linear - truth| " << max_lin_truth << ", |nn - gdal| " << max_nn
                << ", |nn - truth| " << max_nn_truth << ", |gdal - truth| " << max_peer_truth);
  CHECK(both > 0.97 * nn.cols * nn.rows);
  // The same interpolant on most cells (identical to rounding). Where they differ (about a
  // quarter of the cells here), GDAL's qhull triangulation, inexact at UTM magnitudes, took the
  // other diagonal of a quadrilateral than CGAL's exact Delaunay predicates: there the two differ
  // by the interpolation error, not more, and ours is the closer to the truth.
  CHECK(median_lin < 1e-12);
  CHECK(max_lin < 0.05);
  CHECK(max_lin_truth <= max_peer_truth);
  // 30 000 points over 300 m x 200 m: ~1.4 m spacing, curvature 40/70^2 nT/m^2, so the linear
  // error bound h^2/8 |f''| is ~0.02 nT; both stay within a few of that of each other and truth.
  CHECK(max_peer_truth < 0.1);
  CHECK(max_nn_truth < 0.1);
  CHECK(max_nn < 0.1);
}
