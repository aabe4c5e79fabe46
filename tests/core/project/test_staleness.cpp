#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "project/manifest.hpp"
#include "project/project.hpp"
#include "project/staleness.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using namespace auvmag::project;

namespace {

// A project over a stand-in log: stamps hash bytes, they never parse the log.
Project makeProject(const fs::path& dir) {
  std::ofstream(dir / "log.csv") << "time,lat,lon\n1,2,3\n";
  std::ofstream(dir / "project.json") << R"({"logs": ["log.csv"],
    "calibration": {"foms": ["2024-05-01T09:00:00.000Z/2024-05-01T09:03:00.000Z"]}})";
  Project p = readProject((dir / "project.json").string());
  fs::create_directories(p.outputs.dir);
  for (Step step : kSteps)
    for (const auto& f : stepProducts(p, step)) std::ofstream(f) << "product";
  return p;
}

std::vector<RecordedStep> recordAll(const Project& p) {
  const ProjectStamps stamps = stampProject(p);
  std::vector<RecordedStep> out;
  for (Step step : kSteps) out.push_back(recordStep(p, stamps, step));
  return out;
}

std::vector<Freshness> freshness(const Project& p, const std::vector<RecordedStep>& recorded) {
  std::vector<Freshness> out;
  for (const auto& s : assessProducts(p, stampProject(p), recorded)) out.push_back(s.freshness);
  return out;
}

constexpr Freshness C = Freshness::Current, S = Freshness::SettingsChanged,
                    U = Freshness::UpstreamStale, I = Freshness::InputsChanged;

}  // namespace

TEST_CASE("staleness: nothing changed, nothing stale; a setting makes its step and later stale") {
  const Project p = makeProject(auvmag::testing::freshOutputDir("staleness_settings"));
  const auto recorded = recordAll(p);
  REQUIRE(freshness(p, recorded) == std::vector<Freshness>{C, C, C, C, C});

  Project cal = p;
  cal.calibration.fit.huber_nT += 1.0;
  REQUIRE(freshness(cal, recorded) == std::vector<Freshness>{S, U, U, U, U});
  Project foms = p;
  foms.calibration.foms.front().end_s += 1.0;
  REQUIRE(freshness(foms, recorded) == std::vector<Freshness>{S, U, U, U, U});
  Project proc = p;
  proc.processing.options.filter.lowpass_Hz = 0.2;
  REQUIRE(freshness(proc, recorded) == std::vector<Freshness>{C, S, U, U, U});
  Project xo = p;
  xo.crossovers.fields = {"anomaly"};
  REQUIRE(freshness(xo, recorded) == std::vector<Freshness>{C, C, S, C, C});
  Project grid = p;
  grid.grid.options.cell_m = 7.0;
  REQUIRE(freshness(grid, recorded) == std::vector<Freshness>{C, C, C, S, U});
  // Kept for the analyst, never fitted: no product depends on it.
  Project unused = p;
  unused.unused_foms.push_back(p.calibration.foms.front());
  REQUIRE(freshness(unused, recorded) == std::vector<Freshness>{C, C, C, C, C});
}

TEST_CASE("staleness: one changed byte of the log makes every step stale") {
  const fs::path dir = auvmag::testing::freshOutputDir("staleness_input");
  const Project p = makeProject(dir);
  const auto recorded = recordAll(p);
  std::ofstream(dir / "log.csv") << "time,lat,lon\n1,2,4\n";
  REQUIRE(freshness(p, recorded) == std::vector<Freshness>{I, I, I, I, I});
  // The digests a caller hashed once stand for the files.
  FileDigests old = hashInputFiles(p);
  std::ofstream(dir / "log.csv") << "time,lat,lon\n1,2,3\n";
  REQUIRE(freshness(p, recorded) == std::vector<Freshness>{C, C, C, C, C});
  old[(dir / "log.csv").lexically_normal().string()] = "0";
  REQUIRE(assessProducts(p, stampProject(p, old), recorded)[0].freshness == I);
}

