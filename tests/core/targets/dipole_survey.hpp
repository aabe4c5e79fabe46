#pragma once
// The dipole tests' and benchmark's survey: `lines` parallel east-west lines `spacing_m`
// apart, sampled at 10 Hz at 1.5 m/s (0.15 m), 3 m above a seabed in which a point dipole is
// buried; the anomaly from the closed form (modelledAnomaly_nT) plus seeded noise, white or
// correlated along each line as a low-pass filter leaves it. The samples' times run at 10 Hz
// along each line, the lines kLineGap_s apart.
#include <Eigen/Core>
#include <cmath>
#include <random>
#include <vector>

#include "common/units.hpp"
#include "processing/butterworth.hpp"
#include "targets/dipole_fit.hpp"
#include "targets/target.hpp"

namespace auvmag::testing {

/// The main field's unit vector (NED) for an inclination and declination in degrees.
inline Eigen::Vector3d fieldUnit(double inclination_deg, double declination_deg) {
  const double i = degToRad(inclination_deg), d = degToRad(declination_deg);
  return {std::cos(i) * std::cos(d), std::cos(i) * std::sin(d), std::sin(i)};
}

struct DipoleSurveyPlan {
  int lines = 5;
  double spacing_m = 5;
  double half_length_m = 10;   ///< each line runs from −this to +this east of the source
  double step_m = 0.15;        ///< 10 Hz at 1.5 m/s
  double sensor_depth_m = 27;  ///< 3 m altitude over a 30 m seabed
  /// The source's offset north of the middle line, so that it is not right under one.
  double source_north_m = 1.3;
  double noise_nT = 0;
  /// AR(1) coefficient of the noise from one sample to the next along a line (0 = white); the
  /// noise's standard deviation stays noise_nT.
  double noise_correlation = 0;
  /// > 0: the white noise (noise_nT before the filter) goes through tmi_filt's zero-phase
  /// Butterworth low-pass (order 3) at this cutoff instead, as the processed anomaly's does.
  double lowpass_Hz = 0;
  unsigned seed = 1;
};

/// A source 1 m below a 30 m seabed (4 m below the sensors) at (east0, north0) + offset.
inline targets::DipoleModel buriedDipole(double moment_Am2, double inclination_deg,
                                         double declination_deg,
                                         const Eigen::Vector3d& field_unit_ned) {
  targets::DipoleModel m;
  m.east_m = 500000.4;
  m.north_m = 6200001.3;
  m.depth_m = 31;
  m.moment_ned_Am2 = moment_Am2 * fieldUnit(inclination_deg, declination_deg);
  m.field_unit_ned = field_unit_ned;
  return m;
}

/// One line's low-passed noise (empty without lowpass_Hz): filtered over three times the line
/// and cut from the middle, so that the filter's edges are not in it.
inline std::vector<double> lowPassedNoise(const DipoleSurveyPlan& plan, int per_line,
                                          std::mt19937& rng) {
  if (plan.lowpass_Hz <= 0 || plan.noise_nT <= 0) return {};
  std::normal_distribution<double> noise(0.0, plan.noise_nT);
  std::vector<double> x(static_cast<std::size_t>(3 * per_line));
  for (double& v : x) v = noise(rng);
  const double rate_Hz = 1.5 / plan.step_m;
  processing::filtfilt(processing::butterworthLowPass(3, plan.lowpass_Hz, rate_Hz), x);
  return {x.begin() + per_line, x.begin() + 2 * per_line};
}

/// The time between the end of one line and the start of the next (s): a gap that splits
/// the low-pass' runs, as a turn left out of the log would.
constexpr double kLineGap_s = 30;

inline targets::DipoleSamples dipoleSurvey(const targets::DipoleModel& truth,
                                           const DipoleSurveyPlan& plan) {
  targets::DipoleSamples s;
  std::mt19937 rng(plan.seed);
  std::normal_distribution<double> noise(0.0, plan.noise_nT);
  const double first_north =
      truth.north_m - plan.source_north_m - 0.5 * (plan.lines - 1) * plan.spacing_m;
  const int per_line = static_cast<int>(std::floor(2 * plan.half_length_m / plan.step_m)) + 1;
  const double rho = plan.noise_correlation, innovation = std::sqrt(1 - rho * rho);
  for (int l = 0; l < plan.lines; ++l) {
    const std::vector<double> filtered = lowPassedNoise(plan, per_line, rng);
    double e_nT = plan.noise_nT > 0 ? noise(rng) : 0.0;
    for (int k = 0; k < per_line; ++k) {
      if (k > 0 && plan.noise_nT > 0) e_nT = rho * e_nT + innovation * noise(rng);
      if (!filtered.empty()) e_nT = filtered[static_cast<std::size_t>(k)];
      const double east = truth.east_m - plan.half_length_m + k * plan.step_m;
      const double north = first_north + l * plan.spacing_m;
      s.east_m.push_back(east);
      s.north_m.push_back(north);
      s.depth_m.push_back(plan.sensor_depth_m);
      s.time_s.push_back(l * (per_line * plan.step_m / 1.5 + kLineGap_s) + k * plan.step_m / 1.5);
      s.anomaly_nT.push_back(targets::modelledAnomaly_nT(truth, east, north, plan.sensor_depth_m) +
                             e_nT);
    }
  }
  return s;
}

}  // namespace auvmag::testing
