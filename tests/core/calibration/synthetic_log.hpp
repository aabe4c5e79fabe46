#pragma once
// A synthetic dive log (io::DiveLog in memory) for the calibration tests: transits and spins
// at a known place and time, the sensor reading the IGRF-14 field through a known Olsen9.

#include <cmath>
#include <limits>
#include <random>

#include "common/time.hpp"
#include "geomag/igrf.hpp"
#include "io/dive_log.hpp"
#include "synthetic_fom.hpp"

namespace auvmag::calibration::testing {

struct LogSegment {
  double duration_s;
  double heading_rate_deg_s;  ///< 0 = straight
  double pitch_amp_deg = 1.0, roll_amp_deg = 1.0;
  double speed_m_s = 1.5;
};

/// 10 Hz log starting 2024-05-01T09:00:00Z at 43.05 N, 5.95 E, 30 m depth.
inline io::DiveLog makeLog(const std::vector<LogSegment>& segments, const Olsen9& truth,
                           double noise_nT = 0.0, unsigned seed = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  io::DiveLog log;
  const double t0 = unixFromCivil(2024, 5, 1) + 9 * 3600.0;
  double t = t0, heading = 90.0, north_m = 0, east_m = 0;
  const double lat0 = 43.05, lon0 = 5.95, R = 6371008.8;
  const auto& igrf = geomag::Igrf::igrf14();
  for (const auto& seg : segments) {
    const std::size_t n = static_cast<std::size_t>(seg.duration_s * 10.0);
    for (std::size_t i = 0; i < n; ++i, t += 0.1) {
      const double pitch = seg.pitch_amp_deg * std::sin(2 * kPi * t / 23.0);
      const double roll = seg.roll_amp_deg * std::sin(2 * kPi * t / 17.0 + 1.0);
      const double lat = lat0 + radToDeg(north_m / R);
      const double lon = lon0 + radToDeg(east_m / (R * std::cos(degToRad(lat0))));
      const double depth = 30.0;
      const geomag::FieldNED b = igrf.field({lat, lon, -depth}, decimalYear(t));
      const Eigen::Vector3d h = bodyField({b.north_nT, b.east_nT, b.down_nT}, degToRad(heading),
                                          degToRad(pitch), degToRad(roll));
      const Eigen::Vector3d m =
          truth.measure(h) + noise_nT * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
      log.time_s.push_back(t);
      log.lat_deg.push_back(lat);
      log.lon_deg.push_back(lon);
      log.depth_m.push_back(depth);
      double hd = std::fmod(heading, 360.0);
      log.heading_deg.push_back(hd < 0 ? hd + 360.0 : hd);
      log.pitch_deg.push_back(pitch);
      log.roll_deg.push_back(roll);
      log.mag_x_nT.push_back(m.x());
      log.mag_y_nT.push_back(m.y());
      log.mag_z_nT.push_back(m.z());
      log.f_ref_nT.push_back(b.total_nT);
      north_m += 0.1 * seg.speed_m_s * std::cos(degToRad(heading));
      east_m += 0.1 * seg.speed_m_s * std::sin(degToRad(heading));
      heading += 0.1 * seg.heading_rate_deg_s;
    }
  }
  return log;
}

}  // namespace auvmag::calibration::testing
