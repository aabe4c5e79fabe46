#pragma once
// The dipole tests' and benchmark's survey: `lines` parallel east-west lines `spacing_m`
// apart, sampled at 10 Hz at 1.5 m/s (0.15 m), 3 m above a seabed in which a point dipole is
// buried; the anomaly from the closed form (modelledAnomaly_nT) plus seeded white noise.
#include <Eigen/Core>
#include <cmath>
#include <random>

#include "common/units.hpp"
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

inline targets::DipoleSamples dipoleSurvey(const targets::DipoleModel& truth,
                                           const DipoleSurveyPlan& plan) {
  targets::DipoleSamples s;
  std::mt19937 rng(plan.seed);
  std::normal_distribution<double> noise(0.0, plan.noise_nT);
  const double first_north =
      truth.north_m - plan.source_north_m - 0.5 * (plan.lines - 1) * plan.spacing_m;
  const int per_line = static_cast<int>(std::floor(2 * plan.half_length_m / plan.step_m)) + 1;
  for (int l = 0; l < plan.lines; ++l) {
    for (int k = 0; k < per_line; ++k) {
      const double east = truth.east_m - plan.half_length_m + k * plan.step_m;
      const double north = first_north + l * plan.spacing_m;
      s.east_m.push_back(east);
      s.north_m.push_back(north);
      s.depth_m.push_back(plan.sensor_depth_m);
      s.anomaly_nT.push_back(targets::modelledAnomaly_nT(truth, east, north, plan.sensor_depth_m) +
                             (plan.noise_nT > 0 ? noise(rng) : 0.0));
    }
  }
  return s;
}

}  // namespace auvmag::testing
