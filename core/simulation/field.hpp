#pragma once
// The magnetic and bathymetric ingredients of a synthetic dive, as free functions of position
// (local NED metres about the origin) and time. Fields are NED vectors in nT.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "simulation/config.hpp"

namespace auvmag::simulation {

/// Field (nT) of a point dipole of moment m (A·m²) at offset r (m) from it:
/// B = μ0/(4π) · (3 (m·r̂) r̂ − m) / |r|³, with μ0/(4π) = 1e-7 T·m/A = 100 nT·m³/(A·m²).
Eigen::Vector3d dipoleField_nT(const Eigen::Vector3d& moment_Am2, const Eigen::Vector3d& r_m);

/// A buried source as placed in the local frame.
struct Dipole {
  std::string name;  ///< "wreck", "object-1", "cable-17", …
  std::string kind;  ///< "wreck", "object", "cable"
  Eigen::Vector3d position_ned_m = Eigen::Vector3d::Zero();  ///< depth positive down
  Eigen::Vector3d moment_ned_Am2 = Eigen::Vector3d::Zero();
  double lat_deg = 0, lon_deg = 0;
};

/// Sum of many dipole fields, each one ignored beyond the distance where it falls below
/// kCutoff_nT (so a day-long dive over a long cable stays fast); the ignored part is the same
/// in the truth and in the measurement.
class DipoleSet {
 public:
  static constexpr double kCutoff_nT = 1e-3;

  /// The bounding box (north/east metres) holds every point the field will be asked for.
  DipoleSet(std::vector<Dipole> dipoles, double min_north_m, double max_north_m, double min_east_m,
            double max_east_m);

  Eigen::Vector3d field_nT(const Eigen::Vector3d& position_ned_m) const;
  const std::vector<Dipole>& dipoles() const { return dipoles_; }

 private:
  std::vector<Dipole> dipoles_;
  std::vector<double> cutoff2_m2_;
  double min_north_m_, min_east_m_;
  int cols_ = 0, rows_ = 0;
  std::vector<std::vector<int>> cells_;  ///< dipoles that may reach each grid cell
};

/// The geological trend at a point (sum of the harmonic waves).
Eigen::Vector3d geologyField_nT(const std::vector<GeologyWave>& waves,
                                const Eigen::Vector3d& position_ned_m);

/// External (diurnal) variation of the total field at a time and longitude (nT).
double diurnal_nT(const DiurnalModel& model, double unix_s, double lon_deg);

/// Seabed depth below the sea surface (m) at a local position.
double seabedDepth_m(const SeabedModel& model, double north_m, double east_m);

/// Rotation from the vehicle frame (x forward, y starboard, z down) to NED for heading ψ,
/// pitch θ (nose up positive) and roll φ (starboard down positive): Rz(ψ)·Ry(θ)·Rx(φ).
Eigen::Matrix3d bodyToNed(double heading_rad, double pitch_rad, double roll_rad);

}  // namespace auvmag::simulation