TEST_CASE("staleness: a missing product or no record is not current, nor what follows it") {
  const Project p = makeProject(auvmag::testing::freshOutputDir("staleness_missing"));
  const auto recorded = recordAll(p);
  fs::remove(p.outputs.processed);
  REQUIRE(freshness(p, recorded) == std::vector<Freshness>{C, Freshness::ProductMissing, U, U, U});
  REQUIRE(freshness(p, {}) == std::vector<Freshness>(5, Freshness::NotRecorded));
}

TEST_CASE("staleness: run.json written by recordProducts keeps the steps still current") {
  const Project p = makeProject(auvmag::testing::freshOutputDir("staleness_record"));
  REQUIRE(readRecordedSteps(p).empty());
  recordProducts(p, stampProject(p), {Step::Calibration, Step::Processing});
  REQUIRE(freshness(p, readRecordedSteps(p)) == std::vector<Freshness>{C, C, Freshness::NotRecorded,
                                                                       Freshness::NotRecorded,
                                                                       Freshness::NotRecorded});
  Project grid = p;
  grid.grid.options.cell_m = 9.0;
  recordProducts(grid, stampProject(grid), {Step::Grid});
  const auto recorded = readRecordedSteps(grid);
  REQUIRE(recorded.size() == 3);
  REQUIRE(freshness(grid, recorded) ==
          std::vector<Freshness>{C, C, Freshness::NotRecorded, C, Freshness::NotRecorded});
  const auto manifest = nlohmann::json::parse(std::ifstream(manifestPath(p)));
  REQUIRE(manifest["status"] == "complete");
  REQUIRE(manifest["steps"][2]["step"] == "grid");
  REQUIRE(manifest["products"].size() == 4);  // params, processed, anomaly.tif, survey.gpkg
}

TEST_CASE(
    "staleness: target detection is its own step after the grid, reviews and known targets in it") {
  const fs::path dir = auvmag::testing::freshOutputDir("staleness_targets");
  Project p = makeProject(dir);
  // Off, the step makes nothing.
  REQUIRE(stepProducts(p, Step::Targets).empty());
  p.target_detection.enabled = true;
  p.targets = (dir / "known.csv").string();
  std::ofstream(p.targets) << "name,lat,lon\nwreck,43.05,5.95\n";
  REQUIRE(stepProducts(p, Step::Targets) == std::vector<std::string>{p.outputs.targets});
  std::ofstream(p.outputs.targets) << "product";
  const auto recorded = recordAll(p);
  REQUIRE(freshness(p, recorded) == std::vector<Freshness>{C, C, C, C, C});

  Project review = p;
  review.target_detection.reviews.push_back({10, 20, auvmag::targets::Review::Accepted, "wreck"});
  REQUIRE(freshness(review, recorded) == std::vector<Freshness>{C, C, C, C, S});
  Project option = p;
  option.target_detection.options.noise_factor = 9;
  REQUIRE(freshness(option, recorded) == std::vector<Freshness>{C, C, C, C, S});
  Project grid = p;
  grid.grid.options.cell_m = 7.0;
  REQUIRE(freshness(grid, recorded) == std::vector<Freshness>{C, C, C, S, U});
  // The known targets' contents, not their path, are stamped.
  std::ofstream(p.targets) << "name,lat,lon\nwreck,43.06,5.95\n";
  REQUIRE(freshness(p, recorded) == std::vector<Freshness>{C, C, C, C, S});
  // Turned off, whatever it kept: nothing to make, so current again once recorded.
  Project off = p;
  off.target_detection.enabled = false;
  const auto off_recorded = recordAll(off);
  Project off_changed = off;
  off_changed.target_detection.options.noise_factor = 9;
  REQUIRE(freshness(off_changed, off_recorded) == std::vector<Freshness>{C, C, C, C, C});
}
