// The block median against GMT's own `gmt blockmedian -r` (Debian gmt) on the same points and
// cells: median easting, northing and value of each cell, the even counts' mean of the two
// middle values included.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "gridding/block_median.hpp"
#include "test_output.hpp"

using namespace auvmag::gridding;

namespace {

constexpr double kE0 = 712000.0, kN0 = 4770000.0;

/// 30 m x 21 m in 1.5 m cells (20 x 14), the frame gridPoints would choose for these points.
Grid frame() {
  Grid g;
  g.west_m = kE0;
  g.north_m = kN0 + 21.0;
  g.cell_m = 1.5;
  g.cols = 20;
  g.rows = 14;
  return g;
}

std::vector<Sample> gmtBlockMedian(const std::string& dir, const std::vector<double>& e,
                                   const std::vector<double>& n, const std::vector<double>& v) {
  const std::string in = dir + "/points.txt", out = dir + "/median.txt";
  {
    std::ofstream f(in);
    f.precision(17);
    for (std::size_t i = 0; i < e.size(); ++i) f << e[i] << ' ' << n[i] << ' ' << v[i] << '\n';
  }
  char cmd[1024];
  // From the output folder: gmt leaves its gmt.history in the working directory.
  std::snprintf(cmd, sizeof cmd,
                "cd '%s' && gmt blockmedian '%s' -R%.17g/%.17g/%.17g/%.17g -I1.5 -r "
                "--FORMAT_FLOAT_OUT=%%.17g > '%s'",
                dir.c_str(), in.c_str(), kE0, kE0 + 30.0, kN0, kN0 + 21.0, out.c_str());
  REQUIRE(std::system(cmd) == 0);
  std::vector<Sample> medians;
  std::ifstream f(out);
  Sample s;
  while (f >> s.east_m >> s.north_m >> s.value) medians.push_back(s);
  return medians;
}

/// Row by row from the north, west to east, as blockMedian returns them.
void sortByCell(std::vector<Sample>& samples, const Grid& g) {
  const auto cell = [&](const Sample& s) {
    return std::floor((g.north_m - s.north_m) / g.cell_m) * g.cols +
           std::floor((s.east_m - g.west_m) / g.cell_m);
  };
  std::stable_sort(samples.begin(), samples.end(),
                   [&](const Sample& a, const Sample& b) { return cell(a) < cell(b); });
}

}  // namespace

TEST_CASE("block median: the same medians as gmt blockmedian, to 1e-9") {
  const std::string dir = auvmag::testing::freshOutputDir("gridding/block_median_gmt").string();
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> x(0.0, 30.0), y(0.0, 21.0);
  std::normal_distribution<double> z(40.0, 10.0);
  std::vector<double> e, n, v;
  for (int i = 0; i < 2000; ++i) {
    e.push_back(kE0 + x(gen));
    n.push_back(kN0 + y(gen));
    v.push_back(z(gen));
  }
  // Two samples beyond the frame: skipped by both.
  for (double d : {0.2, 0.9}) {
    e.push_back(kE0 + 45.0 + d);
    n.push_back(kN0 + 3.0);
    v.push_back(d);
  }
  const Grid g = frame();
  const std::vector<Sample> ours = blockMedian(e, n, v, g);
  std::vector<Sample> gmt = gmtBlockMedian(dir, e, n, v);
  sortByCell(gmt, g);
  REQUIRE(gmt.size() > 250);  // nearly every one of the 280 cells holds a sample
  REQUIRE(ours.size() == gmt.size());
  double worst = 0;
  for (std::size_t k = 0; k < ours.size(); ++k) {
    worst = std::max({worst, std::abs(ours[k].east_m - gmt[k].east_m),
                      std::abs(ours[k].north_m - gmt[k].north_m),
                      std::abs(ours[k].value - gmt[k].value)});
  }
  CHECK(worst < 1e-9);
}

TEST_CASE("block median: odd counts take the middle, even ones the mean of the middle two") {
  const Grid g = frame();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // Cell (0, 0): three samples; cell (1, 0): four; cell (2, 0): one beside a NaN one.
  const std::vector<double> e = {kE0 + 0.1, kE0 + 0.5, kE0 + 1.4, kE0 + 1.6, kE0 + 1.7,
                                 kE0 + 2.0, kE0 + 2.9, kE0 + 3.2, kE0 + 3.3};
  const std::vector<double> n(e.size(), kN0 + 20.5);
  const std::vector<double> v = {5, 1, 3, 10, 40, 20, 30, 7, nan};
  const std::vector<Sample> m = blockMedian(e, n, v, g);
  REQUIRE(m.size() == 3);
  CHECK(m[0].east_m == kE0 + 0.5);
  CHECK(m[0].value == 3.0);
  CHECK(m[1].east_m == Approx(kE0 + 0.5 * (1.7 + 2.0)).epsilon(1e-15));
  CHECK(m[1].value == 25.0);
  CHECK(m[2].east_m == kE0 + 3.2);
  CHECK(m[2].value == 7.0);
  CHECK(m[2].north_m == kN0 + 20.5);
}
