#pragma once
// A processed survey in memory for the levelling tests and benchmark: `lines` east-west lines
// flown alternately east and west, then `ties` north-south tie lines across them, with a
// smooth anomaly, IGRF, and per profile a known offset and drift (nT, nT/s from the profile's
// first sample) added to tmi_filt, plus a little white noise.
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "common/units.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag::testing {

struct LevelSurveyPlan {
  int lines = 20, ties = 4;
  double length_m = 400, spacing_m = 20;
  double rate_Hz = 2, speed_mps = 1.5;
  double offset_sd_nT = 3, drift_sd_nT_per_s = 0;
  double noise_nT = 0.02;
  /// Speed varies by ± this fraction along each profile (a 150 s cycle); at constant speed,
  /// drifts along straight profiles cannot be told from a tilt of the whole survey.
  double speed_wobble = 0;
  int steady_profile = -1;  ///< the index of a profile given no drift (a reference line)
  unsigned seed = 7;
};

struct LevelSurvey {
  processing::ProcessedSurvey survey;
  std::vector<double> truth_nT;                   ///< the anomaly without offsets, drifts, noise
  std::vector<double> offset_nT, drift_nT_per_s;  ///< per profile, as added
};

inline LevelSurvey makeLevelSurvey(const LevelSurveyPlan& plan) {
  LevelSurvey b;
  processing::ProcessedSurvey& s = b.survey;
  s.field_names = {"tmi_raw", "tmi_cal", "tmi_filt", "igrf_f", "anomaly"};
  s.fields.resize(5);
  std::mt19937 rng(plan.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double lat0 = 43.05, lon0 = 5.95, m_per_deg = 111320.0;
  const double step_m = plan.speed_mps / plan.rate_Hz;
  double t = 1714554000;
  auto profile = [&](const std::string& name, double e0, double n0, double e1, double n1) {
    const auto id = static_cast<std::int32_t>(s.line_names.size());
    s.line_names.push_back(name);
    b.offset_nT.push_back(plan.offset_sd_nT * gauss(rng));
    const double drift = plan.drift_sd_nT_per_s * gauss(rng);
    b.drift_nT_per_s.push_back(id == plan.steady_profile ? 0.0 : drift);
    const double t0 = t, length = std::hypot(e1 - e0, n1 - n0);
    const double cycle = 150 * plan.rate_Hz;
    for (int i = 0;; ++i) {
      const double along_m =
          step_m * (i + plan.speed_wobble * cycle / (2 * kPi) * std::sin(2 * kPi * i / cycle));
      if (along_m > length) break;
      const double f = along_m / length;
      const double e = e0 + f * (e1 - e0), n = n0 + f * (n1 - n0);
      const double truth = 40 * std::sin(2 * kPi * e / 700) * std::cos(2 * kPi * n / 450);
      const double igrf = 46000 + 0.01 * n;
      const double filt = igrf + truth + b.offset_nT.back() + b.drift_nT_per_s.back() * (t - t0) +
                          plan.noise_nT * gauss(rng);
      s.time_s.push_back(t);
      s.lat_deg.push_back(lat0 + n / m_per_deg);
      s.lon_deg.push_back(lon0 + e / (m_per_deg * std::cos(lat0 * kPi / 180)));
      s.depth_m.push_back(60);
      s.line.push_back(id);
      for (int k = 0; k < 3; ++k) s.fields[std::size_t(k)].push_back(filt);
      s.fields[3].push_back(igrf);
      s.fields[4].push_back(truth);
      b.truth_nT.push_back(truth);
      t += 1.0 / plan.rate_Hz;
    }
    t += 60;  // the turn
  };
  const double width_m = (plan.lines - 1) * plan.spacing_m;
  for (int l = 0; l < plan.lines; ++l) {
    const double n = l * plan.spacing_m;
    const bool east = l % 2 == 0;
    profile("L" + std::to_string(l + 1), east ? 0 : plan.length_m, n, east ? plan.length_m : 0, n);
  }
  for (int j = 0; j < plan.ties; ++j) {
    const double e = plan.length_m * (j + 0.5) / plan.ties + 0.0123;
    const double lo = -0.5 * plan.spacing_m, hi = width_m + 0.5 * plan.spacing_m;
    profile("T" + std::to_string(j + 1), e, j % 2 ? hi : lo, e, j % 2 ? lo : hi);
  }
  return b;
}

}  // namespace auvmag::testing
