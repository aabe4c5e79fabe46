#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/sha256.hpp"
#include "common/time.hpp"
#include "export/geotiff.hpp"
#include "gridding/utm.hpp"
#include "processing/butterworth.hpp"
#include "processing/processed_csv.hpp"
#include "project/project.hpp"
#include "project/run.hpp"
#include "project/staleness.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using auvmag::project::readProject;

namespace {

fs::path writeText(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "project.json";
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("project files: defaults, relative paths and products") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_read");
  const auto p = readProject(writeText(dir, R"({
    "logs": ["dive/log.csv"],
    "calibration": {"foms": ["2024-05-01T09:02:13.300Z/2024-05-01T09:05:42.700Z"]},
    "grid": {"cell_m": 2.0, "method": "linear"},
    "outputs": {"dir": "products", "geopackage": ""}
  })")
                                 .string());
  REQUIRE(p.logs == std::vector<std::string>{(dir / "dive/log.csv").string()});
  REQUIRE(p.calibration.foms.size() == 1);
  REQUIRE(p.calibration.foms[0].start_s ==
          auvmag::parseIsoTime("2024-05-01T09:02:13.300Z").value());
  REQUIRE(p.grid.options.cell_m == 2.0);
  REQUIRE(p.grid.options.method == auvmag::gridding::Method::Linear);
  REQUIRE(p.processing.options.filter.order == 3);
  REQUIRE(p.processing.options.filter.lowpass_Hz == 0.3);
  REQUIRE(p.outputs.params == (dir / "products/params.json").string());
  REQUIRE(p.outputs.grid == (dir / "products/anomaly.tif").string());
  REQUIRE(p.outputs.geopackage.empty());
  // No "levelling" key: no levelling, and its product named but never written.
  REQUIRE_FALSE(p.levelling.enabled);
  REQUIRE(p.outputs.corrections == (dir / "products/corrections.csv").string());
}

