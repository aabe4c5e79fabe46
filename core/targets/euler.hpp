#pragma once
// Euler deconvolution (Thompson 1982; Reid et al. 1990) in a window of a grid: Euler's
// homogeneity equation (x − x0) Tx + (y − y0) Ty + (z − z0) Tz = N (B − T), with N the
// structural index (3 for a compact dipole source), solved by least squares for the source
// position (x0, y0, z0) and the background B over the window's cells. A second depth estimate
// beside the dipole fit's, from the grid rather than the samples.

#include "gridding/grid.hpp"

namespace auvmag::targets {

struct EulerSolution {
  double east_m = 0, north_m = 0;
  double depth_below_grid_m = 0;  ///< the source's depth below the grid's level
  double background_nT = 0;
  double sigma_depth_m = 0;  ///< from the least-squares covariance
  bool valid = false;        ///< false: singular system, too few cells, or above the grid
};

/// The solution in the window of window_m × window_m about (east_m, north_m). dx, dy, dz are
/// the grid's derivatives (transforms::Transform::Dx, Dy, Dz; nT/m), same cells as `grid`.
EulerSolution eulerDeconvolution(const gridding::Grid& grid, const gridding::Grid& dx,
                                 const gridding::Grid& dy, const gridding::Grid& dz, double east_m,
                                 double north_m, double window_m, double structural_index = 3);

}  // namespace auvmag::targets
