#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calibration/params_json.hpp"
#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/statistics.hpp"
#include "common/time.hpp"
#include "export/geotiff.hpp"
#include "io/dive_log.hpp"
#include "project/project.hpp"
#include "report/report.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// The project of a simulated survey written in `dir` (its log in dive/), calibrated on the
// simulated FoM; targets.csv only when given.
auvmag::project::Project writeSimulatedProject(const fs::path& dir,
                                               const auvmag::simulation::SimulatedDive& dive,
                                               const std::string& targets_csv) {
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const auto& fom = dive.truth.foms.at(0);
  std::string targets;
  if (!targets_csv.empty()) {
    std::ofstream(dir / "targets.csv") << targets_csv;
    targets = R"("targets": "targets.csv", )";
  }
  std::ofstream(dir / "project.json")
      << R"({"logs": ["dive/log.csv"], )" + targets + R"("calibration": {"foms": [")" +
             auvmag::formatIsoTime(fom.start_s, 3) + "/" + auvmag::formatIsoTime(fom.end_s, 3) +
             R"("]}, "outputs": {"dir": "out"}})";
  return auvmag::project::readProject((dir / "project.json").string());
}

// A survey of `preset` simulated afresh (seed 11) and its project.
auvmag::project::Project simulatedProject(const char* name, const char* preset,
                                          const std::string& targets_csv) {
  return writeSimulatedProject(auvmag::testing::freshOutputDir(name),
                               auvmag::simulation::simulate(auvmag::simulation::preset(preset), 11),
                               targets_csv);
}

}  // namespace

TEST_CASE("quantileRange: linear between order statistics over every grid") {
  auvmag::gridding::Grid a, b;
  a.cols = 10;
  a.rows = 5;
  b = a;
  for (int k = 0; k < 50; ++k) {
    a.values.push_back(k + 1);   // 1 … 50
    b.values.push_back(k + 51);  // 51 … 100
  }
  a.values[3] = auvmag::gridding::Grid::kNoData;  // 4 gone: 99 values remain
  const auto [lo, hi] = auvmag::report::quantileRange({&a, &b}, 0.02, 0.98);
  // Sorted 1,2,3,5,…,100: q·98 = 1.96 → between 2 and 3; 96.04 → between 98 and 99.
  REQUIRE_THAT(lo, WithinAbs(2.96, 1e-12));
  REQUIRE_THAT(hi, WithinAbs(98.04, 1e-12));
  auvmag::gridding::Grid empty;
  REQUIRE(std::isnan(auvmag::report::quantileRange({&empty}, 0.02, 0.98).first));
}

TEST_CASE("flattenJson: dotted keys in the text's order, scalar lists joined") {
  const auto flat = auvmag::report::flattenJson(
      R"({"logs": ["a.csv", "b.csv"], "grid": {"cell_m": 1.5, "method": "linear"}, "strict": false})");
  REQUIRE(flat.size() == 4);
  REQUIRE(flat[0] == std::make_pair(std::string("logs"), std::string(R"(["a.csv", "b.csv"])")));
  REQUIRE(flat[1] == std::make_pair(std::string("grid.cell_m"), std::string("1.5")));
  REQUIRE(flat[2] == std::make_pair(std::string("grid.method"), std::string("\"linear\"")));
  REQUIRE(flat[3] == std::make_pair(std::string("strict"), std::string("false")));
}

