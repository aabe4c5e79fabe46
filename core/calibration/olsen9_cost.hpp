#pragma once
// The residuals of the scalar calibration (docs/spec.md §3) as a Ceres cost function with analytic
// derivatives: r_i = F_ref,i − |P⁻¹ S⁻¹ (H_mes,i − O)| over a run of samples, one parameter
// block of 9 in Olsen9's order (S1 S2 S3 u1 u2 u3 O1 O2 O3; u in radians, O in nT). One cost
// function covers many samples so that Ceres sees a few large residual blocks instead of tens of
// thousands of tiny ones (per-sample blocks only where a robust loss needs them).

#include <ceres/cost_function.h>

#include <Eigen/Core>
#include <cstddef>

namespace auvmag::calibration {

class Olsen9Cost final : public ceres::CostFunction {
 public:
  /// Views `count` samples starting at h_mes_nT / f_ref_nT; both arrays must outlive the cost.
  Olsen9Cost(const Eigen::Vector3d* h_mes_nT, const double* f_ref_nT, std::size_t count);

  /// Returns false (Ceres then shortens the step) where the model is undefined: a sensitivity
  /// that is not positive or sin²u2 + sin²u3 ≥ 1.
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override;

 private:
  const Eigen::Vector3d* h_mes_nT_;
  const double* f_ref_nT_;
  std::size_t count_;
};

}  // namespace auvmag::calibration
