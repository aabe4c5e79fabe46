#include "calibration/sphere_fit.hpp"

#include <Eigen/Dense>
#include <cmath>

#include "common/error.hpp"

namespace auvmag::calibration {
namespace {

// Rows [2hᵀ, 1] against |h|² − target, centred on the mean vector and scaled for conditioning;
// returns (o, d) with |h|² − target = 2hᵀo + d. Throws where the centre is undetermined.
Eigen::Vector4d linearCentre(const std::vector<Eigen::Vector3d>& h_nT,
                             const std::vector<double>* f_ref_nT) {
  const std::size_t n = h_nT.size();
  if (n < 4) throw Error("a sphere fit needs at least 4 vectors, got " + std::to_string(n));
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& h : h_nT) m += h;
  m /= double(n);
  double k = 0;
  for (const auto& h : h_nT) k += (h - m).squaredNorm();
  k = std::sqrt(k / double(n));
  if (!(k > 0.0) || !std::isfinite(k)) throw Error("a sphere fit needs vectors that differ");
  Eigen::Matrix4d N = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d g = (h_nT[i] - m) / k;
    Eigen::Vector4d row;
    row << 2.0 * g, 1.0;
    // In scaled coordinates the target radius is F/k; the centre o' = (o − m)/k.
    const double target = f_ref_nT == nullptr ? 0.0 : (*f_ref_nT)[i] * (*f_ref_nT)[i] / (k * k);
    N.noalias() += row * row.transpose();
    rhs += row * (g.squaredNorm() - target);
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(N);
  if (eig.info() != Eigen::Success || !(eig.eigenvalues()[0] > 1e-10 * eig.eigenvalues()[3])) {
    throw Error(
        "the field directions do not determine the offset (they lie on a plane or a line: "
        "turn the sensor about more than one axis)");
  }
  const Eigen::Vector4d x = N.ldlt().solve(rhs);
  Eigen::Vector4d out;
  out << m + k * x.head<3>(), x[3] * k * k;
  return out;
}

}  // namespace

SphereFit fitSphere(const std::vector<Eigen::Vector3d>& h_nT) {
  const Eigen::Vector4d x = linearCentre(h_nT, nullptr);
  SphereFit fit;
  fit.offset_nT = x.head<3>();
  // In centred coordinates |h' − o'|² = r'², d' = r'² − |o'|²; undo the centring directly.
  double sum = 0, sum2 = 0;
  for (const auto& h : h_nT) {
    const double r = (h - fit.offset_nT).norm();
    sum += r;
    sum2 += r * r;
  }
  const double n = double(h_nT.size());
  fit.radius_nT = sum / n;
  const double rss = std::max(0.0, sum2 - n * fit.radius_nT * fit.radius_nT);
  fit.residual_rms_nT = std::sqrt(rss / std::max(1.0, n - 4.0));
  return fit;
}

SphereFit fitOffsetOnly(const std::vector<Eigen::Vector3d>& h_nT,
                        const std::vector<double>& f_ref_nT) {
  if (f_ref_nT.size() != h_nT.size()) {
    throw Error("offset-only fit: the reference and the vectors have different lengths");
  }
  Eigen::Vector3d o = linearCentre(h_nT, &f_ref_nT).head<3>();
  const std::size_t n = h_nT.size();
  // Gauss–Newton on r_i = F_i − |h_i − o|, ∂r_i/∂o = (h_i − o)/|h_i − o|. The linear start is
  // within noise of the minimum for a sphere-like sensor, so a few steps converge.
  double rss = 0;
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
    Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
    rss = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d d = h_nT[i] - o;
      const double norm = d.norm();
      if (!(norm > 0.0)) continue;
      const Eigen::Vector3d J = d / norm;
      const double r = f_ref_nT[i] - norm;
      JtJ.noalias() += J * J.transpose();
      Jtr += J * r;
      rss += r * r;
    }
    // r − J·δ minimised: δ = −(JᵀJ)⁻¹Jᵀr.
    const Eigen::Vector3d step = -JtJ.ldlt().solve(Jtr);
    if (!step.allFinite()) break;
    o += step;
    if (step.norm() < 1e-9 * (1.0 + o.norm())) break;
  }
  SphereFit fit;
  fit.offset_nT = o;
  double f2 = 0;
  rss = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = f_ref_nT[i] - (h_nT[i] - o).norm();
    rss += r * r;
    f2 += f_ref_nT[i] * f_ref_nT[i];
  }
  fit.radius_nT = std::sqrt(f2 / double(n));
  fit.residual_rms_nT = std::sqrt(rss / std::max(1.0, double(n) - 3.0));
  return fit;
}

}  // namespace auvmag::calibration
