// The IGRF along a track from knots (geomag/track_field.hpp) against a synthesis at every
// sample: the day-long dive of the issue, an adversarial track, and the stated bound of the
// field's second derivative over the globe.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "common/time.hpp"
#include "geomag/igrf.hpp"
#include "geomag/track_field.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"

using namespace auvmag;
using geomag::GeodeticPoint;

namespace {

struct Track {
  std::vector<double> time_s, lat_deg, lon_deg, depth_m;
  void add(double t, double lat, double lon, double depth) {
    time_s.push_back(t);
    lat_deg.push_back(lat);
    lon_deg.push_back(lon);
    depth_m.push_back(depth);
  }
};

// Largest |knots − every sample| (nT) over the track; every sample must have a value.
double largestError(const Track& track, geomag::TrackFieldStats* stats = nullptr) {
  const geomag::Igrf& igrf = geomag::Igrf::igrf14();
  const std::vector<double> fast = geomag::totalFieldAlongTrack(
      igrf, track.time_s, track.lat_deg, track.lon_deg, track.depth_m, stats);
  std::vector<GeodeticPoint> points;
  std::vector<double> years;
  for (std::size_t i = 0; i < track.time_s.size(); ++i) {
    points.push_back({track.lat_deg[i], track.lon_deg[i], -track.depth_m[i]});
    years.push_back(decimalYear(track.time_s[i]));
  }
  const std::vector<double> exact = igrf.totalField(points, years);
  double worst = 0;
  for (std::size_t i = 0; i < exact.size(); ++i) {
    REQUIRE(std::isfinite(fast[i]));
    worst = std::max(worst, std::abs(fast[i] - exact[i]));
  }
  return worst;
}

}  // namespace

TEST_CASE("IGRF from knots on the day-long dive: within the bound of every sample's synthesis",
          "[geomag][track]") {
  simulation::SimulationConfig config = simulation::preset("nemosens");
  config.survey.lines = 60;
  config.survey.line_length_m = 1700;
  config.survey.tie_lines = 6;
  const simulation::SimulatedDive dive = simulation::simulate(config, 7);
  const io::DiveLog& log = dive.log;
  REQUIRE(log.size() > 700000);
  Track track{log.time_s, log.lat_deg, log.lon_deg, log.depth_m};
  geomag::TrackFieldStats stats;
  const double worst = largestError(track, &stats);
  INFO("largest error " << worst << " nT, " << stats.knots << " knots for " << log.size()
                        << " samples");
  CHECK(worst < geomag::kTrackFieldBound_nT);
  CHECK(worst < 0.01);
  // The point of the knots: far fewer syntheses than samples.
  CHECK(stats.knots * 100 < log.size());
  CHECK(stats.exact_samples == 0);
}

TEST_CASE(
    "IGRF from knots on an adversarial track: fast turns, dives, the antimeridian, a new "
    "year and an epoch",
    "[geomag][track]") {
  Track track;
  // 2024-12-31T23:00Z: the track runs into 2025.0, the IGRF-14 epoch where the secular
  // variation takes over from the 2020–2025 interpolation.
  double t = unixFromCivil(2025, 1, 1) - 3600;
  const double lat0 = -62.0;
  for (int i = 0; i < 40000; ++i, t += 0.5) {
    const double s = i * 0.5;
    // Circles of 240 m radius every 50 s (≈ 30 m/s, far beyond any AUV) wobbling across the
    // antimeridian, diving and climbing 400 m every 100 s.
    const double a = 2 * M_PI * s / 50;
    const double north_m = 240 * std::sin(a) + 0.05 * s, east_m = 240 * std::cos(a);
    const double lon = 180.0 + east_m / (111320 * std::cos(lat0 * M_PI / 180));
    track.add(t, lat0 + north_m / 111132, lon > 180 ? lon - 360 : lon,
              200 + 200 * std::sin(2 * M_PI * s / 100));
  }
  geomag::TrackFieldStats stats;
  const double worst = largestError(track, &stats);
  INFO("largest error " << worst << " nT, " << stats.knots << " knots");
  CHECK(worst < geomag::kTrackFieldBound_nT);
  CHECK(stats.knots > 100);  // the track leaves every knot's reach quickly
}

TEST_CASE("IGRF from knots: samples without a position are NaN, polar samples synthesised",
          "[geomag][track]") {
  Track track;
  const double t0 = unixFromCivil(2024, 6, 1);
  track.add(t0, 43.0, 6.0, 50);
  track.add(t0 + 1, NAN, 6.0, 50);
  track.add(t0 + 2, 43.0, 6.0, NAN);
  track.add(t0 + 3, 89.5, 120.0, 10);
  track.add(t0 + 4, 95.0, 6.0, 10);
  geomag::TrackFieldStats stats;
  const std::vector<double> f = geomag::totalFieldAlongTrack(
      geomag::Igrf::igrf14(), track.time_s, track.lat_deg, track.lon_deg, track.depth_m, &stats);
  CHECK(std::isfinite(f[0]));
  CHECK(std::isnan(f[1]));
  CHECK(std::isnan(f[2]));
  const double year = decimalYear(t0 + 3);
  CHECK(f[3] == geomag::Igrf::igrf14().field({89.5, 120.0, -10}, year).total_nT);
  CHECK(std::isnan(f[4]));
  CHECK(stats.exact_samples == 1);
  CHECK(stats.knots == 1);
}

TEST_CASE("The IGRF's second derivative in space stays below the bound the knots rely on",
          "[geomag][track]") {
  const geomag::Igrf& igrf = geomag::Igrf::igrf14();
  constexpr double kStep_m = 200, kDeg_m = 111320;
  double largest = 0;
  for (double year : {1905.5, 1965.0, 2024.5, 2029.9})
    for (double lat = -80; lat <= 80; lat += 10)
      for (double lon = -180; lon < 180; lon += 30)
        for (double h : {-12000.0, 0.0, 10000.0}) {
          const double m_lon = kDeg_m * std::cos(lat * M_PI / 180);
          // Unit directions north, east, up and the diagonals between them.
          for (const auto& [n, e, u] : {std::tuple{1., 0., 0.},
                                        {0., 1., 0.},
                                        {0., 0., 1.},
                                        {.7071, .7071, 0.},
                                        {.7071, 0., .7071},
                                        {0., .7071, .7071},
                                        {.577, -.577, .577}}) {
            auto f = [&](double k) {
              const GeodeticPoint p{lat + k * kStep_m * n / kDeg_m, lon + k * kStep_m * e / m_lon,
                                    h + k * kStep_m * u};
              return igrf.field(p, year).total_nT;
            };
            const double second = (f(1) - 2 * f(0) + f(-1)) / (kStep_m * kStep_m);
            largest = std::max(largest, std::abs(second));
          }
        }
  INFO("largest second derivative " << largest << " nT/m²");
  CHECK(largest < geomag::kSecondDerivativeBound_nT_per_m2);
  CHECK(largest > 1e-9);  // the difference sees the field's curvature, not rounding
  CHECK(0.5 * geomag::kSecondDerivativeBound_nT_per_m2 * geomag::kKnotRadius_m *
            geomag::kKnotRadius_m <
        geomag::kTrackFieldBound_nT);
}
