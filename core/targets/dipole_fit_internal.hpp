#pragma once
// fitDipole with a choice of derivatives: the closed-form Jacobian fitDipole uses, Ceres'
// automatic derivatives of the same residuals (the tests check the two agree) and central
// numeric differences, so that bench_dipole_fit can time them on the same data. Only the
// closed form puts the model through DipoleSamples::lowpass; the automatic and numeric
// variants fit the unfiltered model (on the fitted samples) whatever it says. Not part of the
// targets interface.

#include "targets/dipole_fit.hpp"

namespace auvmag::targets::detail {

enum class Differentiation { Analytic, Automatic, Numeric };

DipoleFit fitDipoleWith(const DipoleSamples& samples, const Eigen::Vector3d& field_unit_ned,
                        double start_east_m, double start_north_m, double max_depth_below_m,
                        Differentiation differentiation);

}  // namespace auvmag::targets::detail
