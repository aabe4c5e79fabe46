#include "calibration/fom_directions.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "calibration/sphere_fit.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "io/resample.hpp"

namespace auvmag::calibration {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Below this ratio of principal spreads the vectors are a ring, not a sphere.
constexpr double kMinSpreadRatio = 0.2;
// As FitOptions::offset_limit_factor: a larger offset is not a magnetometer's.
constexpr double kOffsetLimitRadii = 3.0;
constexpr double kMaxResidualRadius = 0.2;

std::vector<Eigen::Vector3d> finiteVectors(const io::DiveLog& log) {
  std::vector<Eigen::Vector3d> h;
  if (log.mag_x_nT.empty()) return h;
  h.reserve(log.size());
  for (std::size_t i = 0; i < log.size(); ++i) {
    const Eigen::Vector3d v(log.mag_x_nT[i], log.mag_y_nT[i], log.mag_z_nT[i]);
    if (v.allFinite()) h.push_back(v);
  }
  return h;
}

double spreadRatio(const std::vector<Eigen::Vector3d>& h) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& v : h) mean += v;
  mean /= double(h.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& v : h) cov.noalias() += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  const Eigen::Vector3d l = eig.eigenvalues().cwiseMax(0.0);
  return l[2] > 0.0 ? std::sqrt(l[0] / l[2]) : 0.0;
}

// Kåsa's circle: x² + y² = 2ax + 2by + c, linear in (a, b, c), centred for conditioning.
FieldOffset fitCircleXy(const std::vector<Eigen::Vector3d>& h) {
  Eigen::Vector2d m = Eigen::Vector2d::Zero();
  for (const auto& v : h) m += v.head<2>();
  m /= double(h.size());
  Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  for (const auto& v : h) {
    const Eigen::Vector2d g = v.head<2>() - m;
    const Eigen::Vector3d row(2.0 * g.x(), 2.0 * g.y(), 1.0);
    N.noalias() += row * row.transpose();
    rhs += row * g.squaredNorm();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(N);
  if (!(eig.eigenvalues()[0] > 1e-10 * eig.eigenvalues()[2])) return {};
  const Eigen::Vector3d x = N.ldlt().solve(rhs);
  const Eigen::Vector2d centre = m + x.head<2>();
  const double radius = std::sqrt(std::max(0.0, x[2] + x.head<2>().squaredNorm()));
  // The points must go round the centre, or the centre is a guess along the arc's axis.
  std::array<int, 360> sector{};
  double rss = 0;
  for (const auto& v : h) {
    const Eigen::Vector2d d = v.head<2>() - centre;
    rss += std::pow(d.norm() - radius, 2);
    const double a = radToDeg(std::atan2(d.y(), d.x())) + 180.0;
    ++sector[std::min(359, static_cast<int>(a))];
  }
  const int gap = largestGap_deg(sector);
  const double rms = std::sqrt(rss / double(h.size()));
  if (!(radius > 0.0) || gap >= 180 || rms > kMaxResidualRadius * radius ||
      centre.norm() > kOffsetLimitRadii * radius) {
    return {};
  }
  return {Eigen::Vector3d(centre.x(), centre.y(), 0.0), OffsetMethod::Circle};
}

}  // namespace

const char* offsetMethodName(OffsetMethod method) {
  switch (method) {
    case OffsetMethod::None:
      return "none";
    case OffsetMethod::Circle:
      return "circle";
    case OffsetMethod::Sphere:
      return "sphere";
  }
  return "";
}

FieldOffset estimateFieldOffset(const io::DiveLog& log) {
  const std::vector<Eigen::Vector3d> h = finiteVectors(log);
  if (h.size() < 4) return {};
  if (spreadRatio(h) < kMinSpreadRatio) return fitCircleXy(h);
  try {
    const SphereFit s = fitSphere(h);
    if (s.offset_nT.allFinite() && s.radius_nT > 0.0 &&
        s.residual_rms_nT <= kMaxResidualRadius * s.radius_nT &&
        s.offset_nT.norm() <= kOffsetLimitRadii * s.radius_nT) {
      return {s.offset_nT, OffsetMethod::Sphere};
    }
  } catch (const Error&) {
    // Undetermined centre: judged on the raw vectors.
  }
  return {};
}

double headingStep_deg(double a_deg, double b_deg) {
  const double d = std::fmod(a_deg - b_deg, 360.0);
  if (d > 180.0) return d - 360.0;
  return d <= -180.0 ? d + 360.0 : d;
}

double followWithPlay_deg(double held_deg, double unwrapped_deg) {
  constexpr double half = 0.5 * kHeadingPlay_deg;
  if (std::isnan(held_deg)) return unwrapped_deg;
  return std::clamp(held_deg, unwrapped_deg - half, unwrapped_deg + half);
}

int largestGap_deg(const std::array<int, 360>& count) {
  int gap = 0, run = 0;
  // Twice round, so a gap across 0° is counted whole.
  for (int k = 0; k < 720; ++k) {
    run = count[k % 360] > 0 ? 0 : run + 1;
    gap = std::max(gap, run);
  }
  return std::min(gap, 360);
}

double coverageHeading(const io::DiveLog& log, std::size_t i, const FieldOffset& offset) {
  double h = kNaN;
  if (!log.heading_deg.empty()) {
    h = log.heading_deg[i];
  } else if (!log.mag_x_nT.empty()) {
    h = radToDeg(
        std::atan2(log.mag_y_nT[i] - offset.offset_nT.y(), log.mag_x_nT[i] - offset.offset_nT.x()));
  }
  return std::isfinite(h) ? io::wrap360(h) : kNaN;
}

}  // namespace auvmag::calibration