TEST_CASE("buildReport on the nemosens survey: the numbers of params.json and the crossovers") {
  const fs::path dir = auvmag::testing::freshOutputDir("report_build");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  const auto& fom = dive.truth.foms.at(0);
  const auto wreck = std::find_if(dive.truth.dipoles.begin(), dive.truth.dipoles.end(),
                                  [](const auto& d) { return d.kind == "wreck"; });
  REQUIRE(wreck != dive.truth.dipoles.end());
  std::ostringstream targets;
  targets.precision(10);
  targets << "name,lat,lon\nwreck," << wreck->lat_deg << "," << wreck->lon_deg << "\n";
  const auto project = writeSimulatedProject(dir, dive, targets.str());
  const auvmag::report::ReportData r = auvmag::report::buildReport(project);

  REQUIRE(r.software_version == AUVMAG_VERSION);
  REQUIRE(r.survey_name == "report_build");
  REQUIRE(r.samples == dive.log.size());
  REQUIRE(r.start_s == dive.log.time_s.front());
  REQUIRE(r.end_s == dive.log.time_s.back());
  REQUIRE(r.lat_min_deg <= wreck->lat_deg);
  REQUIRE(r.lat_max_deg >= wreck->lat_deg);
  REQUIRE(r.written.size() == 6);

  // The settings are every key of the project as saved.
  const auto setting = [&](const std::string& key) {
    const auto it = std::find_if(r.settings.begin(), r.settings.end(),
                                 [&](const auto& kv) { return kv.first == key; });
    REQUIRE(it != r.settings.end());
    return it->second;
  };
  REQUIRE(setting("calibration.reference") == "\"igrf\"");
  REQUIRE(setting("grid.cell_m") == "1.5");
  REQUIRE(setting("processing.lowpass_Hz") == "0.3");
  REQUIRE(setting("crossovers.fields") == R"(["tmi_raw", "tmi_cal", "tmi_filt", "anomaly"])");

  // Table 1 and the per-FoM figures: the numbers of params.json, and the series behind them.
  const auto params = auvmag::calibration::readParamsJson(project.outputs.params);
  REQUIRE(r.params.params.S == params.params.S);
  REQUIRE(r.params.params.O_nT == params.params.O_nT);
  REQUIRE(r.foms.size() == 1);
  const auto& f = r.foms[0];
  REQUIRE(f.record.samples == params.foms.at(0).samples);
  REQUIRE(f.record.std_raw_nT == params.foms.at(0).std_raw_nT);
  REQUIRE(f.record.std_cal_nT == params.foms.at(0).std_cal_nT);
  REQUIRE(f.record.std_raw_nT > 30.0);
  REQUIRE(f.record.std_cal_nT < 2.0);
  REQUIRE(f.residual_raw_nT.size() == f.record.samples);
  REQUIRE_THAT(auvmag::sampleStd(f.residual_raw_nT), WithinRel(f.record.std_raw_nT, 1e-9));
  REQUIRE_THAT(auvmag::sampleStd(f.residual_cal_nT), WithinRel(f.record.std_cal_nT, 1e-6));
  REQUIRE_THAT(auvmag::peakToPeak(f.residual_cal_nT), WithinRel(f.record.p2p_cal_nT, 1e-6));
  REQUIRE(f.heading_effect_cal_nT < f.heading_effect_raw_nT);
  // The track starts at the origin and stays within the manoeuvre's footprint.
  REQUIRE(f.time_s.front() >= fom.start_s);
  REQUIRE(f.time_s.back() <= fom.end_s);
  REQUIRE(f.east_m.front() == 0.0);
  double radius_m = 0;
  for (std::size_t i = 0; i < f.east_m.size(); ++i)
    radius_m = std::max(radius_m, std::hypot(f.east_m[i], f.north_m[i]));
  REQUIRE(radius_m <= 1.01 * f.quality.footprint_m);
  REQUIRE(radius_m > 1.0);
  REQUIRE(f.heading_deg.size() == f.time_s.size());
  REQUIRE(std::isfinite(f.pitch_deg.front()));
  // The run frees its log once processed: the figures come from what it kept, every sample
  // of the manoeuvre with its attitude.
  const auvmag::io::DiveLog log = auvmag::io::readDiveLog(project.logs, project.read);
  std::size_t in_fom = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (log.time_s[i] < r.foms[0].interval.start_s || log.time_s[i] > r.foms[0].interval.end_s)
      continue;
    REQUIRE(f.time_s.at(in_fom) == log.time_s[i]);
    REQUIRE(f.heading_deg.at(in_fom) == log.heading_deg[i]);
    ++in_fom;
  }
  REQUIRE(f.time_s.size() == in_fom);
  REQUIRE(in_fom > 1000);

  // Table 2: the numbers of crossovers_summary.json, and the differences behind them.
  std::ifstream summary_file(project.outputs.crossovers_summary);
  const auto summary = nlohmann::json::parse(summary_file);
  REQUIRE(r.crossovers.size() == 4);
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& x = r.crossovers[i];
    REQUIRE(x.field == summary[i]["field"].get<std::string>());
    REQUIRE(x.summary.count == 30);
    REQUIRE(x.summary.count == summary[i]["count"].get<std::size_t>());
    REQUIRE(x.summary.std_nT == summary[i]["std_nT"].get<double>());
    REQUIRE(x.differences_nT.size() == 30);
    REQUIRE_THAT(auvmag::sampleStd(x.differences_nT), WithinRel(x.summary.std_nT, 1e-9));
  }
  REQUIRE(r.crossovers[0].summary.std_nT > 3.0 * r.crossovers[2].summary.std_nT);

  // The maps: the same cells, the calibrated one with the wreck's hundreds of nT, and one
  // colour range for both.
  const auto& raw = r.raw_map.grid;
  const auto& cal = r.calibrated_map.grid;
  REQUIRE(cal.epsg() == 32631);
  REQUIRE(raw.epsg() == cal.epsg());
  REQUIRE(raw.cols == cal.cols);
  REQUIRE(raw.rows == cal.rows);
  REQUIRE(raw.west_m == cal.west_m);
  REQUIRE(cal.cell_m == 1.5);
  REQUIRE(r.colour_lo_nT < 0.0);
  REQUIRE(r.colour_hi_nT > 0.0);
  // The product is the anomaly itself: no page of its own.
  REQUIRE(r.product_map.grid.cols == 0);
  // Raw levelled anomaly keeps the uncalibrated heading effect: it varies more than the calibrated.
  std::vector<double> raw_cells, cal_cells;
  for (std::size_t k = 0; k < cal.values.size(); ++k) {
    if (std::isfinite(raw.values[k]) && std::isfinite(cal.values[k])) {
      raw_cells.push_back(raw.values[k]);
      cal_cells.push_back(cal.values[k]);
    }
  }
  REQUIRE(cal_cells.size() > 1000);
  REQUIRE(raw_cells.size() == cal_cells.size());
  REQUIRE(raw_cells != cal_cells);

  // The target sits in the maps' zone, inside the grid, where the calibrated map peaks.
  REQUIRE(r.targets.size() == 1);
  const auto& t = r.targets[0];
  REQUIRE(t.target.name == "wreck");
  REQUIRE(t.east_m > cal.west_m);
  REQUIRE(t.east_m < cal.west_m + cal.cols * cal.cell_m);
  REQUIRE(t.north_m < cal.north_m);
  REQUIRE(t.north_m > cal.north_m - cal.rows * cal.cell_m);
  double peak_nT = 0;
  for (int row = 0; row < cal.rows; ++row)
    for (int col = 0; col < cal.cols; ++col)
      if (std::isfinite(cal.at(col, row)) &&
          std::hypot(cal.centreEast(col) - t.east_m, cal.centreNorth(row) - t.north_m) < 10.0)
        peak_nT = std::max(peak_nT, std::abs(cal.at(col, row)));
  REQUIRE(peak_nT > 100.0);
}

