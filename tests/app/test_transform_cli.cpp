// `auvmag transform` on the real binary: a dipole's anomaly written as a GeoTIFF, each op's
// output read back and compared with transforms::transformGrid in-process (they differ only
// by the Float32 of the file), the exit codes and messages of bad requests.

#include <sys/wait.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/time.hpp"
#include "common/units.hpp"
#include "export/geotiff.hpp"
#include "processing/processed_csv.hpp"
#include "simulation/field.hpp"
#include "test_output.hpp"
#include "transforms/transforms.hpp"

using auvmag::gridding::Grid;
using namespace auvmag::transforms;

namespace {

struct Run {
  int exit_code;
  std::string output;  ///< stdout and stderr
};

Run cli(const std::string& args) {
  const std::string cmd = std::string(AUVMAG_CLI) + " -q " + args + " 2>&1";
  std::FILE* pipe = popen(cmd.c_str(), "r");
  REQUIRE(pipe != nullptr);
  Run r{0, ""};
  std::array<char, 512> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe) != nullptr) r.output += buffer.data();
  const int status = pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

Run run(const std::string& args) { return cli("transform " + args); }

// 160 x 120 cells of 0.5 m in UTM 31N at 43°N, 6°E, a 30 A·m² moment along I = 58°, D = 1°, 4 m
// below, with a gap of no-data cells.
Grid dipoleGrid() {
  Grid g;
  g.utm_zone = 31;
  g.west_m = 740000;
  g.north_m = 4770060;
  g.cell_m = 0.5;
  g.cols = 160;
  g.rows = 120;
  const double inc = auvmag::degToRad(58), dec = auvmag::degToRad(1);
  const Eigen::Vector3d t(std::cos(inc) * std::cos(dec), std::cos(inc) * std::sin(dec),
                          std::sin(inc));
  g.values.resize(static_cast<std::size_t>(g.cols) * g.rows);
  for (int r = 0; r < g.rows; ++r) {
    for (int c = 0; c < g.cols; ++c) {
      const Eigen::Vector3d offset(g.centreNorth(r) - (g.north_m - 31.2),
                                   g.centreEast(c) - (g.west_m + 38.9), -4.0);
      g.at(c, r) = t.dot(auvmag::simulation::dipoleField_nT(30.0 * t, offset));
    }
  }
  for (int c = 10; c < 20; ++c) g.at(c, 100) = Grid::kNoData;
  return g;
}

double maxValue(const Grid& g) {
  double m = -HUGE_VAL;
  for (double v : g.values) {
    if (!std::isnan(v)) m = std::max(m, v);
  }
  return m;
}

double maxAbs(const Grid& g) {
  double m = 0;
  for (double v : g.values) {
    if (!std::isnan(v)) m = std::max(m, std::abs(v));
  }
  return m;
}

}  // namespace

TEST_CASE("transform writes each op as the core computes it", "[cli]") {
  const std::string dir = auvmag::testing::freshOutputDir("cli/transform_ops").string();
  const std::string map = dir + "/anomaly.tif";
  auvmag::exporting::writeGeoTiff(map, dipoleGrid());
  // What the CLI reads: the Float32 of the file.
  const Grid input = auvmag::exporting::readGeoTiff(map);
  for (const char* name : {"dx", "dy", "dz", "dz2", "thg", "as", "tilt", "rtp"}) {
    INFO("op " << name);
    const Transform op = parseTransform(name);
    const std::string out = dir + "/anomaly_" + name + ".tif";
    const std::string field =
        op == Transform::Rtp ? " --inclination-deg 58 --declination-deg 1" : "";
    const Run r = run(map + " --op " + name + field + " --out " + out);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    REQUIRE(r.output.find(std::string("op         ") + name) != std::string::npos);
    TransformOptions options;
    options.field = {58, 1};
    const Grid core = transformGrid(input, op, options);
    const Grid file = auvmag::exporting::readGeoTiff(out);
    REQUIRE(file.cols == core.cols);
    REQUIRE(file.rows == core.rows);
    const double tolerance = 1e-6 * maxAbs(core) + 1e-6;
    for (std::size_t i = 0; i < core.values.size(); ++i) {
      REQUIRE(std::isnan(file.values[i]) == std::isnan(core.values[i]));
      if (!std::isnan(core.values[i]))
        REQUIRE(std::abs(file.values[i] - core.values[i]) <= tolerance);
    }
    // The value range printed is the grid's.
    char range[64];
    std::snprintf(range, sizeof range, " to %12.5g %s", maxValue(core), transformUnits(op));
    REQUIRE(r.output.find(range) != std::string::npos);
  }
}