TEST_CASE("project files: what writeProject saves, readProject reads back") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_write");
  fs::create_directories(dir / "logs");
  auvmag::project::Project p;
  p.survey = {"Harbour approach 2024", "Port authority", "NemoSens AUV", "fluxgate 3-axis"};
  p.logs = {(dir / "logs/nav.csv").string(), (dir / "logs/mag.csv").string()};
  p.read.format = (dir / "layout.json").string();
  p.read.max_gap_s = 3.5;
  p.targets = (dir / "targets.csv").string();
  p.calibration.foms = {
      auvmag::calibration::parseInterval("2024-05-01T09:02:13.300Z/2024-05-01T09:05:42.700Z"),
      auvmag::calibration::parseInterval("2024-05-01T12:00:00Z/2024-05-01T12:04:00Z")};
  p.unused_foms = {auvmag::calibration::parseInterval("2024-05-01T10:00:00Z/2024-05-01T10:01:00Z")};
  p.calibration.reference = auvmag::calibration::Reference::Column;
  p.calibration.fit.loss = auvmag::calibration::RobustLoss::Huber;
  p.calibration.fit.huber_nT = 7.5;
  p.calibration.strategy = auvmag::calibration::Strategy::Best;
  p.processing.options.filter.lowpass_Hz = 0.45;
  p.processing.options.filter.order = 4;
  p.processing.options.detect_profiles = true;
  p.crossovers.fields = {"tmi_cal", "anomaly"};
  p.levelling.enabled = true;
  p.levelling.options = {auvmag::levelling::LevelModel::Drift, "T2"};
  p.levelling.micro = {true, 50, 120};
  p.outputs.corrections = (dir / "products/lev/corrections.csv").string();
  p.grid.field = "tmi_filt";
  p.grid.options.cell_m = 2.0;
  p.grid.options.method = auvmag::gridding::Method::Linear;
  p.grid.options.max_distance_m = 9;
  p.grid.options.thinning = auvmag::gridding::Thinning::None;
  p.outputs.dir = (dir / "products").string();
  p.outputs.params = (dir / "products/cal/params.json").string();
  p.outputs.processed = (dir / "products/processed.csv").string();
  p.outputs.grid = (dir / "products/tmi.tif").string();

  const fs::path path = dir / "saved.json";
  auvmag::project::writeProject(p, path.string());
  const std::string text = [&] {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  CHECK(text.find("\"logs/nav.csv\"") != std::string::npos);     // relative to the project
  CHECK(text.find("\"cal/params.json\"") != std::string::npos);  // relative to outputs.dir

  const auto q = readProject(path.string());
  CHECK(q.survey.name == p.survey.name);
  CHECK(q.survey.client == p.survey.client);
  CHECK(q.survey.vehicle == p.survey.vehicle);
  CHECK(q.survey.sensor == p.survey.sensor);
  CHECK(q.logs == p.logs);
  CHECK(q.read.format == p.read.format);
  CHECK(q.read.max_gap_s == 3.5);
  CHECK(q.targets == p.targets);
  REQUIRE(q.calibration.foms.size() == 2);
  CHECK(q.calibration.foms[0].start_s == Approx(p.calibration.foms[0].start_s).margin(1e-6));
  CHECK(q.calibration.foms[1].end_s == Approx(p.calibration.foms[1].end_s).margin(1e-6));
  REQUIRE(q.unused_foms.size() == 1);
  CHECK(q.unused_foms[0].start_s == Approx(p.unused_foms[0].start_s).margin(1e-6));
  CHECK(q.calibration.reference == auvmag::calibration::Reference::Column);
  CHECK(q.calibration.fit.loss == auvmag::calibration::RobustLoss::Huber);
  CHECK(q.calibration.fit.huber_nT == 7.5);
  CHECK(q.calibration.strategy == auvmag::calibration::Strategy::Best);
  CHECK(q.processing.options.filter.lowpass_Hz == 0.45);
  CHECK(q.processing.options.filter.order == 4);
  CHECK(q.processing.options.detect_profiles);
  CHECK(q.crossovers.fields == p.crossovers.fields);
  CHECK(q.levelling.enabled);
  CHECK(q.levelling.options.model == auvmag::levelling::LevelModel::Drift);
  CHECK(q.levelling.options.hold_profile == "T2");
  CHECK(q.levelling.micro.enabled);
  CHECK(q.levelling.micro.cutoff_across_m == 50);
  CHECK(q.levelling.micro.cutoff_along_m == 120);
  CHECK(q.outputs.corrections == p.outputs.corrections);
  CHECK(q.grid.field == "tmi_filt");
  CHECK(q.grid.options.cell_m == 2.0);
  CHECK(q.grid.options.method == auvmag::gridding::Method::Linear);
  CHECK(q.grid.options.max_distance_m == 9);
  CHECK(q.grid.options.thinning == auvmag::gridding::Thinning::None);
  CHECK(q.outputs.dir == p.outputs.dir);
  CHECK(q.outputs.params == p.outputs.params);
  CHECK(q.outputs.processed == p.outputs.processed);
  CHECK(q.outputs.grid == p.outputs.grid);
  CHECK(q.outputs.crossovers.empty());  // an empty product stays unwritten
  CHECK(q.outputs.geopackage.empty());

  // Saving the read project again gives the same text.
  CHECK(auvmag::project::projectJsonText(q, path.string()) == text);
}

