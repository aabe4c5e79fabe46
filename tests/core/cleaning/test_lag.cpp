// The lag: applied by hand-worked positions, and estimated on simulated dives with a known
// lag between the magnetometer's stamps and the navigation.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "cleaning/cleaning.hpp"
#include "processing/process.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"

using namespace auvmag;
using namespace auvmag::cleaning;

TEST_CASE("lag: a fixed lag moves each position back along the track by speed × lag") {
  io::DiveLog log;
  // 2 Hz, due east at 0.0001° of longitude a sample (≈ 8.13 m at 43° N).
  for (int i = 0; i < 10; ++i) {
    log.time_s.push_back(1.7e9 + 0.5 * i);
    log.lat_deg.push_back(43.0);
    log.lon_deg.push_back(5.0 + 0.0001 * i);
    log.depth_m.push_back(10.0 + i);
  }
  std::vector<std::uint8_t> flag;
  io::DiveLog lagged = log;
  applyLag(lagged, 0.75, flag);
  // t − 0.75 s is 1.5 samples back: sample 5 is where the vehicle was half-way between 3 and 4.
  CHECK(lagged.lon_deg[5] == Approx(5.00035).epsilon(1e-12));
  CHECK(lagged.depth_m[5] == Approx(13.5));
  CHECK(lagged.lat_deg[5] == Approx(43.0));
  CHECK(lagged.lon_deg[9] == Approx(5.00075).epsilon(1e-12));
  // The first two samples' shifted times are before the navigation starts.
  for (std::size_t i = 0; i < 10; ++i) {
    CHECK(bool(flag[i] & kFlagLagEdge) == (i < 2));
    CHECK(std::isnan(lagged.lon_deg[i]) == (i < 2));
  }
  // A negative lag reads the navigation ahead, the last samples lose their position.
  flag.clear();
  lagged = log;
  applyLag(lagged, -0.5, flag);
  CHECK(lagged.lon_deg[0] == Approx(5.0001).epsilon(1e-12));
  CHECK(flag[9] == kFlagLagEdge);
  CHECK(flag[8] == 0);
}

// Lines 2 m apart at 5 m altitude: adjacent lines fly over the same anomalies, which is what
// the estimate assumes. (On the preset's 20 m lines at 3 m altitude each line sees its own
// objects, and the shapes changing from line to line bias the estimate by about 0.05 s.)
simulation::SimulatedDive lagTestDive(double lag_s, std::uint64_t seed) {
  simulation::SimulationConfig config = simulation::preset("nemosens");
  config.survey.line_spacing_m = 2;
  config.survey.altitude_m = 5;
  config.mag_lag_s = lag_s;
  return simulation::simulate(config, seed);
}

TEST_CASE("lag: 0.4 s imposed on a simulated dive is estimated within 0.05 s") {
  for (const double imposed : {0.4, 0.0}) {
    for (const std::uint64_t seed : {1, 8}) {
      DYNAMIC_SECTION("imposed " << imposed << " s, seed " << seed) {
        const auto dive = lagTestDive(imposed, seed);
        calibration::CalibrationParams params;
        params.params = dive.truth.olsen;
        processing::ProcessOptions options;
        options.cleaning.lag.mode = LagMode::Estimate;
        const auto r = processing::processLog(dive.log, params, options);
        const LagEstimate& e = r.report.cleaning.lag_estimate;
        WARN("imposed " << imposed << " s: estimated " << e.lag_s << " ± " << e.sigma_s
                        << " s from " << e.pairs << " lines");
        CHECK(e.pairs >= 6);
        CHECK(std::abs(e.lag_s - imposed) < 0.05);
        CHECK(e.sigma_s > 0);
        CHECK(e.sigma_s < 0.1);
        // Applied when it is told apart from zero (2σ), as 0.4 s is and 0 is not.
        CHECK(r.report.cleaning.lag_s == (imposed > 0 ? e.lag_s : 0.0));
      }
    }
  }
}

TEST_CASE("lag: the simulator's 0.4 s lag, applied as a fixed lag, gives back the true track") {
  const auto truth = lagTestDive(0.0, 3);
  const auto lagged = lagTestDive(0.4, 3);
  calibration::CalibrationParams params;
  params.params = truth.truth.olsen;
  processing::ProcessOptions options;
  options.cleaning.lag.mode = LagMode::Fixed;
  options.cleaning.lag.lag_s = 0.4;
  const auto r = processing::processLog(lagged.log, params, options);
  const auto& s = r.survey;
  // 0.4 s is 4 samples at 10 Hz: those lose their position, the others get the true one.
  double worst_m = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    REQUIRE(bool(s.flag[i] & kFlagLagEdge) == (i < 4));
    if (i < 4 || i + 4 >= s.size()) continue;
    const double dn = (s.lat_deg[i] - truth.log.lat_deg[i]) * 111195.0;
    const double de = (s.lon_deg[i] - truth.log.lon_deg[i]) * 111195.0 * std::cos(0.75);
    worst_m = std::max(worst_m, std::hypot(dn, de));
  }
  CHECK(worst_m < 0.01);
  CHECK(r.report.cleaning.lag_s == 0.4);
}
