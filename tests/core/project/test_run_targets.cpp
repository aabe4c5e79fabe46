// `auvmag run` with target_detection (docs/spec.md §17): on a simulated nemosens dive with known
// sources, targets.csv holds the wreck where the truth has it, the GeoPackage its targets
// layer, run.json the product and the step; a review in the project reaches targets.csv.
#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "common/time.hpp"
#include "gridding/utm.hpp"
#include "pipeline/targets.hpp"
#include "project/project.hpp"
#include "project/run.hpp"
#include "project/staleness.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "targets/target.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using auvmag::targets::Review;

namespace {

struct Truth {
  double east_m = 0, north_m = 0, depth_m = 0;
};

// The project over the dive in `dir`, with the wreck and the objects as known targets.
auvmag::project::Project writeProject(const fs::path& dir,
                                      const auvmag::simulation::SimulatedDive& dive,
                                      const std::string& detection) {
  std::ofstream known(dir / "known.csv");
  known << "name,lat,lon\n";
  for (const auto& d : dive.truth.dipoles) {
    if (d.kind == "cable") continue;
    known.precision(10);
    known << d.name << "," << d.lat_deg << "," << d.lon_deg << "\n";
  }
  known.close();
  const auto& fom = dive.truth.foms.at(0);
  std::ofstream(dir / "project.json")
      << R"({"logs": ["dive/log.csv"], "targets": "known.csv",
    "calibration": {"foms": [")" +
             auvmag::formatIsoTime(fom.start_s, 3) + "/" + auvmag::formatIsoTime(fom.end_s, 3) +
             R"("]}, "levelling": {"model": "constant"}, "grid": {"field": "anomaly_lev"},
    "target_detection": )" +
             detection + R"(, "outputs": {"dir": "out"}})";
  return auvmag::project::readProject((dir / "project.json").string());
}

Truth wreckTruth(const auvmag::simulation::SimulatedDive& dive, const auvmag::gridding::Grid& g) {
  const auto wreck = std::find_if(dive.truth.dipoles.begin(), dive.truth.dipoles.end(),
                                  [](const auto& d) { return d.kind == "wreck"; });
  REQUIRE(wreck != dive.truth.dipoles.end());
  Truth t;
  auvmag::gridding::toUtm({g.utm_zone, g.northern}, wreck->lat_deg, wreck->lon_deg, t.east_m,
                          t.north_m);
  t.depth_m = wreck->position_ned_m.z();
  return t;
}

const auvmag::targets::Target& nearest(const std::vector<auvmag::targets::Target>& list,
                                       const Truth& truth) {
  REQUIRE_FALSE(list.empty());
  return *std::min_element(list.begin(), list.end(), [&](const auto& a, const auto& b) {
    return std::hypot(a.easting_m - truth.east_m, a.northing_m - truth.north_m) <
           std::hypot(b.easting_m - truth.east_m, b.northing_m - truth.north_m);
  });
}

