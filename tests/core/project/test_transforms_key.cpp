// The project's "transforms" key: parsed, refused with its key, line and column, written back,
// stamped with the grid step; `run` writes each op's GeoTIFF beside the grid with the values
// transformGrid gives the grid it wrote.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/time.hpp"
#include "export/geotiff.hpp"
#include "gridding/utm.hpp"
#include "pipeline/transforms.hpp"
#include "project/project.hpp"
#include "project/run.hpp"
#include "project/staleness.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"
#include "transforms/transforms.hpp"

namespace fs = std::filesystem;
using auvmag::project::readProject;
using auvmag::transforms::Transform;

namespace {

fs::path writeText(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "project.json";
  std::ofstream(p) << text;
  return p;
}

// Horizontal distance from the grid's largest value to a point.
double peakDistance_m(const auvmag::gridding::Grid& g, double east_m, double north_m) {
  int best_c = 0, best_r = 0;
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      if (g.at(c, r) > g.at(best_c, best_r) || std::isnan(g.at(best_c, best_r))) {
        best_c = c;
        best_r = r;
      }
    }
  }
  return std::hypot(g.centreEast(best_c) - east_m, g.centreNorth(best_r) - north_m);
}

}  // namespace

TEST_CASE("project transforms: read, written back, absent by default") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_transforms_read");
  const auto none = readProject(writeText(dir, R"({"logs": ["a.csv"]})").string());
  REQUIRE(none.transforms.ops.empty());
  CHECK(
      auvmag::project::projectJsonText(none, (dir / "project.json").string()).find("transforms") ==
      std::string::npos);

  const auto p = readProject(writeText(dir, R"({"logs": ["a.csv"],
    "outputs": {"grid": "anomaly_lev.tif"},
    "transforms": {"ops": ["rtp", "as", "tilt"]}})")
                                 .string());
  REQUIRE(p.transforms.ops ==
          std::vector<Transform>{Transform::Rtp, Transform::As, Transform::Tilt});
  const std::string out = (dir / "out").string();
  CHECK(auvmag::project::transformProducts(p) ==
        std::vector<std::string>{out + "/anomaly_lev_rtp.tif", out + "/anomaly_lev_as.tif",
                                 out + "/anomaly_lev_tilt.tif"});

  const fs::path saved = dir / "saved.json";
  auvmag::project::writeProject(p, saved.string());
  const std::string text = auvmag::testing::fileText(saved);
  CHECK_THAT(text, Catch::Contains(R"("transforms": {
    "ops": [
      "rtp",
      "as",
      "tilt"
    ]
  })"));
  const auto q = readProject(saved.string());
  CHECK(q.transforms.ops == p.transforms.ops);
  CHECK(auvmag::project::projectJsonText(q, saved.string()) == text);

  // No grid written, nothing to transform.
  auto no_grid = p;
  no_grid.outputs.grid.clear();
  CHECK(auvmag::project::transformProducts(no_grid).empty());
}

TEST_CASE("project transforms: mistakes are named with their key, line and column") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_transforms_bad");
  auto message = [&](const std::string& text) {
    try {
      readProject(writeText(dir, text).string());
    } catch (const auvmag::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("{\"logs\": [\"a.csv\"],\n \"transforms\": {\"ops\": [\"rtp\", \"dzz\"]}}"),
             Catch::Contains("project.json:2:17: key \"transforms.ops\": unknown transform "
                             "\"dzz\"; the transforms are rtp, dx, dy, dz, dz2, thg, as, tilt"));
  CHECK_THAT(message("{\"logs\": [\"a.csv\"],\n \"transforms\": {\"ops\": [\"as\", \"as\"]}}"),
             Catch::Contains("project.json:2:17: key \"transforms.ops\": \"as\" is listed twice"));
  CHECK_THAT(message("{\"logs\": [\"a.csv\"],\n \"transforms\": {\"op\": [\"as\"]}}"),
             Catch::Contains("project.json:2:17: key \"transforms.op\": unknown key "
                             "(expected one of: ops)"));
  CHECK_THAT(message("{\"logs\": [\"a.csv\"], \"transforms\": {\"ops\": \"as\"}}"),
             Catch::Contains("key \"transforms.ops\": expected a list of strings"));
  CHECK_THAT(message("{\"logs\": [\"a.csv\"], \"transforms\": [\"as\"]}"),
             Catch::Contains("key \"transforms\": expected an object"));
}