TEST_CASE("project files: FoM numbers are kept, old files numbered by start time") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_fom_ids");
  const std::string a = "2024-05-01T09:00:00.000Z/2024-05-01T09:02:00.000Z";
  const std::string b = "2024-05-01T10:00:00.000Z/2024-05-01T10:01:00.000Z";
  const std::string c = "2024-05-01T11:00:00.000Z/2024-05-01T11:03:00.000Z";
  // Written before fom_ids existed: numbered 1, 2, 3 by start time across used and unused.
  const std::string old_file = "{\"logs\": [\"a.csv\"], \"calibration\": {\"foms\": [\"" + c +
                               "\", \"" + a + "\"], \"unused_foms\": [\"" + b + "\"]}}";
  const auto old_project = readProject(writeText(dir, old_file).string());
  CHECK(old_project.fom_ids == std::vector<int>{3, 1});
  CHECK(old_project.unused_fom_ids == std::vector<int>{2});

  // FoM 2 was deleted, FoM 5 added: the numbers survive a save and a read.
  auvmag::project::Project p = old_project;
  p.calibration.foms = {auvmag::calibration::parseInterval(a),
                        auvmag::calibration::parseInterval(c)};
  p.fom_ids = {1, 5};
  p.unused_foms = {auvmag::calibration::parseInterval(b)};
  p.unused_fom_ids = {3};
  const fs::path saved = dir / "saved.json";
  auvmag::project::writeProject(p, saved.string());
  CHECK_THAT(auvmag::testing::fileText(saved), Catch::Contains("\"" + c + "\": 5"));
  const auto q = readProject(saved.string());
  CHECK(q.fom_ids == std::vector<int>{1, 5});
  CHECK(q.unused_fom_ids == std::vector<int>{3});

  // A FoM the key does not name is numbered after the highest.
  const auto partial =
      readProject(writeText(dir, "{\"logs\": [\"a.csv\"], \"calibration\": {\"foms\": [\"" + a +
                                     "\", \"" + b + "\"], \"fom_ids\": {\"" + b + "\": 7}}}")
                      .string());
  CHECK(partial.fom_ids == std::vector<int>{8, 7});

  auto message = [&](const std::string& ids) {
    try {
      readProject(writeText(dir, "{\"logs\": [\"a.csv\"], \"calibration\": {\"foms\": [\"" + a +
                                     "\", \"" + b + "\"], \"fom_ids\": " + ids + "}}")
                      .string());
    } catch (const auvmag::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("{\"" + a + "\": 2, \"" + b + "\": 2}"),
             Catch::Contains("key \"calibration.fom_ids\": FoM number 2 is given twice"));
  CHECK_THAT(message("{\"" + c + "\": 1}"),
             Catch::Contains("is not one of calibration.foms or calibration.unused_foms"));
  CHECK_THAT(message("{\"" + a + "\": 0}"), Catch::Contains("expected a whole number from 1"));
  CHECK_THAT(message("[1, 2]"), Catch::Contains("expected an object"));
}

