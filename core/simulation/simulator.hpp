#pragma once
// A synthetic AUV dive with known truth (docs/spec.md §2 `auvmag simulate`): the log a vehicle
// would record (docs/spec.md §1 channels) and everything that went into it, in memory.
//
// Measurement chain, per sample:
//   B_ned   = B_igrf + B_dipoles + B_geology + d(t)·B̂_igrf        (true field, NED)
//   H_body  = R(heading, pitch, roll)ᵀ · B_ned                      (vehicle frame)
//   H_mes   = S·P·((I + A)·H_body + h_hard) + O + noise + tones     (sensor frame)
// so the equivalent Olsen model is fromAffine(S·P·(I + A), S·P·h_hard + O).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "calibration/olsen9.hpp"
#include "common/progress.hpp"
#include "io/dive_log.hpp"
#include "simulation/config.hpp"
#include "simulation/field.hpp"

namespace auvmag::simulation {

/// A calibration manoeuvre as flown: sample indices first..last inclusive.
struct FomInterval {
  std::string kind;  ///< "figure-8", "spins", "squares"
  FomPattern pattern = FomPattern::FigureEight;
  double start_s = 0, end_s = 0;
  std::size_t first = 0, last = 0;
};

/// A profile as flown: the first and last samples labelled with it.
struct LineTruth {
  std::string name;
  bool tie = false;
  double heading_deg = 0;
  double start_s = 0, end_s = 0;
  double start_lat_deg = 0, start_lon_deg = 0, end_lat_deg = 0, end_lon_deg = 0;
  double start_north_m = 0, start_east_m = 0, end_north_m = 0, end_east_m = 0;
};

struct SimulationTruth {
  /// What a perfect scalar calibration recovers (docs/spec.md §3 parameters).
  calibration::Olsen9 olsen;
  /// Expected STD (nT) of F_cal − F_true caused by the noise and tones alone, averaged over
  /// the attitudes of the dive: a perfect calibration reaches this and no lower.
  double noise_floor_nT = 0;
  std::vector<double> tone_phase_rad;  ///< one per SensorModel::tones entry
  /// Geology field at the manoeuvre's centroid, subtracted everywhere (NED, nT).
  Eigen::Vector3d geology_reference_ned_nT = Eigen::Vector3d::Zero();
  /// Time (Unix s) at which the external variation is zero: the manoeuvre's middle.
  double diurnal_reference_s = 0;
  std::vector<FomInterval> foms;
  std::vector<LineTruth> lines;
  std::vector<Dipole> dipoles;
  // Per sample (nT): f_true = igrf_f + anomaly + diurnal exactly, where
  // anomaly = |B_igrf + B_sources| − |B_igrf| and diurnal = f_true − |B_igrf + B_sources|.
  std::vector<double> f_true_nT, igrf_f_nT, anomaly_nT, diurnal_nT;
  /// Noise-free sensor output S·P·((I + A)·H_body + h_hard) + O, sensor frame.
  std::vector<double> clean_x_nT, clean_y_nT, clean_z_nT;
};

struct SimulatedDive {
  SimulationConfig config;
  std::uint64_t seed = 0;
  io::DiveLog
      log;  ///< docs/spec.md §1 channels; f_ref only with SimulationConfig::scalar_reference
  SimulationTruth truth;
};

/// The Olsen parameters equivalent, for the total field, to the vehicle and sensor of config.
calibration::Olsen9 equivalentOlsen(const SimulationConfig& config);

/// Flies the dive. Same config and seed → identical result. Throws Error for an impossible
/// configuration; reports progress and honours cancellation.
SimulatedDive simulate(const SimulationConfig& config, std::uint64_t seed,
                       const Progress* progress = nullptr);

}  // namespace auvmag::simulation