TEST_CASE("project transforms: part of the grid step's stamp and products") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_transforms_stamps");
  const auto p = readProject(writeText(dir, R"({"logs": ["a.csv"]})").string());
  auto q = p;
  q.transforms.ops = {Transform::Dz};
  const auto before = auvmag::project::stampProject(p, {{fs::absolute(p.logs[0]).string(), "x"}});
  const auto after = auvmag::project::stampProject(q, {{fs::absolute(q.logs[0]).string(), "x"}});
  using auvmag::project::Step;
  CHECK(before.of(Step::Processing).sha256 == after.of(Step::Processing).sha256);
  CHECK(before.of(Step::Crossovers).sha256 == after.of(Step::Crossovers).sha256);
  CHECK(before.of(Step::Grid).sha256 != after.of(Step::Grid).sha256);
  const auto products = auvmag::project::stepProducts(q, Step::Grid);
  REQUIRE(products.size() == 3);
  CHECK(products[2] == (dir / "out/anomaly_dz.tif").string());
}

TEST_CASE("auvmag run: each transform written beside the grid, listed in run.json") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_run_transforms");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const auto& fom = dive.truth.foms.at(0);
  const auto p =
      readProject(writeText(dir, R"({"logs": ["dive/log.csv"],
    "calibration": {"foms": [")" + auvmag::formatIsoTime(fom.start_s, 3) +
                                     "/" + auvmag::formatIsoTime(fom.end_s, 3) +
                                     R"("]}, "transforms": {"ops": ["rtp", "as", "tilt"]},
    "outputs": {"dir": "out", "grid": "anomaly_lev.tif", "geopackage": ""}})")
                      .string());
  const auto report = auvmag::project::runProject(p);
  const std::vector<std::string> expected = auvmag::project::transformProducts(p);
  REQUIRE(report.transforms.size() == 3);
  REQUIRE(report.written.size() >= 4);
  CHECK(std::vector<std::string>(report.written.end() - 3, report.written.end()) == expected);

  // The RTP's direction: the IGRF's at the grid centre at the survey's mid time.
  const auto& t = report.processing.processed.survey.time_s;
  const auto direction =
      auvmag::transforms::mainFieldDirection(report.grid, 0.5 * (t.front() + t.back()));
  auvmag::transforms::TransformOptions options;
  options.field = direction;
  const char* units[] = {"nT", "nT/m", "deg"};
  for (std::size_t k = 0; k < 3; ++k) {
    INFO(expected[k]);
    const auto op = p.transforms.ops[k];
    const auto truth = auvmag::transforms::transformGrid(report.grid, op, options);
    const auto file = auvmag::exporting::readGeoTiff(expected[k]);
    REQUIRE(file.values.size() == truth.values.size());
    double worst = 0, peak = 0;
    for (std::size_t i = 0; i < truth.values.size(); ++i) {
      REQUIRE(std::isnan(file.values[i]) == std::isnan(truth.values[i]));
      if (std::isnan(truth.values[i])) continue;
      worst = std::max(worst, std::abs(file.values[i] - truth.values[i]));
      peak = std::max(peak, std::abs(truth.values[i]));
    }
    CHECK(worst <= 1e-6 * peak);
    CHECK(std::string(auvmag::transforms::transformUnits(op)) == units[k]);
  }
  // Reduced to the pole, the wreck's anomaly peaks over it (within half a cell); the total
  // field's peak lies off it (1.4 m).
  const auto wreck = std::find_if(dive.truth.dipoles.begin(), dive.truth.dipoles.end(),
                                  [](const auto& d) { return d.kind == "wreck"; });
  REQUIRE(wreck != dive.truth.dipoles.end());
  double east_m = 0, north_m = 0;
  auvmag::gridding::toUtm({report.grid.utm_zone, report.grid.northern}, wreck->lat_deg,
                          wreck->lon_deg, east_m, north_m);
  const double rtp_off_m = peakDistance_m(report.transforms[0].grid, east_m, north_m);
  const double tmi_off_m = peakDistance_m(report.grid, east_m, north_m);
  INFO("RTP peak " << rtp_off_m << " m from the wreck, anomaly peak " << tmi_off_m << " m");
  CHECK(rtp_off_m < 0.5 * report.grid.cell_m);
  CHECK(rtp_off_m < tmi_off_m);

  const auto manifest = nlohmann::json::parse(auvmag::testing::fileText(dir / "out/run.json"));
  std::vector<std::string> files;
  for (const auto& product : manifest["products"]) files.push_back(product["file"]);
  CHECK(std::count(files.begin(), files.end(), "anomaly_lev_rtp.tif") == 1);
  CHECK(std::count(files.begin(), files.end(), "anomaly_lev_tilt.tif") == 1);
  const auto grid_step = std::find_if(manifest["steps"].begin(), manifest["steps"].end(),
                                      [](const auto& s) { return s["step"] == "grid"; });
  REQUIRE(grid_step != manifest["steps"].end());
  CHECK((*grid_step)["products"].size() == 4);
}
