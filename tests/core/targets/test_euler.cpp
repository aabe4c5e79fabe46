// Euler deconvolution on the closed-form grid of a point dipole 4 m below the grid, with the
// derivatives by central differences of the closed form.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "gridding/grid.hpp"
#include "targets/euler.hpp"
#include "targets/target.hpp"
#include "transforms/transforms.hpp"

using auvmag::gridding::Grid;
using auvmag::targets::DipoleModel;
using auvmag::targets::eulerDeconvolution;
using auvmag::targets::EulerSolution;
using auvmag::targets::modelledAnomaly_nT;

namespace {

struct DipoleGrids {
  Grid t, dx, dy, dz;
};

Eigen::Vector3d unit(double inclination_deg, double declination_deg) {
  const double i = inclination_deg * M_PI / 180, d = declination_deg * M_PI / 180;
  return {std::cos(i) * std::cos(d), std::cos(i) * std::sin(d), std::sin(i)};
}

/// 0.5 m cells over 40 m × 40 m about the source, the grid at depth 0.
DipoleGrids dipoleGrids(const DipoleModel& source, double background_nT = 0) {
  DipoleGrids g;
  g.t.utm_zone = 31;
  g.t.cell_m = 0.5;
  g.t.cols = g.t.rows = 80;
  g.t.west_m = source.east_m - 20.1;
  g.t.north_m = source.north_m + 19.8;
  g.t.values.assign(80 * 80, 0.0);
  g.dx = g.dy = g.dz = g.t;
  constexpr double h = 1e-3;
  const auto f = [&](double e, double n, double d) {
    return modelledAnomaly_nT(source, e, n, d) + background_nT;
  };
  for (int r = 0; r < g.t.rows; ++r) {
    for (int c = 0; c < g.t.cols; ++c) {
      const double e = g.t.centreEast(c), n = g.t.centreNorth(r);
      g.t.at(c, r) = f(e, n, 0);
      g.dx.at(c, r) = (f(e + h, n, 0) - f(e - h, n, 0)) / (2 * h);
      g.dy.at(c, r) = (f(e, n + h, 0) - f(e, n - h, 0)) / (2 * h);
      g.dz.at(c, r) = (f(e, n, h) - f(e, n, -h)) / (2 * h);
    }
  }
  return g;
}

DipoleModel source(double inclination_deg, double declination_deg) {
  DipoleModel m;
  m.east_m = 431000.25;
  m.north_m = 5400000.6;
  m.depth_m = 4;
  m.field_unit_ned = unit(60, 1);
  m.moment_ned_Am2 = 50 * unit(inclination_deg, declination_deg);
  return m;
}

}  // namespace

TEST_CASE("structural index 3 puts a dipole at its depth and position") {
  for (const auto& [inc, dec] : {std::pair{60.0, 1.0}, {90.0, 0.0}, {-20.0, 135.0}}) {
    CAPTURE(inc, dec);
    const DipoleModel m = source(inc, dec);
    const DipoleGrids g = dipoleGrids(m, 25);
    // The pick a little off the source, as the analytic signal's maximum would be.
    const EulerSolution s =
        eulerDeconvolution(g.t, g.dx, g.dy, g.dz, m.east_m + 0.7, m.north_m - 0.4, 6, 3);
    REQUIRE(s.valid);
    CHECK(s.depth_below_grid_m == Approx(4).epsilon(0.05));
    CHECK(std::hypot(s.east_m - m.east_m, s.north_m - m.north_m) < 0.2);
    CHECK(s.background_nT == Approx(25).margin(0.5));
    CHECK(s.sigma_depth_m < 0.1);
  }
}

TEST_CASE("a wrong structural index gives a clearly wrong depth") {
  const DipoleModel m = source(60, 1);
  const DipoleGrids g = dipoleGrids(m);
  // The depth scales roughly as N / 3 for a field homogeneous of degree −3.
  const EulerSolution s1 = eulerDeconvolution(g.t, g.dx, g.dy, g.dz, m.east_m, m.north_m, 6, 1);
  const EulerSolution s2 = eulerDeconvolution(g.t, g.dx, g.dy, g.dz, m.east_m, m.north_m, 6, 2);
  CAPTURE(s1.depth_below_grid_m, s2.depth_below_grid_m);
  REQUIRE(s1.valid);
  REQUIRE(s2.valid);
  CHECK(s1.depth_below_grid_m < 2);
  CHECK(s2.depth_below_grid_m > s1.depth_below_grid_m + 0.5);
  CHECK(s2.depth_below_grid_m < 4 - 0.5);
}

