#pragma once
// The crossover benchmark's survey: `lines` parallel east-west survey lines of `length_m`,
// `spacing_m` apart, flown alternately east and west, then `ties` north-south tie lines evenly
// along them, sampled at `rate_Hz` at 1.5 m/s, with a smooth anomaly plus a per-profile level
// offset. Positions are placed in the UTM zone 31 plane and converted to lat/lon, so the same
// tracks can be written in UTM metres for GMT.
#include <GeographicLib/TransverseMercator.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "common/units.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag::bench {

struct BenchSurveyPlan {
  int lines = 100;
  int ties = 20;
  double length_m = 1000;
  double spacing_m = 10;
  double rate_Hz = 10;
  double speed_mps = 1.5;
};

struct BenchSurvey {
  processing::ProcessedSurvey survey;  ///< one field, "anomaly"
  std::vector<double> x_m, y_m;        ///< UTM zone 31 easting, northing per sample
  static constexpr double kCentralMeridian = 3.0;
};

inline BenchSurvey makeBenchSurvey(const BenchSurveyPlan& plan) {
  const auto& tm = GeographicLib::TransverseMercator::UTM();
  double x0 = 0, y0 = 0, g = 0, k = 0;
  tm.Forward(BenchSurvey::kCentralMeridian, 43.05, 5.95, x0, y0, g, k);
  x0 += 500000;  // UTM false easting
  BenchSurvey b;
  processing::ProcessedSurvey& s = b.survey;
  s.field_names = {"anomaly"};
  s.fields.resize(1);
  const double step_m = plan.speed_mps / plan.rate_Hz;
  const double width_m = (plan.lines - 1) * plan.spacing_m;
  double t = 1714554000;
  auto profile = [&](const std::string& name, double e0, double n0, double e1, double n1,
                     double offset_nT) {
    const auto id = static_cast<std::int32_t>(s.line_names.size());
    s.line_names.push_back(name);
    const double length = std::hypot(e1 - e0, n1 - n0);
    const int steps = static_cast<int>(std::floor(length / step_m));
    for (int i = 0; i <= steps; ++i) {
      const double f = i * step_m / length;
      const double e = e0 + f * (e1 - e0), n = n0 + f * (n1 - n0);
      double lat = 0, lon = 0;
      tm.Reverse(BenchSurvey::kCentralMeridian, x0 - 500000 + e, y0 + n, lat, lon, g, k);
      s.time_s.push_back(t);
      s.lat_deg.push_back(lat);
      s.lon_deg.push_back(lon);
      s.depth_m.push_back(60);
      s.line.push_back(id);
      s.fields[0].push_back(40 * std::sin(2 * kPi * e / 700) * std::cos(2 * kPi * n / 450) +
                            0.02 * e + offset_nT);
      b.x_m.push_back(x0 + e);
      b.y_m.push_back(y0 + n);
      t += 1.0 / plan.rate_Hz;
    }
    t += 60;  // the turn
  };
  for (int l = 0; l < plan.lines; ++l) {
    const double n = l * plan.spacing_m;
    const double offset = 0.5 * std::sin(1.7 * l);
    if (l % 2 == 0) {
      profile("L" + std::to_string(l + 1), 0, n, plan.length_m, n, offset);
    } else {
      profile("L" + std::to_string(l + 1), plan.length_m, n, 0, n, offset);
    }
  }
  // Ties between lines' samples and with half a spacing to spare at each end.
  for (int j = 0; j < plan.ties; ++j) {
    const double e = plan.length_m * (j + 0.5) / plan.ties + 0.0123;
    const double lo = -0.5 * plan.spacing_m, hi = width_m + 0.5 * plan.spacing_m;
    const double offset = 0.5 * std::cos(2.3 * j);
    if (j % 2 == 0) {
      profile("T" + std::to_string(j + 1), e, lo, e, hi, offset);
    } else {
      profile("T" + std::to_string(j + 1), e, hi, e, lo, offset);
    }
  }
  return b;
}

}  // namespace auvmag::bench
