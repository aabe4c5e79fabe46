// The step layer (core/pipeline): each step gives what the core functions it wraps give, so
// the CLI, `auvmag run`, the report and the workstation agree; and the numbers a step adds
// of its own (the raw anomaly, the per-field tables) are pinned against hand-worked values.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "calibration/fom_quality.hpp"
#include "common/error.hpp"
#include "pipeline/calibrate.hpp"
#include "pipeline/crossovers.hpp"
#include "pipeline/grid.hpp"
#include "pipeline/process.hpp"
#include "processing/processed_csv.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "test_output.hpp"

using namespace auvmag;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const simulation::SimulatedDive& nemosens() {
  static const simulation::SimulatedDive dive =
      simulation::simulate(simulation::preset("nemosens"), 11);
  return dive;
}

pipeline::CalibrationSettings onTruthFom() {
  pipeline::CalibrationSettings s;
  const auto& fom = nemosens().truth.foms.at(0);
  s.foms = {{fom.start_s, fom.end_s}};
  return s;
}

// The middle value for odd n, the mean of the two middle values for even n.
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A survey of two straight profiles by hand: "E" runs east along 43.0° N with the value 10,
// "N" runs north along 6.0° E with the value 4; they cross once, at (43.0, 6.0).
processing::ProcessedSurvey crossingProfiles() {
  processing::ProcessedSurvey s;
  s.line_names = {"E", "N"};
  s.field_names = {"anomaly"};
  s.fields.resize(1);
  for (int k = -5; k <= 5; ++k) {
    s.time_s.push_back(1000.0 + k);
    s.lat_deg.push_back(43.0);
    s.lon_deg.push_back(6.0 + k * 1e-4);
    s.line.push_back(0);
    s.fields[0].push_back(10.0);
  }
  for (int k = -5; k <= 5; ++k) {
    s.time_s.push_back(2000.0 + k);
    s.lat_deg.push_back(43.0 + k * 1e-4);
    s.lon_deg.push_back(6.0);
    s.line.push_back(1);
    s.fields[0].push_back(4.0);
  }
  s.depth_m.assign(s.time_s.size(), 20.0);
  return s;
}

}  // namespace

TEST_CASE("calibrate step: the calibration core's fit, and params.json as it reads back") {
  const io::DiveLog& log = nemosens().log;
  const pipeline::CalibrationSettings settings = onTruthFom();
  const pipeline::CalibrationOutcome out = pipeline::calibrate(log, settings);

  const calibration::FitSamples samples = calibration::extractSamples(
      log, settings.foms[0], settings.reference, settings.fit.min_samples);
  const calibration::MultiFomResult direct =
      calibration::calibrateFoms({samples}, settings.fit, settings.strategy);
  REQUIRE(out.foms.size() == 1);
  REQUIRE(out.samples.at(0).size() == samples.size());
  REQUIRE(out.quality.size() == 1);
  CHECK(out.quality[0].heading_coverage_deg ==
        calibration::assessFom(log, settings.foms[0]).heading_coverage_deg);
  const auto fitted = out.result.final_fit.params.vector();
  const auto expected = direct.final_fit.params.vector();
  for (int k = 0; k < 9; ++k) CHECK(fitted[k] == expected[k]);
  // What processing gets is what params.json holds: the fit, to the file's precision.
  const auto written = out.params.params.vector();
  for (int k = 0; k < 9; ++k) CHECK(written[k] == Approx(fitted[k]).epsilon(1e-12).margin(1e-12));
  CHECK(out.params.foms.at(0).std_cal_nT < 2.0);
  CHECK(out.params.foms.at(0).std_raw_nT > 30.0);
}

TEST_CASE("calibrate step: manoeuvres named, detected, or neither") {
  const io::DiveLog& log = nemosens().log;
  pipeline::CalibrationSettings none;
  REQUIRE_THROWS_WITH(pipeline::calibrate(log, none), Catch::Contains("names no manoeuvre"));
  REQUIRE_THROWS_WITH(pipeline::requireFoms(none, "p.json"),
                      Catch::StartsWith("p.json: calibration.foms names no manoeuvre"));
  REQUIRE_NOTHROW(pipeline::requireFoms(onTruthFom(), "p.json"));

  pipeline::CalibrationSettings detect;
  detect.detect_foms = true;
  const pipeline::CalibrationOutcome out = pipeline::calibrate(log, detect);
  REQUIRE(out.foms.size() == 1);
  const auto& truth = nemosens().truth.foms.at(0);
  const double overlap_s =
      std::min(out.foms[0].end_s, truth.end_s) - std::max(out.foms[0].start_s, truth.start_s);
  CHECK(overlap_s > 0.8 * (truth.end_s - truth.start_s));
}

