// The processing chain end to end on a simulated NemoSens survey with known truth: calibrate
// on the manoeuvre the simulator flew, process, and compare the anomaly with the truth.
//
// What the truth is: the simulator's true total field f_true = igrf_f + anomaly + diurnal.
// tmi_filt is the low-passed calibrated field, so the anomaly the chain can recover is
//   L(f_true) − igrf_f − median over the profile of the same,
// with L the same zero-phase low-pass (the 0.3 Hz cutoff at 1.5 m/s smooths features shorter
// than ~5 m, such as the wreck's peak at 3 m altitude: that is the filter's job, not an error).
// The diurnal drift over one profile is nearly removed by the per-profile median.
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "calibration/fom.hpp"
#include "calibration/multi_fom.hpp"
#include "processing/process.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "test_compare.hpp"

using namespace auvmag;
using namespace auvmag::processing;

namespace {

double rms(const std::vector<double>& a, const std::vector<double>& b, std::size_t* count) {
  double s = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isfinite(a[i]) && std::isfinite(b[i])) s += (a[i] - b[i]) * (a[i] - b[i]), ++n;
  }
  *count = n;
  return std::sqrt(s / static_cast<double>(n));
}

calibration::CalibrationParams calibrateOnTruthFom(const simulation::SimulatedDive& dive) {
  std::vector<calibration::FitSamples> foms;
  for (const auto& f : dive.truth.foms) {
    foms.push_back(
        calibration::extractSamples(dive.log, {f.start_s, f.end_s}, calibration::Reference::Igrf));
  }
  const auto r = calibration::calibrateFoms(foms, {}, calibration::Strategy::Joint);
  REQUIRE(r.final_fit.isSolutionUsable());
  calibration::CalibrationParams p;
  p.params = r.final_fit.params;
  p.reference = "IGRF-14";
  return p;
}

}  // namespace

TEST_CASE("process: the nemosens anomaly matches the truth within 2 nT RMS") {
  const auto dive = simulation::simulate(simulation::preset("nemosens"), 11);
  const auto params = calibrateOnTruthFom(dive);
  const std::size_t n = dive.log.size();

  for (const bool detect : {false, true}) {
    DYNAMIC_SECTION((detect ? "profiles detected from the track" : "profiles from the log")) {
      ProcessOptions options;
      options.detect_profiles = detect;
      const ProcessResult r = processLog(dive.log, params, options);
      const ProcessedSurvey& s = r.survey;
      REQUIRE(s.size() == n);
      CHECK(r.report.profiles_from_log == !detect);
      // Every line and tie line, and nothing else, whether from the log or found from the track.
      CHECK(r.report.profiles == dive.truth.lines.size());
      CHECK(r.report.filter.sample_rate_Hz == Approx(10.0));
      CHECK(r.report.filter.unfiltered_samples == 0);
      REQUIRE(r.report.stage_s.size() == 6);

      // tmi_cal is Olsen9::calibratedTotal and tmi_raw |H_mes| at every sample.
      double cal_max = 0;
      for (std::size_t i = 0; i < n; i += 7) {
        const Eigen::Vector3d h(dive.log.mag_x_nT[i], dive.log.mag_y_nT[i], dive.log.mag_z_nT[i]);
        cal_max =
            std::max(cal_max, std::abs(s.field("tmi_cal")[i] - params.params.calibratedTotal(h)));
        REQUIRE(s.field("tmi_raw")[i] == Approx(h.norm()).margin(1e-9));
      }
      CHECK(cal_max < 1e-8);

      // The IGRF per sample is the simulator's own.
      double igrf_max = 0;
      for (std::size_t i = 0; i < n; ++i) {
        igrf_max = std::max(igrf_max, std::abs(s.field("igrf_f")[i] - dive.truth.igrf_f_nT[i]));
      }
      CHECK(igrf_max < 0.01);

      FilterReport frep;
      const auto f_true_filt = lowPassSegments(dive.log.time_s, dive.truth.f_true_nT, {}, &frep);
      std::vector<double> truth_residual(n), truth_raw(n);
      for (std::size_t i = 0; i < n; ++i) {
        truth_residual[i] = f_true_filt[i] - dive.truth.igrf_f_nT[i];
        truth_raw[i] = dive.truth.f_true_nT[i] - dive.truth.igrf_f_nT[i];
      }
      const auto truth = levelByProfile(truth_residual, s.line, s.line_names.size());
      const auto truth_unfiltered = levelByProfile(truth_raw, s.line, s.line_names.size());
      std::size_t count = 0, count_raw = 0;
      const double err = rms(s.field("anomaly"), truth, &count);
      const double err_raw = rms(s.field("anomaly"), truth_unfiltered, &count_raw);
      // Calibrated but unfiltered: noise and thruster tones left in.
      std::vector<double> cal_residual(n);
      for (std::size_t i = 0; i < n; ++i)
        cal_residual[i] = s.field("tmi_cal")[i] - s.field("igrf_f")[i];
      std::size_t count_cal = 0;
      const double err_cal = rms(levelByProfile(cal_residual, s.line, s.line_names.size()),
                                 truth_unfiltered, &count_cal);
      WARN((detect ? "detected" : "log")
           << " profiles: anomaly RMS vs filtered truth " << err << " nT over " << count
           << " samples; vs unfiltered truth " << err_raw
           << " nT; unfiltered tmi_cal vs unfiltered truth " << err_cal << " nT");
      CHECK(count == r.report.samples_on_profiles);
      CHECK(count > n / 2);
      CHECK(err < 2.0);
      CHECK(err < err_cal);
      // Off profile the anomaly is empty.
      for (std::size_t i = 0; i < n; ++i) {
        if (s.line[i] < 0) REQUIRE(std::isnan(s.field("anomaly")[i]));
      }
    }
  }
}

