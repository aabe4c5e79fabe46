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

}  // namespace auvmag::targets::detail