TEST_CASE("calibrate step: overlapping manoeuvres are warned about, detected repeats skipped") {
  const io::DiveLog& log = nemosens().log;
  const auto& truth = nemosens().truth.foms.at(0);
  const double half_s = 0.5 * (truth.end_s - truth.start_s);
  CHECK(calibration::sharedSeconds({0, 10}, {4, 12}) == 6.0);
  CHECK(calibration::sharedSeconds({4, 12}, {0, 10}) == 6.0);
  CHECK(calibration::sharedSeconds({0, 10}, {10, 12}) == 0.0);
  CHECK(calibration::sharedSeconds({0, 10}, {11, 12}) == 0.0);

  pipeline::CalibrationSettings twice = onTruthFom();
  twice.foms.push_back({truth.start_s + half_s, truth.end_s + half_s});
  const pipeline::CalibrationOutcome out = pipeline::calibrate(log, twice);
  char expected[120];
  std::snprintf(expected, sizeof expected, "FoMs 1 and 2 overlap by %.1f s", half_s);
  REQUIRE_THAT(out.result.warnings.back(), Catch::StartsWith(expected));
  CHECK(out.params_json_text.find(expected) != std::string::npos);

  pipeline::CalibrationSettings listed_and_detected = onTruthFom();
  listed_and_detected.detect_foms = true;
  const pipeline::CalibrationOutcome once = pipeline::calibrate(log, listed_and_detected);
  REQUIRE(once.foms.size() == 1);
  CHECK(once.foms[0].start_s == truth.start_s);
  for (const auto& w : once.result.warnings) CHECK(w.find("overlap") == std::string::npos);
}

TEST_CASE("process step: the raw anomaly is tmi_raw - igrf_f less its profile's median") {
  const io::DiveLog& log = nemosens().log;
  const pipeline::CalibrationOutcome cal = pipeline::calibrate(log, onTruthFom());
  const pipeline::ProcessOutcome out = pipeline::process(log, cal.params, {});
  const processing::ProcessedSurvey& s = out.processed.survey;
  REQUIRE(out.anomaly_raw_nT.size() == s.size());
  REQUIRE(out.base_station.time_s.empty());
  const std::vector<double>& raw = s.field("tmi_raw");
  const std::vector<double>& igrf = s.field("igrf_f");
  const std::vector<double>& filt = s.field("tmi_filt");
  const std::vector<double>& anomaly = s.field("anomaly");
  REQUIRE(s.line_names.size() == nemosens().truth.lines.size());
  for (std::size_t k = 0; k < s.line_names.size(); ++k) {
    std::vector<double> raw_residual, filt_residual, raw_anomaly, cal_anomaly;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s.line[i] != static_cast<std::int32_t>(k)) continue;
      raw_residual.push_back(raw[i] - igrf[i]);
      filt_residual.push_back(filt[i] - igrf[i]);
      raw_anomaly.push_back(out.anomaly_raw_nT[i]);
      cal_anomaly.push_back(anomaly[i]);
    }
    const double raw_level = median(raw_residual), cal_level = median(filt_residual);
    for (std::size_t j = 0; j < raw_anomaly.size(); ++j) {
      REQUIRE(raw_anomaly[j] == Approx(raw_residual[j] - raw_level).margin(1e-9));
      REQUIRE(cal_anomaly[j] == Approx(filt_residual[j] - cal_level).margin(1e-9));
    }
    // Levelled by the median, not the mean: half of each profile lies on either side of 0.
    CHECK(median(raw_anomaly) == Approx(0).margin(1e-9));
    CHECK(median(cal_anomaly) == Approx(0).margin(1e-9));
  }
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.line[i] < 0) REQUIRE(std::isnan(out.anomaly_raw_nT[i]));
  }
}

TEST_CASE("process step: reloaded from its processed.csv, the same survey and raw anomaly") {
  const io::DiveLog& log = nemosens().log;
  const pipeline::CalibrationOutcome cal = pipeline::calibrate(log, onTruthFom());
  const pipeline::ProcessOutcome out = pipeline::process(log, cal.params, {});
  const std::string csv =
      (auvmag::testing::freshOutputDir("pipeline_reload") / "processed.csv").string();
  processing::writeProcessedCsv(csv, out.processed.survey);
  const pipeline::ProcessOutcome back = pipeline::reloadProcessed(csv, {});
  REQUIRE(back.processed.survey.size() == out.processed.survey.size());
  REQUIRE(back.processed.report.samples == out.processed.report.samples);
  REQUIRE(back.processed.report.profiles == out.processed.report.profiles);
  REQUIRE(back.processed.report.samples_on_profiles == out.processed.report.samples_on_profiles);
  REQUIRE(back.processed.survey.line == out.processed.survey.line);
  REQUIRE(back.anomaly_raw_nT.size() == out.anomaly_raw_nT.size());
  for (std::size_t i = 0; i < out.anomaly_raw_nT.size(); ++i) {
    const double a = back.anomaly_raw_nT[i], b = out.anomaly_raw_nT[i];
    REQUIRE(std::isnan(a) == std::isnan(b));
    // processed.csv keeps 3 decimals: tmi_raw and igrf_f each within 0.5e-3, the median 1e-3.
    if (!std::isnan(b)) REQUIRE(a == Approx(b).margin(2e-3));
  }
}