TEST_CASE("process: level by profile removes each profile's median") {
  const std::vector<double> v = {1, 2, 3, 10, 20, 30, 40, 7};
  const std::vector<std::int32_t> line = {0, 0, 0, 1, 1, 1, 1, -1};
  const auto a = levelByProfile(v, line, 2);
  const std::vector<double> expect = {-1, 0, 1, -15, -5, 5, 15};
  for (std::size_t i = 0; i < expect.size(); ++i) CHECK(a[i] == Approx(expect[i]));
  CHECK(std::isnan(a[7]));
}

TEST_CASE("process: a base station outside the dive leaves the anomaly empty, with a warning") {
  const auto dive = simulation::simulate(simulation::preset("nemosens"), 3);
  calibration::CalibrationParams params;
  params.params = dive.truth.olsen;
  const BaseStationSeries base =
      readIaga2002(std::string(AUVMAG_TEST_DATA_DIR) + "/processing/base_linear.iaga");
  ProcessOptions options;
  options.base_station = &base;
  const ProcessResult r = processLog(dive.log, params, options);
  const auto& var = r.survey.field("base_var");
  const auto& anomaly = r.survey.field("anomaly");
  std::size_t covered = 0;
  for (std::size_t i = 0; i < dive.log.size(); ++i) {
    const double dt = dive.log.time_s[i] - base.time_s.front();
    if (dt >= 0 && dt <= 600) {
      ++covered;
      // The drift of 0.5 nT/min about the mean of all 11 records (47002.5 nT).
      REQUIRE(var[i] == Approx(0.5 * dt / 60.0 - 2.5).margin(0.01));
      REQUIRE(std::isfinite(anomaly[i]) == (r.survey.line[i] >= 0));
    } else {
      REQUIRE(std::isnan(var[i]));
      REQUIRE(std::isnan(anomaly[i]));
    }
  }
  CHECK(covered == 6001);
  bool warned = false;
  for (const auto& w : r.report.warnings)
    warned = warned || w.find("base station TST") != std::string::npos;
  CHECK(warned);
}

