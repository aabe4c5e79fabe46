#pragma once
// The 9-parameter scalar calibration model of docs/spec.md §3 (Olsen et al. 2003, Ørsted):
//   H_mes = S · P · H + O
// H: the field in an orthogonal sensor-aligned frame (nT); S = diag(S1, S2, S3) sensitivities
// (dimensionless); P the non-orthogonality matrix whose rows are the unit vectors of the three
// sensor axes, with angles u1, u2, u3; O offsets (nT). The offsets and S·P also absorb the
// vehicle's permanent (hard-iron) and induced (soft-iron) fields: any affine distortion
// H_mes = M · H + o with det M > 0 is, for the total field, the same as an Olsen model (see
// fromAffine), because a rotation of H leaves |H| unchanged.

#include <Eigen/Core>
#include <array>
#include <vector>

namespace auvmag::calibration {

struct Olsen9 {
  Eigen::Vector3d S{1.0, 1.0, 1.0};      ///< sensitivities
  Eigen::Vector3d u_rad{0.0, 0.0, 0.0};  ///< non-orthogonality angles u1, u2, u3 (radians)
  Eigen::Vector3d O_nT{0.0, 0.0, 0.0};   ///< offsets

  /// Parameter order used everywhere a vector of 9 is needed: S1 S2 S3 u1 u2 u3 O1 O2 O3.
  static constexpr int kSize = 9;
  static constexpr std::array<const char*, 9> kNames = {"S1", "S2", "S3", "u1", "u2",
                                                        "u3", "O1", "O2", "O3"};
  Eigen::Matrix<double, 9, 1> vector() const;
  static Olsen9 fromVector(const Eigen::Matrix<double, 9, 1>& v);

  /// The non-orthogonality matrix P (lower triangular, unit rows).
  Eigen::Matrix3d P() const;
  /// S · P, the linear part of the sensor model.
  Eigen::Matrix3d SP() const;
  /// H_cal = P⁻¹ S⁻¹ (H_mes − O), in nT.
  Eigen::Vector3d calibrate(const Eigen::Vector3d& h_mes_nT) const;
  /// |H_cal| in nT.
  double calibratedTotal(const Eigen::Vector3d& h_mes_nT) const;
  /// calibratedTotal of each vector, to the last bit, with S · P formed once.
  std::vector<double> calibratedTotals(const std::vector<Eigen::Vector3d>& h_mes_nT) const;
  /// S · P · H + O: what the sensor reads for the true field H.
  Eigen::Vector3d measure(const Eigen::Vector3d& h_nT) const;

  /// The Olsen model equivalent, for total-field purposes, to H_mes = M · H + o: M = L · Q with
  /// L lower triangular (positive diagonal) and Q orthogonal; S and P are read off L's rows.
  /// Requires det M > 0 (a sensor triad that is not mirrored).
  static Olsen9 fromAffine(const Eigen::Matrix3d& M, const Eigen::Vector3d& o_nT);
};

}  // namespace auvmag::calibration
