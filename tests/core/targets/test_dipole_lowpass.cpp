// fitDipole with the model put through the processing's low-pass (DipoleSamples::lowpass): the
// samples as processed.csv holds them, the closed form plus white sensor noise run through
// lowPassSegments at 0.3 Hz, order 3 over the whole record (exactly tmi_filt), the samples
// within 12 m of the source fitted and 7.5 m more of each line kept as the filter's run-in.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "common/error.hpp"
#include "dipole_survey.hpp"
#include "processing/butterworth.hpp"
#include "targets/dipole_fit.hpp"

using auvmag::processing::FilterOptions;
using auvmag::processing::lowPassSegments;
using auvmag::targets::DipoleFit;
using auvmag::targets::DipoleModel;
using auvmag::targets::DipoleSamples;
using auvmag::targets::fitDipole;
using auvmag::testing::buriedDipole;
using auvmag::testing::dipoleSurvey;
using auvmag::testing::DipoleSurveyPlan;
using auvmag::testing::fieldUnit;

namespace {

const Eigen::Vector3d kField = fieldUnit(60, 1);
constexpr double kFitRadius_m = 12;
/// 1.5 periods of 0.3 Hz at 1.5 m/s.
constexpr double kRunIn_m = auvmag::targets::kLowPassRunIn_periods / 0.3 * 1.5;

/// A 50 A·m² dipole (I = 60°, D = 1°) depth_below_m below the sensors.
DipoleModel dipoleBelow(double depth_below_m) {
  DipoleModel truth = buriedDipole(50, 60, 1, kField);
  truth.depth_m = DipoleSurveyPlan{}.sensor_depth_m + depth_below_m;
  return truth;
}

DipoleSurveyPlan longLines(double noise_nT, unsigned seed) {
  DipoleSurveyPlan plan;
  plan.half_length_m = 40;
  plan.noise_nT = noise_nT;
  plan.seed = seed;
  return plan;
}

/// `record` (every sample of the survey, in time order) low-passed as processLog does, then cut
/// to the fitted samples and their run-in; the model filtered at 0.3 Hz.
DipoleSamples processed(const DipoleModel& truth, DipoleSamples record, double run_in_m) {
  record.anomaly_nT = lowPassSegments(record.time_s, record.anomaly_nT, FilterOptions{});
  DipoleSamples s;
  s.lowpass.lowpass_Hz = 0.3;
  for (std::size_t i = 0; i < record.size(); ++i) {
    const double de = record.east_m[i] - truth.east_m, dn = record.north_m[i] - truth.north_m;
    const bool fitted = std::hypot(de, dn) < kFitRadius_m;
    if (!fitted && std::abs(de) > kFitRadius_m + run_in_m) continue;
    s.east_m.push_back(record.east_m[i]);
    s.north_m.push_back(record.north_m[i]);
    s.depth_m.push_back(record.depth_m[i]);
    s.time_s.push_back(record.time_s[i]);
    s.anomaly_nT.push_back(record.anomaly_nT[i]);
    s.fitted.push_back(fitted ? 1 : 0);
  }
  return s;
}

struct Errors {
  double h_m, depth_m, moment;
};

Errors errorsOf(const DipoleFit& fit, const DipoleModel& truth) {
  return {std::hypot(fit.model.east_m - truth.east_m, fit.model.north_m - truth.north_m),
          fit.model.depth_m - truth.depth_m,
          fit.model.moment_ned_Am2.norm() / truth.moment_ned_Am2.norm() - 1};
}

Errors fitErrors(const DipoleSamples& s, const DipoleModel& truth) {
  const DipoleFit fit = fitDipole(s, kField, truth.east_m + 0.7, truth.north_m - 0.7);
  CHECK(fit.converged);
  return errorsOf(fit, truth);
}

std::size_t fittedCount(const DipoleSamples& s) {
  std::size_t n = 0;
  for (std::uint8_t f : s.fitted) n += f;
  return n;
}

}  // namespace