TEST_CASE("process: masks are left out, short ones bridged for the filter, long ones split it") {
  const auto dive = simulation::simulate(simulation::preset("nemosens"), 2);
  calibration::CalibrationParams params;
  params.params = dive.truth.olsen;
  const std::size_t n = dive.log.size();
  const auto plain = processLog(dive.log, params, {});
  ProcessOptions options;
  cleaning::Mask blip, descent;
  blip.reason = "one second";
  blip.start_s = dive.truth.lines.at(1).start_s + 60.0;
  blip.end_s = blip.start_s + 0.95;  // 10 samples at 10 Hz
  descent.reason = "descent";
  descent.start_s = dive.truth.foms.at(0).end_s;
  descent.end_s = dive.truth.lines.at(0).start_s;
  options.cleaning.masks = {blip, descent};
  const auto r = processLog(dive.log, params, options);
  const auto& s = r.survey;
  std::size_t in_blip = 0;
  double outside_max = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = dive.log.time_s[i];
    const bool masked =
        (t >= blip.start_s && t <= blip.end_s) || (t >= descent.start_s && t <= descent.end_s);
    in_blip += t >= blip.start_s && t <= blip.end_s;
    REQUIRE(bool(s.flag[i] & cleaning::kFlagMasked) == masked);
    REQUIRE(std::isnan(s.field("tmi_filt")[i]) == masked);
    if (masked) REQUIRE(std::isnan(s.field("anomaly")[i]));
    // Off profile, with no other flag: skipped.
    if (!masked && s.line[i] < 0) REQUIRE(s.flag[i] == cleaning::kFlagSkipped);
    // Around the bridged second the filtered field is the unmasked run's (the bridge is a
    // straight line where the field is smooth); elsewhere it is untouched up to the descent.
    if (!masked && std::abs(t - blip.start_s) < 30)
      outside_max = std::max(outside_max,
                             std::abs(s.field("tmi_filt")[i] - plain.survey.field("tmi_filt")[i]));
  }
  CHECK(in_blip == 10);
  CHECK(r.report.cleaning.masked_samples.at(0) == 10);
  CHECK(outside_max < 0.5);
  // The descent is longer than the bridge: one segment more for the filter; the second is not.
  CHECK(r.report.filter.segments == plain.report.filter.segments + 1);
}

using auvmag::testing::sameValues;

TEST_CASE("process: a log given away gives the survey of a log lent, with and without a lag") {
  const auto dive = simulation::simulate(simulation::preset("nemosens"), 11);
  const auto params = calibrateOnTruthFom(dive);
  for (const double lag_s : {0.0, 0.4}) {
    DYNAMIC_SECTION("lag " << lag_s << " s") {
      ProcessOptions options;
      if (lag_s != 0) {
        options.cleaning.lag.mode = cleaning::LagMode::Fixed;
        options.cleaning.lag.lag_s = lag_s;
      }
      const ProcessResult lent = processLog(dive.log, params, options);
      io::DiveLog copy = dive.log;
      const ProcessResult given = processLog(std::move(copy), params, options);
      const ProcessedSurvey &a = lent.survey, &b = given.survey;
      REQUIRE(a.size() == dive.log.size());
      CHECK(sameValues(a.time_s, b.time_s));
      CHECK(sameValues(a.lat_deg, b.lat_deg));
      CHECK(sameValues(a.lon_deg, b.lon_deg));
      CHECK(sameValues(a.depth_m, b.depth_m));
      CHECK(a.line == b.line);
      CHECK(a.flag == b.flag);
      REQUIRE(a.field_names == b.field_names);
      for (std::size_t k = 0; k < a.fields.size(); ++k) CHECK(sameValues(a.fields[k], b.fields[k]));
      CHECK(sameValues(lent.cleaned_nT, given.cleaned_nT));
      // With a lag the positions are the lagged ones, not the log's.
      CHECK(sameValues(a.lat_deg, dive.log.lat_deg) == (lag_s == 0));
      // What was given away holds no samples any more.
      CHECK(copy.time_s.empty());
      CHECK(copy.mag_x_nT.empty());
    }
  }
}
