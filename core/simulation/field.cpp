#include "simulation/field.hpp"

#include <algorithm>
#include <cmath>

#include "common/units.hpp"

namespace auvmag::simulation {
namespace {

// μ0/(4π) in nT·m³/(A·m²).
constexpr double kMu0Over4Pi = 100.0;
constexpr double kCell_m = 25.0;

}  // namespace

Eigen::Vector3d dipoleField_nT(const Eigen::Vector3d& moment_Am2, const Eigen::Vector3d& r_m) {
  const double r2 = r_m.squaredNorm();
  const double r = std::sqrt(r2);
  const Eigen::Vector3d rhat = r_m / r;
  return kMu0Over4Pi * (3.0 * moment_Am2.dot(rhat) * rhat - moment_Am2) / (r2 * r);
}

DipoleSet::DipoleSet(std::vector<Dipole> dipoles, double min_north_m, double max_north_m,
                     double min_east_m, double max_east_m)
    : dipoles_(std::move(dipoles)), min_north_m_(min_north_m), min_east_m_(min_east_m) {
  rows_ = std::max(1, static_cast<int>(std::ceil((max_north_m - min_north_m) / kCell_m)) + 1);
  cols_ = std::max(1, static_cast<int>(std::ceil((max_east_m - min_east_m) / kCell_m)) + 1);
  cells_.resize(static_cast<std::size_t>(rows_) * cols_);
  for (std::size_t d = 0; d < dipoles_.size(); ++d) {
    // On axis the field is 2·μ0/(4π)·m/r³, the largest at any distance r.
    const double reach_m =
        std::cbrt(2.0 * kMu0Over4Pi * dipoles_[d].moment_ned_Am2.norm() / kCutoff_nT);
    cutoff2_m2_.push_back(reach_m * reach_m);
    const Eigen::Vector3d& p = dipoles_[d].position_ned_m;
    const int r0 =
        std::max(0, static_cast<int>(std::floor((p.x() - reach_m - min_north_m_) / kCell_m)));
    const int r1 = std::min(
        rows_ - 1, static_cast<int>(std::floor((p.x() + reach_m - min_north_m_) / kCell_m)));
    const int c0 =
        std::max(0, static_cast<int>(std::floor((p.y() - reach_m - min_east_m_) / kCell_m)));
    const int c1 = std::min(
        cols_ - 1, static_cast<int>(std::floor((p.y() + reach_m - min_east_m_) / kCell_m)));
    for (int row = r0; row <= r1; ++row)
      for (int col = c0; col <= c1; ++col)
        cells_[static_cast<std::size_t>(row) * cols_ + col].push_back(static_cast<int>(d));
  }
}

Eigen::Vector3d DipoleSet::field_nT(const Eigen::Vector3d& position_ned_m) const {
  const int row = std::clamp(
      static_cast<int>(std::floor((position_ned_m.x() - min_north_m_) / kCell_m)), 0, rows_ - 1);
  const int col = std::clamp(
      static_cast<int>(std::floor((position_ned_m.y() - min_east_m_) / kCell_m)), 0, cols_ - 1);
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (int d : cells_[static_cast<std::size_t>(row) * cols_ + col]) {
    const Eigen::Vector3d r = position_ned_m - dipoles_[d].position_ned_m;
    if (r.squaredNorm() < cutoff2_m2_[d]) b += dipoleField_nT(dipoles_[d].moment_ned_Am2, r);
  }
  return b;
}

Eigen::Vector3d geologyField_nT(const std::vector<GeologyWave>& waves,
                                const Eigen::Vector3d& position_ned_m) {
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const GeologyWave& w : waves) {
    const double k = 2 * kPi / w.wavelength_m;
    const double kn = k * std::cos(degToRad(w.azimuth_deg));
    const double ke = k * std::sin(degToRad(w.azimuth_deg));
    const double phase = kn * position_ned_m.x() + ke * position_ned_m.y() + w.phase_rad;
    // B = −∇V for V = (a/k)·e^{k·depth}·cos(phase).
    const double a = w.amplitude_nT * std::exp(k * position_ned_m.z());
    b += a * Eigen::Vector3d(kn / k * std::sin(phase), ke / k * std::sin(phase), -std::cos(phase));
  }
  return b;
}

double diurnal_nT(const DiurnalModel& model, double unix_s, double lon_deg) {
  const double local_solar_h = std::fmod(unix_s / 3600.0 + lon_deg / 15.0, 24.0);
  const double x = 2 * kPi * (local_solar_h - 12.0) / 24.0;
  return -model.amplitude_24h_nT * std::cos(x) - model.amplitude_12h_nT * std::cos(2 * x);
}

double seabedDepth_m(const SeabedModel& model, double north_m, double east_m) {
  const double k = 2 * kPi / model.undulation_wavelength_m;
  return model.base_depth_m + model.slope_north * north_m + model.slope_east * east_m +
         model.undulation_m * std::sin(k * north_m) * std::cos(0.7 * k * east_m);
}

Eigen::Matrix3d bodyToNed(double heading_rad, double pitch_rad, double roll_rad) {
  const double cy = std::cos(heading_rad), sy = std::sin(heading_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  Eigen::Matrix3d rz, ry, rx;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  return rz * ry * rx;
}

}  // namespace auvmag::simulation