TEST_CASE("with the low-pass in the model, dipoles 2 m and 4 m below come back unbiased") {
  for (double below_m : {2.0, 4.0}) {
    CAPTURE(below_m);
    const DipoleModel truth = dipoleBelow(below_m);
    DipoleSamples s = processed(truth, dipoleSurvey(truth, longLines(0, 1)), kRunIn_m);
    const Errors exact = fitErrors(s, truth);
    CAPTURE(exact.h_m, exact.depth_m, exact.moment);
    CHECK(exact.h_m < 1e-3);
    CHECK(std::abs(exact.depth_m) < 1e-3);
    CHECK(std::abs(exact.moment) < 1e-3);
    // The same samples fitted with the unfiltered model: the bias the filter leaves (+0.13 m
    // and +8 % at 4 m, +0.8 m and +66 % at 2 m), so the filter really is what removes it.
    s.lowpass.lowpass_Hz = 0;
    const Errors unfiltered = fitErrors(s, truth);
    CAPTURE(unfiltered.h_m, unfiltered.depth_m, unfiltered.moment);
    CHECK(unfiltered.depth_m > (below_m < 3 ? 0.5 : 0.1));
    CHECK(unfiltered.moment > (below_m < 3 ? 0.4 : 0.05));
  }
}

TEST_CASE("low-passed noise: within 0.05 m in position and depth and 3 % in moment") {
  for (double below_m : {2.0, 4.0}) {
    for (unsigned seed : {1u, 2u, 3u}) {
      CAPTURE(below_m, seed);
      const DipoleModel truth = dipoleBelow(below_m);
      // 1 nT of white sensor noise, 0.25 nT after the filter; the peak is 150 nT at 4 m.
      const DipoleSamples s = processed(truth, dipoleSurvey(truth, longLines(1.0, seed)), kRunIn_m);
      const Errors e = fitErrors(s, truth);
      CAPTURE(e.h_m, e.depth_m, e.moment);
      CHECK(e.h_m < 0.05);
      CHECK(std::abs(e.depth_m) < 0.05);
      CHECK(std::abs(e.moment) < 0.03);
    }
  }
}

TEST_CASE("the model's runs split where the record has a gap, as lowPassSegments splits it") {
  const DipoleModel truth = dipoleBelow(2);
  DipoleSamples record = dipoleSurvey(truth, longLines(0, 1));
  // 2 s of every line left out 3 m west of the source (a mask the processing does not bridge).
  DipoleSamples holed;
  for (std::size_t i = 0; i < record.size(); ++i) {
    const double de = record.east_m[i] - truth.east_m;
    if (de > -4.5 && de < -1.5) continue;
    holed.east_m.push_back(record.east_m[i]);
    holed.north_m.push_back(record.north_m[i]);
    holed.depth_m.push_back(record.depth_m[i]);
    holed.time_s.push_back(record.time_s[i]);
    holed.anomaly_nT.push_back(record.anomaly_nT[i]);
  }
  DipoleSamples s = processed(truth, holed, kRunIn_m);
  const Errors split = fitErrors(s, truth);
  CAPTURE(split.h_m, split.depth_m, split.moment);
  CHECK(split.h_m < 1e-3);
  CHECK(std::abs(split.depth_m) < 1e-3);
  CHECK(std::abs(split.moment) < 1e-3);
  // Filtered across the hole (and the lines' gaps), the model no longer matches the data.
  s.lowpass.max_gap_intervals = 1e9;
  const Errors joined = fitErrors(s, truth);
  CAPTURE(joined.h_m, joined.depth_m, joined.moment);
  CHECK(std::abs(joined.depth_m) + std::abs(joined.moment) > 0.01);
}

