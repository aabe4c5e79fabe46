// The closed-form field of a point dipole (Blakely 1995, eq. 4.13): the one formula the fit,
// the workstation's modelled profiles and the tests share.

#include <Eigen/Core>
#include <cmath>

#include "targets/target.hpp"

namespace auvmag::targets {

double modelledAnomaly_nT(const DipoleModel& model, double east_m, double north_m, double depth_m) {
  // μ0/4π = 1e-7 T·m/A, so 1e-7 T × 1e9 nT/T = 100 nT per A·m²/m³.
  constexpr double kMu0Over4Pi_nT = 100.0;
  const Eigen::Vector3d r(north_m - model.north_m, east_m - model.east_m, depth_m - model.depth_m);
  const double r2 = r.squaredNorm();
  const double inv_r = 1.0 / std::sqrt(r2);
  const double inv_r3 = inv_r * inv_r * inv_r;
  const Eigen::Vector3d r_hat = r * inv_r;
  const Eigen::Vector3d& m = model.moment_ned_Am2;
  const Eigen::Vector3d b_nT = kMu0Over4Pi_nT * (3.0 * m.dot(r_hat) * r_hat - m) * inv_r3;
  return b_nT.dot(model.field_unit_ned) + model.background_nT +
         model.gradient_east_nT_per_m * r.y() + model.gradient_north_nT_per_m * r.x();
}

}  // namespace auvmag::targets
