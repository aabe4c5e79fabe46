// The run hands its log to processing, which frees it; what the report shows of the log (the
// title page's facts and the FoM samples behind Table 1's figures) is its summary, taken
// before. These cases hold the summary to a fresh read of the same log.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "common/time.hpp"
#include "io/dive_log.hpp"
#include "project/log_summary.hpp"
#include "project/project.hpp"
#include "project/run.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using auvmag::TimeInterval;
using auvmag::io::DiveLog;
using auvmag::project::summarizeLog;

TEST_CASE("summarizeLog: overlapping FoMs give each sample once, in time order") {
  DiveLog log;
  for (int i = 0; i < 10; ++i) {
    log.time_s.push_back(100.0 + i);
    log.lat_deg.push_back(43.0 + 0.01 * i);
    log.lon_deg.push_back(i == 4 ? std::nan("") : 5.0 - 0.01 * i);
    log.heading_deg.push_back(10.0 * i);
    log.mag_x_nT.push_back(1000.0 * i);
  }
  log.report.files = {"a.csv"};
  const auto s = summarizeLog(log, {{102, 104}, {103, 106}, {200, 300}});
  REQUIRE(s.samples == 10);
  REQUIRE(s.start_s == 100.0);
  REQUIRE(s.end_s == 109.0);
  REQUIRE(s.report.files == std::vector<std::string>{"a.csv"});
  REQUIRE(s.has_position);
  // Sample 4 has no longitude: its latitude is left out of the box too.
  REQUIRE(s.lat_min_deg == 43.0);
  REQUIRE(s.lat_max_deg == 43.0 + 0.01 * 9);
  REQUIRE(s.lon_min_deg == 5.0 - 0.01 * 9);
  REQUIRE(s.lon_max_deg == 5.0);
  REQUIRE(s.fom_samples.time_s == std::vector<double>{102, 103, 104, 105, 106});
  REQUIRE(s.fom_samples.heading_deg == std::vector<double>{20, 30, 40, 50, 60});
  REQUIRE(s.fom_samples.lat_deg.size() == 5);
  REQUIRE(std::isnan(s.fom_samples.lon_deg[2]));
  // Absent channels stay absent, and the magnetometer is not the report's.
  REQUIRE(s.fom_samples.pitch_deg.empty());
  REQUIRE(s.fom_samples.mag_x_nT.empty());

  const auto none = summarizeLog(DiveLog{}, {{0, 1}});
  REQUIRE(none.samples == 0);
  REQUIRE(none.start_s == 0.0);
  REQUIRE_FALSE(none.has_position);
  REQUIRE(std::isnan(none.lat_min_deg));
  REQUIRE(none.fom_samples.time_s.empty());
}

TEST_CASE("auvmag run: what the report needs of the log outlives the log") {
  const fs::path dir = auvmag::testing::freshOutputDir("project_run_log_summary");
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 5);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  const auto& fom = dive.truth.foms.at(0);
  std::ofstream(dir / "project.json")
      << R"({"logs": ["dive/log.csv"], "calibration": {"foms": [")" +
             auvmag::formatIsoTime(fom.start_s, 3) + "/" + auvmag::formatIsoTime(fom.end_s, 3) +
             R"("]}, "outputs": {"dir": "out"}})";
  const auto p = auvmag::project::readProject((dir / "project.json").string());
  const auvmag::project::RunReport run = auvmag::project::runProject(p);
  const DiveLog log = auvmag::io::readDiveLog(p.logs, p.read);

  REQUIRE(run.log.samples == log.size());
  REQUIRE(run.processing.processed.survey.size() == log.size());
  REQUIRE(run.log.start_s == log.time_s.front());
  REQUIRE(run.log.end_s == log.time_s.back());
  REQUIRE(run.log.report.files == log.report.files);
  REQUIRE(run.log.has_position);
  double lat_min = 90, lat_max = -90;
  for (double lat : log.lat_deg) {
    if (!std::isfinite(lat)) continue;
    lat_min = std::min(lat_min, lat);
    lat_max = std::max(lat_max, lat);
  }
  REQUIRE(run.log.lat_min_deg == lat_min);
  REQUIRE(run.log.lat_max_deg == lat_max);

  // The FoM's samples, exactly those of the log within the fitted interval.
  REQUIRE(run.calibration.foms.size() == 1);
  const TimeInterval fitted = run.calibration.foms[0];
  const DiveLog& kept = run.log.fom_samples;
  std::size_t k = 0;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (log.time_s[i] < fitted.start_s || log.time_s[i] > fitted.end_s) continue;
    REQUIRE(k < kept.time_s.size());
    REQUIRE(kept.time_s[k] == log.time_s[i]);
    REQUIRE(kept.heading_deg[k] == log.heading_deg[i]);
    REQUIRE(kept.pitch_deg[k] == log.pitch_deg[i]);
    REQUIRE(kept.roll_deg[k] == log.roll_deg[i]);
    REQUIRE(kept.lon_deg[k] == log.lon_deg[i]);
    ++k;
  }
  REQUIRE(k == kept.time_s.size());
  // A manoeuvre of minutes at the preset's rate: thousands of samples, a small part of the log.
  REQUIRE(k > 1000);
  REQUIRE(k < log.size() / 5);
  // No product and no page of the report uses the cleaned series; the run does not keep it.
  REQUIRE(run.processing.cleaned_nT.empty());
}