TEST_CASE("project files: mistakes are named with their key, line and column") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_bad");
  auto message = [&](const std::string& text) {
    try {
      readProject(writeText(dir, text).string());
    } catch (const auvmag::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  REQUIRE_THAT(message("{\"logs\": [\"a.csv\"],\n  \"grdi\": {}}"),
               Catch::Contains("project.json:2:3: key \"grdi\": unknown key"));
  REQUIRE_THAT(message("{\"logs\": []}"), Catch::Contains("key \"logs\": a project needs"));
  REQUIRE_THAT(message("{\"logs\": [\"a.csv\"], \"calibration\": {\"foms\": [\"yesterday\"]}}"),
               Catch::Contains("key \"calibration.foms\""));
  REQUIRE_THAT(message("{\"logs\": [\"a.csv\"], \"calibration\": {\"foms\": \"detect\"},\n"
                       " \"grid\": {\"cell_m\": -1}}"),
               Catch::Contains("project.json:2:11: key \"grid.cell_m\": must be between"));
  REQUIRE_THAT(message("{\"logs\": [\"a.csv\"],"), Catch::Contains("project.json:1:"));
  REQUIRE_THAT(message("{\"logs\": [\"a.csv\"], \"levelling\": {\"model\": \"linear\"}}"),
               Catch::Contains("key \"levelling.model\"") && Catch::Contains("constant or drift"));
  REQUIRE_THAT(message("{\"logs\": [\"a.csv\"], \"levelling\": {\"hold\": \"L1\"}}"),
               Catch::Contains("key \"levelling.hold\": unknown key"));
}

TEST_CASE("auvmag run: the whole chain on the nemosens survey") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_run");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const auto& fom = dive.truth.foms.at(0);
  const auto p = readProject(writeText(dir, R"({"logs": ["dive/log.csv"],
    "calibration": {"foms": [")" + auvmag::formatIsoTime(fom.start_s, 3) +
                                                "/" + auvmag::formatIsoTime(fom.end_s, 3) +
                                                R"("]}, "outputs": {"dir": "out"}})")
                                 .string());
  const auto report = auvmag::project::runProject(p);

  REQUIRE(report.written.size() == 6);
  for (const auto& f : report.written) REQUIRE(fs::file_size(f) > 0);
  // Table 1: the FoM's STD against the IGRF, raw and calibrated.
  REQUIRE(report.calibration.result.final_stats.at(0).std_raw_nT > 30.0);
  REQUIRE(report.calibration.result.final_stats.at(0).std_cal_nT < 2.0);
  // Table 2: every tie line crosses every survey line once (10 × 3), and the crossover STD falls
  // from raw to calibrated and filtered.
  REQUIRE(report.crossovers.tables.size() == 4);
  const auto& raw = report.crossovers.tables[0].summary;
  const auto& filt = report.crossovers.tables[2].summary;
  REQUIRE(raw.count == 30);
  REQUIRE(filt.count == 30);
  REQUIRE(filt.std_nT < 3.0);
  REQUIRE(raw.std_nT > 3.0 * filt.std_nT);
  // The grid: EPSG of WGS 84 / UTM 31N (5.95° E), 1.5 m cells, the wreck's anomaly in it.
  const auto grid = auvmag::exporting::readGeoTiff(p.outputs.grid);
  REQUIRE(grid.epsg() == 32631);
  REQUIRE(grid.cell_m == 1.5);
  // Near the wreck (within 10 m of it) the grid holds its hundreds of nT.
  const auto wreck = std::find_if(dive.truth.dipoles.begin(), dive.truth.dipoles.end(),
                                  [](const auto& d) { return d.kind == "wreck"; });
  REQUIRE(wreck != dive.truth.dipoles.end());
  double wreck_east_m = 0, wreck_north_m = 0;
  auvmag::gridding::toUtm({grid.utm_zone, grid.northern}, wreck->lat_deg, wreck->lon_deg,
                          wreck_east_m, wreck_north_m);
  double peak_near_wreck_nT = 0;
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const double v = grid.at(col, row);
      if (std::isfinite(v) && std::hypot(grid.centreEast(col) - wreck_east_m,
                                         grid.centreNorth(row) - wreck_north_m) < 10.0) {
        peak_near_wreck_nT = std::max(peak_near_wreck_nT, std::abs(v));
      }
    }
  }
  INFO("peak within 10 m of the wreck: " << peak_near_wreck_nT << " nT");
  REQUIRE(peak_near_wreck_nT > 100.0);
  const auto survey = auvmag::processing::readProcessedCsv(p.outputs.processed);
  REQUIRE(survey.size() == dive.log.size());

  // run.json, written last: every input and product by name, size and SHA-256 of its content.
  const auto manifest = nlohmann::json::parse(auvmag::testing::fileText(dir / "out/run.json"));
  REQUIRE(manifest["status"] == "complete");
  REQUIRE(manifest["auvmag_version"] == AUVMAG_VERSION);
  REQUIRE(manifest["settings"]["logs"][0] == "dive/log.csv");
  REQUIRE(manifest["inputs"].size() == 2);
  REQUIRE(manifest["inputs"][1]["role"] == "logs[0]");
  REQUIRE(manifest["inputs"][1]["path"] == "dive/log.csv");
  REQUIRE(manifest["inputs"][1]["size_bytes"] == fs::file_size(dir / "dive/log.csv"));
  REQUIRE(manifest["inputs"][1]["sha256"] ==
          auvmag::sha256FileHex((dir / "dive/log.csv").string()));
  REQUIRE(manifest["products"].size() == report.written.size());
  for (std::size_t i = 0; i < report.written.size(); ++i) {
    const auto& product = manifest["products"][i];
    REQUIRE(product["file"] == fs::path(report.written[i]).filename().string());
    REQUIRE(product["size_bytes"] == fs::file_size(report.written[i]));
    REQUIRE(product["sha256"] == auvmag::sha256FileHex(report.written[i]));
  }
  REQUIRE(manifest["products"][4]["role"] == "outputs.grid");
  REQUIRE(manifest["started_utc"] <= manifest["finished_utc"]);
  // Its steps carry the stamps the workstation's Open compares: all five current right after.
  const auto recorded = auvmag::project::readRecordedSteps(p);
  REQUIRE(recorded.size() == 5);
  REQUIRE(recorded[3].products == std::vector<std::string>{"anomaly.tif", "survey.gpkg"});
  REQUIRE(recorded[4].products.empty());  // no target_detection key
  for (const auto& status :
       auvmag::project::assessProducts(p, auvmag::project::stampProject(p), recorded))
    REQUIRE(status.current());

  // Run again and cancel after processed.csv: run.json said "running" before the first stage
  // and says "cancelled" at the end, listing only what this run wrote.
  std::string status_at_start;
  auvmag::Progress* self = nullptr;
  auvmag::Progress cancelling([&](double, const std::string& stage) {
    if (status_at_start.empty()) {
      status_at_start =
          nlohmann::json::parse(auvmag::testing::fileText(dir / "out/run.json"))["status"];
    }
    if (stage == "writing processed.csv") self->cancel();
  });
  self = &cancelling;
  REQUIRE_THROWS_AS(auvmag::project::runProject(p, &cancelling), auvmag::Cancelled);
  REQUIRE(status_at_start == "running");
  const auto stopped = nlohmann::json::parse(auvmag::testing::fileText(dir / "out/run.json"));
  REQUIRE(stopped["status"] == "cancelled");
  REQUIRE(stopped["products"].size() == 2);
  REQUIRE(stopped["products"][1]["file"] == "processed.csv");
}