TEST_CASE("horizontal derivatives from the grid's own cells still give the depth within 5 %") {
  const DipoleModel m = source(60, 1);
  DipoleGrids g = dipoleGrids(m);
  // Central differences over 2 cells (1 m), as a coarse gridded derivative would be; the
  // edge cells have none.
  for (int r = 0; r < g.t.rows; ++r) {
    for (int c = 0; c < g.t.cols; ++c) {
      const bool edge = c == 0 || r == 0 || c == g.t.cols - 1 || r == g.t.rows - 1;
      g.dx.at(c, r) = edge ? Grid::kNoData : (g.t.at(c + 1, r) - g.t.at(c - 1, r)) / (2 * 0.5);
      g.dy.at(c, r) = edge ? Grid::kNoData : (g.t.at(c, r - 1) - g.t.at(c, r + 1)) / (2 * 0.5);
    }
  }
  const EulerSolution s = eulerDeconvolution(g.t, g.dx, g.dy, g.dz, m.east_m, m.north_m, 6, 3);
  CAPTURE(s.depth_below_grid_m, s.east_m - m.east_m, s.north_m - m.north_m);
  REQUIRE(s.valid);
  CHECK(s.depth_below_grid_m == Approx(4).epsilon(0.05));
  CHECK(std::hypot(s.east_m - m.east_m, s.north_m - m.north_m) < 0.2);
}

TEST_CASE("with transformGrid's wavenumber derivatives the depth is within 5 % too") {
  using auvmag::transforms::Transform;
  using auvmag::transforms::transformGrid;
  for (const auto& [inc, dec] : {std::pair{60.0, 1.0}, {-20.0, 135.0}}) {
    CAPTURE(inc, dec);
    const DipoleModel m = source(inc, dec);
    const DipoleGrids closed = dipoleGrids(m, 25);
    const Grid dx = transformGrid(closed.t, Transform::Dx);
    const Grid dy = transformGrid(closed.t, Transform::Dy);
    const Grid dz = transformGrid(closed.t, Transform::Dz);
    const EulerSolution s =
        eulerDeconvolution(closed.t, dx, dy, dz, m.east_m + 0.7, m.north_m - 0.4, 6, 3);
    CAPTURE(s.depth_below_grid_m, s.east_m - m.east_m, s.north_m - m.north_m, s.sigma_depth_m);
    REQUIRE(s.valid);
    CHECK(s.depth_below_grid_m == Approx(4).epsilon(0.05));
    CHECK(std::hypot(s.east_m - m.east_m, s.north_m - m.north_m) < 0.2);
  }
}

TEST_CASE("on a noisy grid the depth comes out shallow, by 1 % at 0.5 nT and 8 % at 2 nT") {
  // White noise on the cells of a ~150 nT anomaly, then the wavenumber derivatives, which
  // amplify it: noise in T_x, T_y, T_z biases Euler's depth towards the grid (errors in the
  // variables), beyond what its σ says.
  using auvmag::transforms::Transform;
  using auvmag::transforms::transformGrid;
  const DipoleModel m = source(60, 1);
  for (const auto& [noise_nT, tolerance] : {std::pair{0.5, 0.02}, {2.0, 0.1}}) {
    CAPTURE(noise_nT);
    DipoleGrids g = dipoleGrids(m);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, noise_nT);
    for (double& v : g.t.values) v += noise(rng);
    const Grid dx = transformGrid(g.t, Transform::Dx);
    const Grid dy = transformGrid(g.t, Transform::Dy);
    const Grid dz = transformGrid(g.t, Transform::Dz);
    const EulerSolution s = eulerDeconvolution(g.t, dx, dy, dz, m.east_m, m.north_m, 6, 3);
    CAPTURE(s.depth_below_grid_m, s.sigma_depth_m);
    REQUIRE(s.valid);
    CHECK(s.depth_below_grid_m < 4);
    CHECK(s.depth_below_grid_m == Approx(4).epsilon(tolerance));
    CHECK(std::hypot(s.east_m - m.east_m, s.north_m - m.north_m) < 0.2);
    CHECK(s.sigma_depth_m > 0.005 * noise_nT);
  }
}

TEST_CASE("too few cells, holes, mismatched grids or a source above the grid are not valid") {
  const DipoleModel m = source(60, 1);
  DipoleGrids g = dipoleGrids(m);
  CHECK_FALSE(eulerDeconvolution(g.t, g.dx, g.dy, g.dz, m.east_m, m.north_m, 0.9, 3).valid);
  Grid small = g.dx;
  small.cols = 10;
  small.values.resize(10 * 80);
  CHECK_FALSE(eulerDeconvolution(g.t, small, g.dy, g.dz, m.east_m, m.north_m, 6, 3).valid);
  Grid holes = g.t;
  for (double& v : holes.values) v = Grid::kNoData;
  CHECK_FALSE(eulerDeconvolution(holes, g.dx, g.dy, g.dz, m.east_m, m.north_m, 6, 3).valid);
  // Flip dz: the same equations then put the source 4 m above the grid.
  for (double& v : g.dz.values) v = -v;
  CHECK_FALSE(eulerDeconvolution(g.t, g.dx, g.dy, g.dz, m.east_m, m.north_m, 6, 3).valid);
}