std::size_t gpkgTargets(const std::string& path) {
  GDALAllRegister();
  std::unique_ptr<GDALDataset> ds(static_cast<GDALDataset*>(
      GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  REQUIRE(ds);
  OGRLayer* layer = ds->GetLayerByName("targets");
  REQUIRE(layer != nullptr);
  REQUIRE(layer->GetLayerDefn()->GetFieldIndex("depth_m") >= 0);
  return static_cast<std::size_t>(layer->GetFeatureCount());
}

}  // namespace

TEST_CASE("auvmag run: target_detection writes targets.csv with the wreck where the truth is") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_run_targets");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const auto p = writeProject(dir, dive, "{}");
  const auto run = auvmag::project::runProject(p);
  REQUIRE(run.targets.has_value());
  REQUIRE(std::find(run.written.begin(), run.written.end(), p.outputs.targets) !=
          run.written.end());

  const Truth truth = wreckTruth(dive, run.grid);
  const auto list = auvmag::targets::readTargetList(p.outputs.targets);
  REQUIRE(list.size() == run.targets->detection.targets.size());
  const auto& wreck = nearest(list, truth);
  const double off_m = std::hypot(wreck.easting_m - truth.east_m, wreck.northing_m - truth.north_m);
  INFO("wreck: target " << wreck.id << ", " << off_m << " m off, depth " << wreck.depth_m
                        << " m (truth " << truth.depth_m << " m)");
  CHECK(wreck.status == auvmag::targets::TargetStatus::Fitted);
  CHECK(off_m < 0.5);
  CHECK(std::abs(wreck.depth_m - truth.depth_m) < 0.5);
  CHECK(wreck.known_target == "wreck");
  // The known wreck matched to it, by name, with its distance.
  const auto& known = run.targets->detection.known;
  const auto match = std::find_if(known.begin(), known.end(),
                                  [](const auto& k) { return k.known.name == "wreck"; });
  REQUIRE(match != known.end());
  CHECK(match->target_id == wreck.id);
  CHECK(match->distance_m < 0.5);

  // The GeoPackage's targets layer holds the same rows.
  CHECK(gpkgTargets(p.outputs.geopackage) == list.size());
  // run.json: targets.csv by its role, and the targets step with it, current.
  const auto manifest = nlohmann::json::parse(std::ifstream(dir / "out/run.json"));
  const auto& products = manifest["products"];
  CHECK(std::any_of(products.begin(), products.end(), [](const auto& f) {
    return f["role"] == "outputs.targets" && f["file"] == "targets.csv";
  }));
  const auto recorded = auvmag::project::readRecordedSteps(p);
  REQUIRE(recorded.size() == 5);
  CHECK(recorded[4].step == auvmag::project::Step::Targets);
  CHECK(recorded[4].products == std::vector<std::string>{"targets.csv"});
  for (const auto& s :
       auvmag::project::assessProducts(p, auvmag::project::stampProject(p), recorded))
    CHECK(s.current());

  // A review at the wreck reaches targets.csv's review and comment; one far from any target
  // is warned about.
  auto reviewed = p;
  reviewed.target_detection.reviews = {
      {wreck.easting_m + 0.3, wreck.northing_m - 0.2, Review::Accepted, "wreck, dived on"},
      {truth.east_m + 5000, truth.north_m, Review::Rejected, ""}};
  const auto again = auvmag::project::runProject(reviewed);
  const auto relisted = auvmag::targets::readTargetList(p.outputs.targets);
  const auto& reviewed_wreck = nearest(relisted, truth);
  CHECK(reviewed_wreck.review == Review::Accepted);
  CHECK(reviewed_wreck.comment == "wreck, dived on");
  CHECK(std::count_if(relisted.begin(), relisted.end(),
                      [](const auto& t) { return t.review != Review::Unreviewed; }) == 1);
  REQUIRE(again.targets->unmatched_reviews.size() == 1);
  CHECK(std::any_of(again.warnings.begin(), again.warnings.end(), [](const std::string& w) {
    return w.find("matches no target within target_detection.review_tolerance_m") !=
           std::string::npos;
  }));
}

TEST_CASE("auvmag run: without target_detection no targets.csv, and the step records nothing") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_run_no_targets");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  auto p = writeProject(dir, dive, R"({"enabled": false})");
  p.outputs.grid.clear();
  p.outputs.geopackage.clear();
  const auto run = auvmag::project::runProject(p);
  CHECK_FALSE(run.targets.has_value());
  CHECK_FALSE(fs::exists(p.outputs.targets));
  const auto recorded = auvmag::project::readRecordedSteps(p);
  REQUIRE(recorded.size() == 5);
  CHECK(recorded[4].products.empty());
}

TEST_CASE("target detection fits through the project's processing low-pass, not a default") {
  auvmag::pipeline::TargetDetectionSettings settings;
  settings.options.lowpass_Hz = 0.3;
  settings.options.order = 3;
  settings.options.sample_radius_m = 17;
  auvmag::pipeline::ProcessSettings processing;
  processing.options.filter.lowpass_Hz = 0.45;
  processing.options.filter.order = 4;
  const auvmag::targets::DetectionOptions o =
      auvmag::pipeline::detectionOptions(settings, processing);
  CHECK(o.lowpass_Hz == 0.45);
  CHECK(o.order == 4);
  CHECK(o.sample_radius_m == 17);
}
