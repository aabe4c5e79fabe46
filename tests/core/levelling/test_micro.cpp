// Micro-levelling on a synthetic grid: a round anomaly, and lines 10 m apart running at 30°
// whose levels differ (an alternating ±1.5 nT and a random ±1 nT per line, constant along
// it): the corrugation is taken out to a stated fraction and the anomaly kept.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>

#include "common/units.hpp"
#include "level_survey.hpp"
#include "levelling/micro.hpp"

using namespace auvmag;

namespace {

struct Synthetic {
  gridding::Grid grid, anomaly;
  double corrugation_rms_nT = 0;
};

Synthetic corrugatedGrid(double azimuth_deg) {
  Synthetic s;
  gridding::Grid& g = s.grid;
  g.utm_zone = 31;
  g.cell_m = 1.0;
  g.cols = 300, g.rows = 260;
  g.west_m = 700000, g.north_m = 4770000;
  g.values.assign(std::size_t(g.cols) * g.rows, 0.0);
  s.anomaly = g;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> level(-1.0, 1.0);
  std::vector<double> line_offset(200);
  for (std::size_t k = 0; k < line_offset.size(); ++k)
    line_offset[k] = (k % 2 ? 1.5 : -1.5) + level(rng);
  const double az = azimuth_deg * kPi / 180;
  double sum2 = 0;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const double e = c - 150.0, n = 130.0 - r;
      const double across_m = e * std::cos(az) - n * std::sin(az);
      const double corrugation = line_offset[std::size_t(std::floor(across_m / 10.0) + 100)];
      const double anomaly = 100 * std::exp(-(e * e + n * n) / (2 * 25.0 * 25.0));
      const std::size_t i = std::size_t(r) * g.cols + c;
      g.values[i] = anomaly + corrugation;
      s.anomaly.values[i] = anomaly;
      sum2 += corrugation * corrugation;
    }
  }
  s.corrugation_rms_nT = std::sqrt(sum2 / double(g.values.size()));
  return s;
}

// RMS of a − b over the cells at least `margin` cells from the grid's edge.
double rmsInside(const gridding::Grid& a, const gridding::Grid& b, int margin) {
  double sum2 = 0, sum = 0;
  std::size_t n = 0;
  for (int r = margin; r < a.rows - margin; ++r)
    for (int c = margin; c < a.cols - margin; ++c) {
      const std::size_t i = std::size_t(r) * a.cols + c;
      const double d = a.values[i] - b.values[i];
      sum += d, sum2 += d * d, ++n;
    }
  const double mean = sum / double(n);
  return std::sqrt(sum2 / double(n) - mean * mean);
}

}  // namespace

TEST_CASE("micro-levelling removes line-to-line corrugation and keeps a round anomaly") {
  const Synthetic s = corrugatedGrid(30);
  levelling::MicroLevelling settings;
  settings.enabled = true;
  settings.cutoff_across_m = 40;  // 4 × the line spacing
  settings.cutoff_along_m = 80;
  const gridding::Grid out = levelling::microLevel(s.grid, 30, settings);
  const double before = rmsInside(s.grid, s.anomaly, 20);
  const double after = rmsInside(out, s.anomaly, 20);
  INFO("corrugation RMS " << s.corrugation_rms_nT << " nT; against the anomaly: before " << before
                          << ", after " << after << " nT");
  CHECK(before == Approx(s.corrugation_rms_nT).epsilon(0.05));
  // The alternating part (a 20 m wavelength across) goes; the random part's wavelengths over
  // 40 m stay: at most 40 % of the corrugation is left (29 %, 0.47 of 1.63 nT RMS).
  CHECK(after < 0.4 * before);
  // The anomaly alone goes through with its peak (100 nT at the centre) within 2 % (98.8 nT:
  // its widest part across the lines reaches into the high-pass).
  const std::size_t centre = std::size_t(130) * s.grid.cols + 150;
  const gridding::Grid kept = levelling::microLevel(s.anomaly, 30, settings);
  INFO("peak kept " << kept.values[centre] << " nT, corrugated " << out.values[centre]);
  CHECK(kept.values[centre] == Approx(100.0).margin(2.0));
  CHECK(rmsInside(kept, s.anomaly, 20) < 0.2);
  // Filtered across the wrong direction, the corrugation stays.
  const gridding::Grid wrong = levelling::microLevel(s.grid, 120, settings);
  CHECK(rmsInside(wrong, s.anomaly, 20) > 0.8 * before);
}

TEST_CASE("the lines' azimuth is the length-weighted axial mean of the profiles") {
  testing::LevelSurveyPlan plan;  // east-west lines, north-south ties
  const auto b = testing::makeLevelSurvey(plan);
  const double az = levelling::lineAzimuthDeg(b.survey, {31, true});
  // UTM grid north differs from true north by the meridian convergence (≈ 2° at 5.95° E).
  CHECK(std::abs(az - 90.0) < 3.0);
}
