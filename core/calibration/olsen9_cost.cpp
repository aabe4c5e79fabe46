#include "calibration/olsen9_cost.hpp"

#include <cmath>

namespace auvmag::calibration {

Olsen9Cost::Olsen9Cost(const Eigen::Vector3d* h_mes_nT, const double* f_ref_nT, std::size_t count)
    : h_mes_nT_(h_mes_nT), f_ref_nT_(f_ref_nT), count_(count) {
  set_num_residuals(static_cast<int>(count));
  mutable_parameter_block_sizes()->push_back(9);
}

bool Olsen9Cost::Evaluate(double const* const* parameters, double* residuals,
                          double** jacobians) const {
  const double* p = parameters[0];
  const double S1 = p[0], S2 = p[1], S3 = p[2];
  const double s1 = std::sin(p[3]), c1 = std::cos(p[3]);
  const double s2 = std::sin(p[4]), c2 = std::cos(p[4]);
  const double s3 = std::sin(p[5]), c3 = std::cos(p[5]);
  const double r3sq = 1.0 - s2 * s2 - s3 * s3;
  if (!(S1 > 0.0 && S2 > 0.0 && S3 > 0.0 && r3sq > 0.0)) return false;
  const double r3 = std::sqrt(r3sq);
  // L = S·P, lower triangular.
  const double L00 = S1;
  const double L10 = -S2 * s1, L11 = S2 * c1;
  const double L20 = S3 * s2, L21 = S3 * s3, L22 = S3 * r3;
  // Reciprocals once: divisions dominate the per-sample cost otherwise.
  const double i00 = 1.0 / L00, i11 = 1.0 / L11, i22 = 1.0 / L22, ir3 = 1.0 / r3;
  double* J = (jacobians != nullptr) ? jacobians[0] : nullptr;

  for (std::size_t i = 0; i < count_; ++i) {
    const Eigen::Vector3d& h = h_mes_nT_[i];
    const double y0 = h[0] - p[6], y1 = h[1] - p[7], y2 = h[2] - p[8];
    // x = L⁻¹ y by forward substitution.
    const double x0 = y0 * i00;
    const double x1 = (y1 - L10 * x0) * i11;
    const double x2 = (y2 - L20 * x0 - L21 * x1) * i22;
    const double F = std::sqrt(x0 * x0 + x1 * x1 + x2 * x2);
    residuals[i] = f_ref_nT_[i] - F;
    if (J == nullptr) continue;
    if (!(F > 0.0)) return false;
    // g = L⁻ᵀ x / F (back substitution): dF/dy = gᵀ, and dF/dL = −g xᵀ.
    const double iF = 1.0 / F;
    const double g2 = x2 * iF * i22;
    const double g1 = (x1 * iF - L21 * g2) * i11;
    const double g0 = (x0 * iF - L10 * g1 - L20 * g2) * i00;
    // P·x, row by row (rows of P are the sensor axes).
    const double Px0 = x0;
    const double Px1 = -s1 * x0 + c1 * x1;
    const double Px2 = s2 * x0 + s3 * x1 + r3 * x2;
    double* row = J + 9 * i;
    // r = F_ref − F, so every derivative is −dF.
    row[0] = g0 * Px0;
    row[1] = g1 * Px1;
    row[2] = g2 * Px2;
    row[3] = g1 * S2 * (-c1 * x0 - s1 * x1);
    row[4] = g2 * S3 * (c2 * x0 - s2 * c2 * ir3 * x2);
    row[5] = g2 * S3 * (c3 * x1 - s3 * c3 * ir3 * x2);
    row[6] = g0;
    row[7] = g1;
    row[8] = g2;
  }
  return true;
}

}  // namespace auvmag::calibration