TEST_CASE("transform rtp takes the direction from --date", "[cli]") {
  const std::string dir = auvmag::testing::freshOutputDir("cli/transform_date").string();
  const std::string map = dir + "/anomaly.tif";
  auvmag::exporting::writeGeoTiff(map, dipoleGrid());
  const Run r = run(map + " --op rtp --date 2024-05-01T09:00:00Z --out " + dir + "/rtp.tif");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const Grid input = auvmag::exporting::readGeoTiff(map);
  const FieldDirection d = mainFieldDirection(input, *auvmag::parseIsoTime("2024-05-01T09:00Z"));
  char line[128];
  std::snprintf(line, sizeof line, "inclination %.3f deg, declination %.3f deg", d.inclination_deg,
                d.declination_deg);
  REQUIRE(r.output.find(line) != std::string::npos);
  // 43°N, 6°E in 2024: about 58° down, 2.6° east of true north and 2° of it the convergence.
  REQUIRE(d.inclination_deg == Approx(58).margin(1.5));
  REQUIRE(d.declination_deg == Approx(1).margin(2));
}

TEST_CASE("transform refuses bad requests with their exit codes", "[cli]") {
  const std::string dir = auvmag::testing::freshOutputDir("cli/transform_errors").string();
  const std::string map = dir + "/anomaly.tif";
  auvmag::exporting::writeGeoTiff(map, dipoleGrid());
  const std::string out = " --out " + dir + "/x.tif";

  Run r = run(map + " --op rtp" + out);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("--inclination-deg and --declination-deg, or --date") != std::string::npos);
  r = run(map + " --op rtp --inclination-deg 60" + out);
  CHECK(r.exit_code == 2);
  r = run(map + " --op rtp --inclination-deg 8 --declination-deg 0" + out);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("inclination of 8.0") != std::string::npos);
  r = run(map + " --op rtp --date yesterday" + out);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("ISO 8601") != std::string::npos);
  r = run(map + " --op laplacian" + out);
  CHECK(r.exit_code == 2);
  CHECK(r.output.find("the transforms are rtp, dx, dy, dz, dz2, thg, as, tilt") !=
        std::string::npos);
  r = run(dir + "/missing.tif --op dz" + out);
  CHECK(r.exit_code == 1);
  CHECK(r.output.find("missing.tif") != std::string::npos);
  r = run(map + " --op dz --out " + map);
  CHECK(r.exit_code == 2);
  // Nothing was written by the failures.
  CHECK(!std::ifstream(dir + "/x.tif").good());
}

TEST_CASE("run writes the project's transforms beside the grid", "[cli]") {
  const std::string dir = auvmag::testing::freshOutputDir("cli/transform_run").string();
  REQUIRE(cli("simulate --preset nemosens --seed 5 --out " + dir + "/dive").exit_code == 0);
  std::ifstream truth_file(dir + "/dive/truth.json");
  const auto truth = nlohmann::json::parse(truth_file);
  const std::string fom = truth["foms"][0]["start"].get<std::string>() + "/" +
                          truth["foms"][0]["end"].get<std::string>();
  std::ofstream(dir + "/project.json")
      << R"({"logs": ["dive/log.csv"], "calibration": {"foms": [")" << fom
      << R"("]}, "transforms": {"ops": ["dz", "rtp"]}, "outputs": {"dir": "out", "geopackage": ""}})";
  const Run r = cli("run " + dir + "/project.json");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  REQUIRE(r.output.find("wrote " + dir + "/out/anomaly_dz.tif") != std::string::npos);
  REQUIRE(r.output.find("wrote " + dir + "/out/anomaly_rtp.tif") != std::string::npos);

  // The run transforms its grid in memory; the file holds it as Float32.
  const Grid grid = auvmag::exporting::readGeoTiff(dir + "/out/anomaly.tif");
  const auto survey = auvmag::processing::readProcessedCsv(dir + "/out/processed.csv");
  TransformOptions options;
  options.field = mainFieldDirection(grid, 0.5 * (survey.time_s.front() + survey.time_s.back()));
  for (const Transform op : {Transform::Dz, Transform::Rtp}) {
    const Grid core = transformGrid(grid, op, options);
    const Grid file =
        auvmag::exporting::readGeoTiff(dir + "/out/anomaly_" + transformName(op) + ".tif");
    REQUIRE(file.values.size() == core.values.size());
    const double tolerance = 1e-4 * maxAbs(core);
    double worst = 0;
    for (std::size_t i = 0; i < core.values.size(); ++i) {
      REQUIRE(std::isnan(file.values[i]) == std::isnan(core.values[i]));
      if (!std::isnan(core.values[i]))
        worst = std::max(worst, std::abs(file.values[i] - core.values[i]));
    }
    INFO(transformName(op) << ": worst " << worst << ", peak " << maxAbs(core));
    CHECK(worst <= tolerance);
  }
  std::ifstream manifest_file(dir + "/out/run.json");
  const auto manifest = nlohmann::json::parse(manifest_file);
  int listed = 0;
  for (const auto& product : manifest["products"]) {
    listed += product["file"] == "anomaly_dz.tif" || product["file"] == "anomaly_rtp.tif";
  }
  CHECK(listed == 2);
}
