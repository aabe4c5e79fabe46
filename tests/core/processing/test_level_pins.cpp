// Two steps of processLog pinned by hand-worked values on a synthetic dive, so that a one-line
// change in either breaks a test (issue 14): the per-profile median (not a mean, which an
// asymmetric anomaly pulls away from the background) and the sign of the base-station
// correction (the external variation is subtracted, not added).
//
// The dive: two straight 300 m profiles at 1.5 m/s, 10 Hz, east then west, joined by a turn
// off profile; an identity calibration, so tmi_cal = |H| = what the test puts in mag_x. The
// field is IGRF + a Gaussian bump of 100 nT (σ = 15 m, well below the 0.3 Hz cutoff at this
// speed) at 75 % of the first profile, + an optional external variation.
#include <catch2/catch.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include "common/time.hpp"
#include "processing/process.hpp"

using namespace auvmag;
using namespace auvmag::processing;

namespace {

constexpr double kSpeed_mps = 1.5, kRate_Hz = 10.0, kLength_m = 300.0;
constexpr double kBump_nT = 100.0, kBumpSigma_m = 15.0, kBumpAt_m = 0.75 * kLength_m;
constexpr double kLat0_deg = 43.05, kLon0_deg = 5.95;
constexpr double kMetresPerDegLat = 111132.0;

double externalVariation_nT(double t_rel_s) { return 20.0 * std::sin(2 * M_PI * t_rel_s / 1200.0); }

struct SyntheticDive {
  io::DiveLog log;
  std::vector<double> bump_nT;  ///< the anomaly at each sample (0 off profile 1)
  double t0_s = 0;
};

SyntheticDive makeDive(bool with_variation) {
  SyntheticDive d;
  d.t0_s = unixFromCivil(2024, 5, 1) + 9 * 3600.0;
  const double m_per_deg_lon = kMetresPerDegLat * std::cos(kLat0_deg * M_PI / 180.0);
  const auto n_line = static_cast<std::size_t>(kLength_m / kSpeed_mps * kRate_Hz);
  const std::size_t n_turn = 300;
  io::DiveLog& log = d.log;
  log.line_names = {"L1", "L2"};
  auto add = [&](double east_m, double north_m, std::int32_t line) {
    const double t = d.t0_s + static_cast<double>(log.time_s.size()) / kRate_Hz;
    log.time_s.push_back(t);
    log.lat_deg.push_back(kLat0_deg + north_m / kMetresPerDegLat);
    log.lon_deg.push_back(kLon0_deg + east_m / m_per_deg_lon);
    log.depth_m.push_back(30.0);
    log.line.push_back(line);
    const double x = east_m - kBumpAt_m;
    d.bump_nT.push_back(
        line == 0 ? kBump_nT * std::exp(-0.5 * x * x / (kBumpSigma_m * kBumpSigma_m)) : 0.0);
  };
  for (std::size_t i = 0; i < n_line; ++i)
    add(kSpeed_mps * static_cast<double>(i) / kRate_Hz, 0, 0);
  for (std::size_t i = 0; i < n_turn; ++i) {
    const double a = M_PI * static_cast<double>(i) / n_turn;
    add(kLength_m + 5 * std::sin(a), 5 - 5 * std::cos(a), -1);
  }
  for (std::size_t i = 0; i < n_line; ++i)
    add(kLength_m - kSpeed_mps * static_cast<double>(i) / kRate_Hz, 10, 1);

  const std::vector<double> igrf = igrfTotal(log);
  const std::size_t n = log.time_s.size();
  log.mag_x_nT.resize(n);
  log.mag_y_nT.assign(n, 0.0);
  log.mag_z_nT.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    log.mag_x_nT[i] = igrf[i] + d.bump_nT[i] +
                      (with_variation ? externalVariation_nT(log.time_s[i] - d.t0_s) : 0.0);
  }
  return d;
}

/// The base station recorded the same variation every 10 s over the dive, about 47000 nT.
BaseStationSeries baseStation(const SyntheticDive& d) {
  std::ostringstream text;
  text << " Format                 IAGA-2002                                    |\n"
          " IAGA CODE              TST                                          |\n"
          " Reported               XYZF                                         |\n"
          "DATE       TIME         DOY     TSTX      TSTY      TSTZ      TSTF   |\n";
  text.setf(std::ios::fixed);
  text.precision(3);
  for (double t = -60; t <= d.log.time_s.back() - d.t0_s + 60; t += 10) {
    const auto s = static_cast<int>(t + 9 * 3600);
    char when[64];
    std::snprintf(when, sizeof when, "2024-05-01 %02d:%02d:%02d.000 122", s / 3600, s / 60 % 60,
                  s % 60);
    text << when << "  88888.00  88888.00  88888.00  " << 47000.0 + externalVariation_nT(t) << "\n";
  }
  return parseIaga2002(text.str(), "variation.iaga");
}

