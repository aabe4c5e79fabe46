// The closed-form field of a point dipole (Blakely 1995, eq. 4.13): the one formula the fit,
// the workstation's modelled profiles and the tests share.

#include <Eigen/Core>

#include "targets/dipole_field.hpp"
#include "targets/target.hpp"

namespace auvmag::targets {

double modelledAnomaly_nT(const DipoleModel& model, double east_m, double north_m, double depth_m) {
  const Eigen::Vector3d r(north_m - model.north_m, east_m - model.east_m, depth_m - model.depth_m);
  return model.moment_ned_Am2.dot(detail::dipoleKernel_nT(r, model.field_unit_ned)) +
         model.background_nT + model.gradient_east_nT_per_m * r.y() +
         model.gradient_north_nT_per_m * r.x();
}

}  // namespace auvmag::targets
