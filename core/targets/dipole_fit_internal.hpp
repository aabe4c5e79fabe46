#pragma once
// fitDipole with a choice of Ceres' differentiation, so that bench_dipole_fit can time the
// automatic derivatives the fit uses against numeric ones on the same data. Not part of the
// targets interface.

#include "targets/dipole_fit.hpp"

namespace auvmag::targets::detail {

enum class Differentiation { Automatic, Numeric };

DipoleFit fitDipoleWith(const DipoleSamples& samples, const Eigen::Vector3d& field_unit_ned,
                        double start_east_m, double start_north_m, double max_depth_below_m,
                        Differentiation differentiation);

}  // namespace auvmag::targets::detail