calibration::CalibrationParams identity() {
  calibration::CalibrationParams p;
  p.reference = "IGRF-14";
  return p;
}

}  // namespace

TEST_CASE("process: an asymmetric anomaly keeps the background at 0 (median, not mean)") {
  const SyntheticDive d = makeDive(false);
  const ProcessResult r = processLog(d.log, identity());
  const auto& anomaly = r.survey.field("anomaly");
  // More than half of profile 1 lies beyond 4σ of the bump, so its median is the background.
  std::size_t far = 0, checked = 0;
  double peak = 0, mean_bump = 0;
  std::size_t on_first = 0;
  for (std::size_t i = 0; i < d.log.size(); ++i) {
    if (d.log.line[i] != 0) continue;
    ++on_first;
    mean_bump += d.bump_nT[i];
    peak = std::max(peak, anomaly[i]);
    // The filter's edge transient stays within the first and last 3 s of the profile.
    const double east_m =
        (d.log.lon_deg[i] - kLon0_deg) * kMetresPerDegLat * std::cos(kLat0_deg * M_PI / 180.0);
    if (std::abs(east_m - kBumpAt_m) > 4 * kBumpSigma_m && east_m > 5 && east_m < kLength_m - 5) {
      ++far;
      REQUIRE(anomaly[i] == Approx(0.0).margin(0.05));
      ++checked;
    }
  }
  mean_bump /= static_cast<double>(on_first);
  CHECK(far > on_first / 2);
  // A mean would have put the background at −mean of the bump: ≈ −12.5 nT here.
  CHECK(mean_bump ==
        Approx(kBump_nT * kBumpSigma_m * std::sqrt(2 * M_PI) / kLength_m).epsilon(0.02));
  CHECK(peak == Approx(kBump_nT).margin(0.5));
  CHECK(checked > 0);
}

TEST_CASE("process: levelByProfile subtracts the exact median of a skewed profile") {
  // Profile 0: median 1 (the mean would be 23); profile 1: NaN skipped, an even count left,
  // median (2 + 4) / 2 = 3 (the mean would be 25.75).
  const std::vector<double> v = {0, 1, 1, 1, 2, 50, 106, 4, 2, 100, NAN, -3};
  const std::vector<std::int32_t> line = {0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 1};
  const auto a = levelByProfile(v, line, 2);
  const std::vector<double> expect = {-1, 0, 0, 0, 1, 49, 105, 1, -1, 97, NAN, -6};
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isnan(expect[i])) {
      CHECK(std::isnan(a[i]));
    } else {
      CHECK(a[i] == Approx(expect[i]).margin(1e-12));
    }
  }
}

TEST_CASE("process: the base station's variation is subtracted from the anomaly") {
  const SyntheticDive quiet = makeDive(false);
  const SyntheticDive disturbed = makeDive(true);
  const BaseStationSeries base = baseStation(disturbed);
  ProcessOptions with_base;
  with_base.base_station = &base;
  const ProcessResult q = processLog(quiet.log, identity());
  const ProcessResult corrected = processLog(disturbed.log, identity(), with_base);
  const ProcessResult uncorrected = processLog(disturbed.log, identity());
  const auto& a_quiet = q.survey.field("anomaly");
  const auto& a_corr = corrected.survey.field("anomaly");
  const auto& a_unc = uncorrected.survey.field("anomaly");
  const auto& var = corrected.survey.field("base_var");
  double worst_corrected = 0, worst_uncorrected = 0;
  for (std::size_t i = 0; i < disturbed.log.size(); ++i) {
    if (disturbed.log.line[i] < 0) continue;
    worst_corrected = std::max(worst_corrected, std::abs(a_corr[i] - a_quiet[i]));
    worst_uncorrected = std::max(worst_uncorrected, std::abs(a_unc[i] - a_quiet[i]));
  }
  // base_var is the variation about its mean over the records within the dive, sample by
  // sample (linear interpolation of 10 s records of a 20 min sine: < 0.01 nT).
  double mean_v = 0;
  std::size_t records = 0;
  for (std::size_t k = 0; k < base.time_s.size(); ++k) {
    if (base.time_s[k] < disturbed.log.time_s.front() ||
        base.time_s[k] > disturbed.log.time_s.back())
      continue;
    mean_v += base.total_nT[k] - 47000.0;
    ++records;
  }
  mean_v /= static_cast<double>(records);
  for (std::size_t i = 0; i < disturbed.log.size(); i += 7) {
    REQUIRE(var[i] ==
            Approx(externalVariation_nT(disturbed.log.time_s[i] - disturbed.t0_s) - mean_v)
                .margin(0.01));
  }
  CHECK(worst_corrected < 0.05);
  // Left in, the variation changes by tens of nT along a profile: the median cannot hide it.
  CHECK(worst_uncorrected > 10.0);
}
