// Euler deconvolution in one window: each finite cell gives one row of
// x0 Tx + y0 Ty + z0 Tz + N B = x Tx + y Ty + z Tz + N T (z = 0 at the grid, down positive),
// solved by least squares about the window's centre so the normal matrix stays well scaled.

#include "targets/euler.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <vector>

namespace auvmag::targets {

namespace {

constexpr int kMinCells = 8;  // four unknowns, twice over

bool sameCells(const gridding::Grid& a, const gridding::Grid& b) {
  return a.cols == b.cols && a.rows == b.rows && a.values.size() == b.values.size();
}

}  // namespace

EulerSolution eulerDeconvolution(const gridding::Grid& grid, const gridding::Grid& dx,
                                 const gridding::Grid& dy, const gridding::Grid& dz, double east_m,
                                 double north_m, double window_m, double structural_index) {
  EulerSolution solution;
  if (!sameCells(grid, dx) || !sameCells(grid, dy) || !sameCells(grid, dz) || grid.cell_m <= 0) {
    return solution;
  }
  const double half = 0.5 * window_m;
  const int c0 =
      std::max(0, static_cast<int>(std::floor((east_m - half - grid.west_m) / grid.cell_m)));
  const int c1 = std::min(grid.cols - 1,
                          static_cast<int>(std::ceil((east_m + half - grid.west_m) / grid.cell_m)));
  const int r0 =
      std::max(0, static_cast<int>(std::floor((grid.north_m - north_m - half) / grid.cell_m)));
  const int r1 = std::min(
      grid.rows - 1, static_cast<int>(std::ceil((grid.north_m - north_m + half) / grid.cell_m)));
  const double n = structural_index;
  std::vector<Eigen::Vector4d> rows;
  std::vector<double> rhs;
  for (int r = r0; r <= r1; ++r) {
    for (int c = c0; c <= c1; ++c) {
      const double x = grid.centreEast(c) - east_m, y = grid.centreNorth(r) - north_m;
      if (std::abs(x) > half || std::abs(y) > half) continue;
      const double t = grid.at(c, r), tx = dx.at(c, r), ty = dy.at(c, r), tz = dz.at(c, r);
      if (!std::isfinite(t) || !std::isfinite(tx) || !std::isfinite(ty) || !std::isfinite(tz)) {
        continue;
      }
      rows.emplace_back(tx, ty, tz, n);
      rhs.push_back(x * tx + y * ty + n * t);
    }
  }
  const int m = static_cast<int>(rows.size());
  if (m < kMinCells) return solution;
  Eigen::MatrixXd a(m, 4);
  Eigen::VectorXd b(m);
  for (int i = 0; i < m; ++i) {
    a.row(i) = rows[static_cast<std::size_t>(i)].transpose();
    b(i) = rhs[static_cast<std::size_t>(i)];
  }
  const Eigen::Matrix4d normal = a.transpose() * a;
  const Eigen::LDLT<Eigen::Matrix4d> ldlt(normal);
  // A singular system (a flat window, or N = 0 with a constant field) has no unique source.
  Eigen::JacobiSVD<Eigen::Matrix4d> svd(normal);
  const double cond = svd.singularValues()(0) / svd.singularValues()(3);
  if (!std::isfinite(cond) || cond > 1e14 || ldlt.info() != Eigen::Success) return solution;
  const Eigen::Vector4d p = ldlt.solve(a.transpose() * b);
  const double residual2 = (a * p - b).squaredNorm();
  const double variance = m > 4 ? residual2 / (m - 4) : 0.0;
  const Eigen::Matrix4d covariance = variance * normal.inverse();
  solution.east_m = east_m + p(0);
  solution.north_m = north_m + p(1);
  solution.depth_below_grid_m = p(2);
  solution.background_nT = p(3);
  solution.sigma_depth_m = std::sqrt(std::max(0.0, covariance(2, 2)));
  solution.valid = std::isfinite(p(2)) && p(2) > 0;
  return solution;
}

}  // namespace auvmag::targets
