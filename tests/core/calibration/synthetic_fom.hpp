#pragma once
// Synthetic manoeuvres for the calibration tests and benchmark, generated with the code that
// made them (in the manner of the Ceres examples): a known Earth field seen by a sensor in
// given attitudes, through a known Olsen9 model, with optional Gaussian noise.

#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "calibration/fit.hpp"
#include "calibration/olsen9.hpp"
#include "common/units.hpp"

namespace auvmag::calibration::testing {

/// A plausible vehicle-plus-sensor distortion (S, u, O of the size seen on AUVs).
inline Olsen9 trueParams() {
  Olsen9 p;
  p.S = {1.021, 0.987, 1.008};
  p.u_rad = {degToRad(0.8), -degToRad(0.5), degToRad(0.35)};
  p.O_nT = {-310.0, 145.0, 220.0};
  return p;
}

/// Earth field in NED (nT): 48,000 nT total, inclination 60° (mid-latitudes).
inline Eigen::Vector3d earthFieldNED() {
  const double F = 48000.0, inc = degToRad(60.0), dec = degToRad(2.0);
  return {F * std::cos(inc) * std::cos(dec), F * std::cos(inc) * std::sin(dec), F * std::sin(inc)};
}

/// Sensor-frame field for a vehicle attitude (heading, pitch, roll in radians; sensor axes =
/// body axes x forward, y starboard, z down): H_body = Rᵀ H_ned.
inline Eigen::Vector3d bodyField(const Eigen::Vector3d& h_ned, double heading, double pitch,
                                 double roll) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                             Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();
  return R.transpose() * h_ned;
}

enum class Geometry {
  FullSphere,  ///< uniformly random attitudes
  LevelSpin,   ///< heading all round, pitch and roll ~1° (Gaussian)
  SmallCap,    ///< attitudes within ~5° of level, heading within ±5°
  Figure8,     ///< heading all round with pitch ±20° and roll ±25° swings (an AUV's figure 8)
};

inline FitSamples makeSamples(Geometry g, std::size_t n, const Olsen9& truth, double noise_nT,
                              unsigned seed, const Eigen::Vector3d& h_ned = earthFieldNED()) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  FitSamples s;
  for (std::size_t i = 0; i < n; ++i) {
    double heading = 0, pitch = 0, roll = 0;
    const double t = double(i) / n;
    switch (g) {
      case Geometry::FullSphere:
        heading = 2 * kPi * uni(rng);
        pitch = std::asin(2 * uni(rng) - 1);
        roll = 2 * kPi * uni(rng);
        break;
      case Geometry::LevelSpin:
        heading = 2 * kPi * 4 * t;
        pitch = degToRad(1.0) * gauss(rng);
        roll = degToRad(1.0) * gauss(rng);
        break;
      case Geometry::SmallCap:
        heading = degToRad(5.0) * (2 * uni(rng) - 1);
        pitch = degToRad(5.0) * (2 * uni(rng) - 1);
        roll = degToRad(5.0) * (2 * uni(rng) - 1);
        break;
      case Geometry::Figure8:
        heading = 2 * kPi * 6 * t;
        pitch = degToRad(20.0) * std::sin(2 * kPi * 17 * t);
        roll = degToRad(25.0) * std::sin(2 * kPi * 11 * t + 0.5);
        break;
    }
    const Eigen::Vector3d h = bodyField(h_ned, heading, pitch, roll);
    Eigen::Vector3d m = truth.measure(h);
    s.h_mes_nT.push_back(m);
    s.f_ref_nT.push_back(h_ned.norm() + noise_nT * gauss(rng));
    double hd = std::fmod(radToDeg(heading), 360.0);
    if (hd < 0) hd += 360.0;
    s.heading_deg.push_back(hd);
  }
  return s;
}

}  // namespace auvmag::calibration::testing