TEST_CASE("buildReport: a product grid of anomaly_lev gets its own map, the GeoTIFF's cells") {
  const fs::path dir = auvmag::testing::freshOutputDir("report_product_map");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const auto& fom = dive.truth.foms.at(0);
  std::ofstream(dir / "project.json")
      << R"({"logs": ["dive/log.csv"], "calibration": {"foms": [")" +
             auvmag::formatIsoTime(fom.start_s, 3) + "/" + auvmag::formatIsoTime(fom.end_s, 3) +
             R"("]}, "levelling": {"model": "constant"}, "grid": {"field": "anomaly_lev"},
             "outputs": {"dir": "out"}})";
  const auto project = auvmag::project::readProject((dir / "project.json").string());
  const auvmag::report::ReportData r = auvmag::report::buildReport(project);
  REQUIRE(r.calibrated_map.field == "anomaly");
  REQUIRE(r.product_map.field == "anomaly_lev");
  const auto tif = auvmag::exporting::readGeoTiff(project.outputs.grid);
  const auto& g = r.product_map.grid;
  REQUIRE(g.cols == tif.cols);
  REQUIRE(g.rows == tif.rows);
  REQUIRE(g.cols == r.calibrated_map.grid.cols);
  std::size_t same = 0, finite = 0;
  for (std::size_t k = 0; k < g.values.size(); ++k) {
    if (!std::isfinite(g.values[k])) continue;
    ++finite;
    same += static_cast<float>(g.values[k]) == static_cast<float>(tif.values[k]) ? 1 : 0;
  }
  REQUIRE(finite > 1000);
  REQUIRE(same == finite);
  const auto [lo, hi] = auvmag::report::quantileRange({&g}, 0.02, 0.98);
  REQUIRE(r.product_lo_nT == lo);
  REQUIRE(r.product_hi_nT == hi);
  // Not the median-levelled anomaly: the two grids differ cell by cell.
  REQUIRE(g.values != r.calibrated_map.grid.values);
}

TEST_CASE("buildReport refuses a bad targets file naming its line") {
  const auto project =
      simulatedProject("report_bad_targets", "nemosens", "name,lat,lon\nwreck,95,5.9\n");
  REQUIRE_THROWS_WITH(auvmag::report::buildReport(project), Catch::Contains("targets.csv:2:"));
}

TEST_CASE("buildReport stops on cancel") {
  const auto project = simulatedProject("report_cancel", "nemosens", "");
  auvmag::Progress progress;
  progress.cancel();
  REQUIRE_THROWS_AS(auvmag::report::buildReport(project, &progress), auvmag::Cancelled);
}

TEST_CASE("buildReport on the sentry survey lists the undetermined vertical parameters") {
  // The sentry's spins barely change pitch and roll (tests/app: calibrate_preset_sentry).
  const auto project = simulatedProject("report_sentry", "sentry", "");
  const auto r = auvmag::report::buildReport(project);
  const auto& held = r.calibration.final_fit.observability.held;
  REQUIRE(held[2]);  // S3
  REQUIRE(held[8]);  // O3
  REQUIRE_FALSE(held[0]);
  const auto it = std::find_if(r.warnings.begin(), r.warnings.end(), [](const auto& w) {
    return w.source == auvmag::report::WarningSource::Calibration &&
           w.text.find("S3 and O3 (vertical sensitivity and offset) are not determined") !=
               std::string::npos;
  });
  REQUIRE(it != r.warnings.end());
  // Each warning once, though params.json and the FoM's own fit both carry it.
  const auto same = std::count_if(r.warnings.begin(), r.warnings.end(),
                                  [&](const auto& w) { return w.text == it->text; });
  REQUIRE(same == 1);
  REQUIRE(r.params.warnings ==
          auvmag::calibration::readParamsJson(project.outputs.params).warnings);
}
