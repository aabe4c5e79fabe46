#include "calibration/olsen9.hpp"

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>

#include "common/error.hpp"

namespace auvmag::calibration {

Eigen::Matrix<double, 9, 1> Olsen9::vector() const {
  Eigen::Matrix<double, 9, 1> v;
  v << S, u_rad, O_nT;
  return v;
}

Olsen9 Olsen9::fromVector(const Eigen::Matrix<double, 9, 1>& v) {
  Olsen9 p;
  p.S = v.segment<3>(0);
  p.u_rad = v.segment<3>(3);
  p.O_nT = v.segment<3>(6);
  return p;
}

Eigen::Matrix3d Olsen9::P() const {
  const double s1 = std::sin(u_rad[0]), c1 = std::cos(u_rad[0]);
  const double s2 = std::sin(u_rad[1]), s3 = std::sin(u_rad[2]);
  Eigen::Matrix3d p;
  p << 1.0, 0.0, 0.0,  //
      -s1, c1, 0.0,    //
      s2, s3, std::sqrt(1.0 - s2 * s2 - s3 * s3);
  return p;
}

Eigen::Matrix3d Olsen9::SP() const { return S.asDiagonal() * P(); }

Eigen::Vector3d Olsen9::calibrate(const Eigen::Vector3d& h_mes_nT) const {
  // S·P is lower triangular: forward substitution, no inverse formed.
  return SP().triangularView<Eigen::Lower>().solve(h_mes_nT - O_nT);
}

double Olsen9::calibratedTotal(const Eigen::Vector3d& h_mes_nT) const {
  return calibrate(h_mes_nT).norm();
}

std::vector<double> Olsen9::calibratedTotals(const std::vector<Eigen::Vector3d>& h_mes_nT) const {
  const Eigen::Matrix3d sp = SP();
  std::vector<double> out(h_mes_nT.size());
  for (std::size_t i = 0; i < h_mes_nT.size(); ++i)
    out[i] = sp.triangularView<Eigen::Lower>().solve(h_mes_nT[i] - O_nT).norm();
  return out;
}

Eigen::Vector3d Olsen9::measure(const Eigen::Vector3d& h_nT) const { return SP() * h_nT + O_nT; }

Olsen9 Olsen9::fromAffine(const Eigen::Matrix3d& M, const Eigen::Vector3d& o_nT) {
  if (!(M.determinant() > 0.0)) {
    throw Error("the sensor matrix has a non-positive determinant (mirrored or degenerate axes)");
  }
  // M^T = Q R  =>  M = R^T Q^T, and R^T is lower triangular.
  const Eigen::HouseholderQR<Eigen::Matrix3d> qr(M.transpose());
  Eigen::Matrix3d L = qr.matrixQR().triangularView<Eigen::Upper>().toDenseMatrix().transpose();
  // Make L's diagonal positive (flip the matching columns of Q, which stays orthogonal).
  for (int i = 0; i < 3; ++i) {
    if (L(i, i) < 0.0) L.col(i) = -L.col(i);
  }
  Olsen9 p;
  for (int i = 0; i < 3; ++i) p.S[i] = L.row(i).norm();
  const Eigen::Matrix3d P = p.S.cwiseInverse().asDiagonal() * L;
  p.u_rad[0] = std::asin(-P(1, 0));
  p.u_rad[1] = std::asin(P(2, 0));
  p.u_rad[2] = std::asin(P(2, 1));
  p.O_nT = o_nT;
  return p;
}

}  // namespace auvmag::calibration