TEST_CASE("auvmag run: levelling adds anomaly_lev, corrections.csv and a crossover table") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_run_levelling");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const auto& fom = dive.truth.foms.at(0);
  const auto p = readProject(writeText(dir, R"({"logs": ["dive/log.csv"],
    "calibration": {"foms": [")" + auvmag::formatIsoTime(fom.start_s, 3) +
                                                "/" + auvmag::formatIsoTime(fom.end_s, 3) +
                                                R"("]}, "levelling": {"model": "constant"},
    "outputs": {"dir": "out", "grid": "", "geopackage": ""}})")
                                 .string());
  const auto report = auvmag::project::runProject(p);
  REQUIRE(report.written.at(1) == p.outputs.corrections);
  REQUIRE(report.levelling.has_value());
  REQUIRE(report.levelling->result.corrections.size() == 13);  // 10 lines, 3 ties
  // Table 2's new row: anomaly_lev after the four default fields, 30 crossings, its STD at
  // most 0.6 × that of tmi_filt (the residual before levelling).
  REQUIRE(report.crossovers.tables.size() == 5);
  const auto& filt = report.crossovers.tables[2].summary;
  const auto& lev = report.crossovers.tables[4].summary;
  REQUIRE(lev.field == "anomaly_lev");
  REQUIRE(lev.count == 30);
  REQUIRE(lev.std_nT <= 0.6 * filt.std_nT);
  REQUIRE(lev.std_nT == Approx(report.levelling->result.after.std_nT).margin(1e-9));
  // The median does harm on this survey (more than 30 crossings' sampling allows), the
  // tie-line levelling does not: one warning, naming anomaly_lev.
  REQUIRE(report.levelling_warnings.size() == 1);
  CHECK_THAT(report.levelling_warnings[0],
             Catch::StartsWith("per-profile median levelling raised the crossover STD") &&
                 Catch::Contains("grid anomaly_lev"));
  const auto survey = auvmag::processing::readProcessedCsv(p.outputs.processed);
  REQUIRE(survey.field_names.back() == "anomaly_lev");
  // The levelling settings are processing's: changing them makes processed.csv stale.
  auto q = p;
  q.levelling.options.model = auvmag::levelling::LevelModel::Drift;
  const auto before = auvmag::project::stampProject(p);
  const auto after = auvmag::project::stampProject(q);
  CHECK(before.of(auvmag::project::Step::Calibration).sha256 ==
        after.of(auvmag::project::Step::Calibration).sha256);
  CHECK(before.of(auvmag::project::Step::Processing).sha256 !=
        after.of(auvmag::project::Step::Processing).sha256);
  CHECK(auvmag::project::stepProducts(p, auvmag::project::Step::Processing) ==
        std::vector<std::string>{p.outputs.processed, p.outputs.corrections});
  // Micro-levelling is the grid step's: processed.csv stays current, the grid does not.
  auto micro = p;
  micro.levelling.micro.enabled = true;
  const auto with_micro = auvmag::project::stampProject(micro);
  CHECK(with_micro.of(auvmag::project::Step::Processing).sha256 ==
        before.of(auvmag::project::Step::Processing).sha256);
  CHECK(with_micro.of(auvmag::project::Step::Grid).sha256 !=
        before.of(auvmag::project::Step::Grid).sha256);
  // And it changes the grid by the corrugation only: a little, not the anomaly.
  const auto micro_run = auvmag::project::runProject(micro);
  REQUIRE(micro_run.grid.values.size() == report.grid.values.size());
  double sum2 = 0, peak = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < report.grid.values.size(); ++i) {
    const double a = report.grid.values[i], b = micro_run.grid.values[i];
    if (std::isnan(a)) continue;
    REQUIRE(std::isfinite(b));
    sum2 += (a - b) * (a - b), ++n;
    peak = std::max(peak, std::abs(a));
  }
  const double rms = std::sqrt(sum2 / double(n));
  INFO("micro-levelling changed the grid by " << rms << " nT RMS; grid peak " << peak << " nT");
  CHECK(rms > 0.01);
  CHECK(rms < 0.02 * peak);
}

TEST_CASE("project files: a low-pass cutoff above the log's Nyquist names its key's place") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_lowpass");
  const auvmag::project::Project p = readProject(
      writeText(dir, "{\"logs\": [\"a.csv\"],\n  \"processing\": {\"lowpass_Hz\": 20}}").string());
  const std::string project = (dir / "project.json").string();
  REQUIRE(p.processing.options.filter.lowpass_origin ==
          project + ":2:18: key \"processing.lowpass_Hz\"");
  std::vector<double> time_s, value;
  for (int i = 0; i < 100; ++i) {
    time_s.push_back(0.1 * i);
    value.push_back(1.0);
  }
  REQUIRE_THROWS_WITH(
      auvmag::processing::lowPassSegments(time_s, value, p.processing.options.filter),
      project +
          ":2:18: key \"processing.lowpass_Hz\": the low-pass cutoff 20 Hz is not "
          "below the Nyquist frequency 5 Hz of the log (sampled at 10 Hz): lower "
          "it below 5 Hz");
  CHECK(readProject(writeText(dir, "{\"logs\": [\"a.csv\"]}").string())
            .processing.options.filter.lowpass_origin.empty());
}