TEST_CASE("process step: a base station file it cannot read is refused") {
  pipeline::ProcessSettings settings;
  settings.base_station = "no-such-observatory.min";
  const pipeline::CalibrationOutcome cal = pipeline::calibrate(nemosens().log, onTruthFom());
  REQUIRE_THROWS_WITH(pipeline::process(nemosens().log, cal.params, settings),
                      Catch::Contains("no-such-observatory.min"));
}

TEST_CASE("crossover step: one table per field, worked by hand on two profiles") {
  processing::ProcessedSurvey s = crossingProfiles();
  s.field_names.push_back("tmi_cal");
  s.fields.push_back(std::vector<double>(s.size(), kNaN));
  const pipeline::CrossoverOutcome out = pipeline::analyseCrossovers(s, {{"anomaly", "tmi_cal"}});
  REQUIRE(out.tables.size() == 2);
  const pipeline::CrossoverTable* anomaly = out.find("anomaly");
  REQUIRE(anomaly == &out.tables[0]);
  REQUIRE(out.find("tmi_cal") == &out.tables[1]);
  REQUIRE(out.find("tmi_filt") == nullptr);

  REQUIRE(anomaly->result.crossings.size() == 1);
  const auto& x = anomaly->result.crossings[0];
  CHECK(x.lat_deg == Approx(43.0).margin(1e-9));
  CHECK(x.lon_deg == Approx(6.0).margin(1e-9));
  CHECK(x.time_a_s == Approx(1000.0).margin(1e-6));
  CHECK(x.time_b_s == Approx(2000.0).margin(1e-6));
  CHECK(x.difference() == Approx(6.0));
  CHECK(anomaly->summary.count == 1);
  CHECK(anomaly->summary.mean_nT == Approx(6.0));
  CHECK(anomaly->summary.max_abs_nT == Approx(6.0));
  CHECK(std::isnan(anomaly->summary.std_nT));
  REQUIRE(anomaly->per_profile.size() == 2);
  CHECK(anomaly->per_profile[0].line == "E");
  CHECK(anomaly->per_profile[0].mean_nT == Approx(6.0));
  CHECK(anomaly->per_profile[1].mean_nT == Approx(-6.0));
  // An all-NaN field crosses nowhere: the crossing is counted as skipped.
  CHECK(out.tables[1].summary.count == 0);
  CHECK(out.tables[1].summary.skipped_nan == 1);

  const auto json = nlohmann::json::parse(out.summariesJsonText());
  REQUIRE(json.size() == 2);
  CHECK(json[0]["field"] == "anomaly");
  CHECK(json[0]["count"] == 1);
  CHECK(json[0]["mean_nT"].get<double>() == Approx(6.0));
  CHECK(json[0]["std_nT"].is_null());
  CHECK(json[1]["field"] == "tmi_cal");

  REQUIRE_THROWS_AS(pipeline::analyseCrossovers(s, {{"nope"}}), Error);
}

TEST_CASE("grid step: the named field in the survey's UTM zone") {
  const processing::ProcessedSurvey s = crossingProfiles();
  pipeline::GridSettings settings;
  CHECK(settings.field == "anomaly");
  CHECK(settings.options.cell_m == 1.5);
  CHECK(settings.options.method == gridding::Method::NaturalNeighbour);
  settings.options.cell_m = 5.0;
  settings.options.method = gridding::Method::Linear;
  const gridding::Grid g = pipeline::grid(s, settings);
  CHECK(g.epsg() == 32632);  // 6.0° E is the west edge of UTM zone 32
  CHECK(g.cell_m == 5.0);
  std::size_t filled = 0;
  for (double v : g.values) {
    if (!std::isfinite(v)) continue;
    ++filled;
    CHECK(v >= 4.0 - 1e-9);
    CHECK(v <= 10.0 + 1e-9);
  }
  CHECK(filled > 0);
  settings.field = "tmi_raw";
  REQUIRE_THROWS_WITH(pipeline::grid(s, settings), Catch::Contains("no field \"tmi_raw\""));
}