TEST_CASE("the run-in samples are modelled but not in the residual, n_samples or rms") {
  const DipoleModel truth = dipoleBelow(4);
  DipoleSamples s = processed(truth, dipoleSurvey(truth, longLines(1.0, 4)), kRunIn_m);
  const std::size_t n_fitted = fittedCount(s);
  REQUIRE(n_fitted < s.size());
  const DipoleFit fit = fitDipole(s, kField, truth.east_m, truth.north_m);
  CHECK(fit.n_samples == n_fitted);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.fitted[i]) s.anomaly_nT[i] = std::numeric_limits<double>::quiet_NaN();
  }
  const DipoleFit nan_run_in = fitDipole(s, kField, truth.east_m, truth.north_m);
  CHECK(nan_run_in.model.depth_m == fit.model.depth_m);
  CHECK(nan_run_in.rms_nT == fit.rms_nT);
  CHECK(nan_run_in.explained == fit.explained);
  // The residual's rms is the filtered noise's on the fitted samples: 1 nT white at 10 Hz
  // through |H|² of 0.3 Hz, order 3, keeps √(∫|H|⁴ df / 5 Hz) = √(0.3 × 0.873 / 5) = 0.23 of
  // it, a little less in the residual (9 unknowns against ~60 independent samples).
  CHECK(fit.rms_nT == Approx(0.22).epsilon(0.15));

  // Without a low-pass the run-in is dropped altogether: the fit is that of the fitted alone.
  s.lowpass.lowpass_Hz = 0;
  DipoleSamples alone;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!s.fitted[i]) continue;
    alone.east_m.push_back(s.east_m[i]);
    alone.north_m.push_back(s.north_m[i]);
    alone.depth_m.push_back(s.depth_m[i]);
    alone.anomaly_nT.push_back(s.anomaly_nT[i]);
  }
  const DipoleFit masked = fitDipole(s, kField, truth.east_m, truth.north_m);
  const DipoleFit subset = fitDipole(alone, kField, truth.east_m, truth.north_m);
  CHECK(masked.n_samples == n_fitted);
  CHECK(masked.model.depth_m == subset.model.depth_m);
  CHECK(masked.model.east_m == subset.model.east_m);
  CHECK(masked.rms_nT == subset.rms_nT);
}

TEST_CASE("a low-passed model refuses missing or backward times and a cutoff above Nyquist") {
  const DipoleModel truth = dipoleBelow(4);
  const DipoleSamples good = processed(truth, dipoleSurvey(truth, longLines(0, 1)), kRunIn_m);
  DipoleSamples s = good;
  s.time_s.clear();
  CHECK_THROWS_WITH(fitDipole(s, kField, truth.east_m, truth.north_m),
                    Catch::Contains("needs the samples' times"));
  s = good;
  std::swap(s.time_s[20], s.time_s[21]);
  CHECK_THROWS_WITH(fitDipole(s, kField, truth.east_m, truth.north_m),
                    Catch::Contains("sample 21's time is not finite or goes back"));
  s = good;
  s.lowpass.lowpass_Hz = 6;
  CHECK_THROWS_WITH(fitDipole(s, kField, truth.east_m, truth.north_m),
                    Catch::Contains("not below the samples' Nyquist frequency 5"));
  s = good;
  s.fitted.pop_back();
  CHECK_THROWS_WITH(fitDipole(s, kField, truth.east_m, truth.north_m),
                    Catch::Contains("differ in length"));
  s = good;
  for (auto& f : s.fitted) f = 0;
  s.fitted[0] = 1;
  CHECK_THROWS_WITH(fitDipole(s, kField, truth.east_m, truth.north_m),
                    Catch::Contains("1 samples, at least 10"));
}
TEST_CASE("the run-in of 1.5 periods of the cutoff keeps the filter's edge off the fit") {
  const DipoleModel truth = dipoleBelow(4);
  const DipoleSamples record = dipoleSurvey(truth, longLines(0, 1));
  const Errors with = fitErrors(processed(truth, record, kRunIn_m), truth);
  const Errors without = fitErrors(processed(truth, record, 0), truth);
  CAPTURE(with.h_m, with.depth_m, without.h_m, without.depth_m);
  CHECK(with.h_m < 1e-5);
  CHECK(std::abs(with.depth_m) < 1e-5);
  CHECK(without.h_m > 10 * with.h_m);
}
