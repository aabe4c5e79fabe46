#pragma once
// The point dipole's total-field kernel, templated so that Ceres' Jets go through the same
// formula as modelledAnomaly_nT (dipole_model.cpp). Not part of the targets interface.

#include <Eigen/Core>
#include <cmath>

namespace auvmag::targets::detail {

/// μ0/4π = 1e-7 T·m/A, so 1e-7 T × 1e9 nT/T = 100 nT per A·m² at 1 m.
constexpr double kMu0Over4Pi_nT = 100.0;

/// g(r) such that the dipole's anomaly is m · g: B · t̂ = 100 (3 (m·r̂)(r̂·t̂) − m·t̂) / |r|³,
/// so g = 100 (3 (r̂·t̂) r̂ − t̂) / |r|³. r = sensor − source and t̂ in NED (m).
template <typename T>
Eigen::Matrix<T, 3, 1> dipoleKernel_nT(const Eigen::Matrix<T, 3, 1>& r_ned,
                                       const Eigen::Vector3d& field_unit_ned) {
  using std::sqrt;
  const T r2 = r_ned.squaredNorm();
  const T inv_r = T(1.0) / sqrt(r2);
  const T inv_r3 = inv_r * inv_r * inv_r;
  const Eigen::Matrix<T, 3, 1> t = field_unit_ned.cast<T>();
  const T rt = r_ned.dot(t) * inv_r;
  return (T(3.0 * kMu0Over4Pi_nT) * rt * inv_r * inv_r3) * r_ned - (T(kMu0Over4Pi_nT) * inv_r3) * t;
}

/// The dipole's anomaly m · g(r) and its gradient with respect to r (nT/m), for the fit's
/// analytic Jacobian: ∇(m·g) = 100 [3 ((t̂·r) m + (m·r) t̂ + (m·t̂) r) / |r|⁵
/// − 15 (m·r)(t̂·r) r / |r|⁷].
inline double dipoleAnomalyWithGradient_nT(const Eigen::Vector3d& moment_ned_Am2,
                                           const Eigen::Vector3d& r_ned,
                                           const Eigen::Vector3d& field_unit_ned,
                                           Eigen::Vector3d& gradient_nT_per_m) {
  const double inv_r2 = 1.0 / r_ned.squaredNorm();
  const double inv_r3 = inv_r2 * std::sqrt(inv_r2);
  const double inv_r5 = inv_r3 * inv_r2;
  const double mr = moment_ned_Am2.dot(r_ned), tr = field_unit_ned.dot(r_ned);
  const double mt = moment_ned_Am2.dot(field_unit_ned);
  gradient_nT_per_m =
      kMu0Over4Pi_nT * (3.0 * inv_r5 * (tr * moment_ned_Am2 + mr * field_unit_ned + mt * r_ned) -
                        15.0 * mr * tr * inv_r5 * inv_r2 * r_ned);
  return kMu0Over4Pi_nT * (3.0 * mr * tr * inv_r5 - mt * inv_r3);
}

}  // namespace auvmag::targets::detail
