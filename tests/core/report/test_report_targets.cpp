// The report's target chapter as data (docs/spec.md §12): the very rows of targets.csv, the
// known targets' matches, and per target a crop of the delivered grid and its samples with the
// fitted dipole's anomaly, whose residual is the fit's RMS.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "common/time.hpp"
#include "project/project.hpp"
#include "report/report.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "targets/target.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using auvmag::targets::TargetStatus;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

auvmag::project::Project detectionProject(const fs::path& dir) {
  const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 11);
  auvmag::simulation::writeSimulation(dive, (dir / "dive").string());
  std::ofstream known(dir / "known.csv");
  known.precision(10);
  known << "name,lat,lon\n";
  for (const auto& d : dive.truth.dipoles)
    if (d.kind == "wreck") known << d.name << "," << d.lat_deg << "," << d.lon_deg << "\n";
  // A buoy 1 km away: no target near it.
  known << "buoy,43.06,5.955\n";
  known.close();
  const auto& fom = dive.truth.foms.at(0);
  std::ofstream(dir / "project.json")
      << R"({"logs": ["dive/log.csv"], "targets": "known.csv", "calibration": {"foms": [")" +
             auvmag::formatIsoTime(fom.start_s, 3) + "/" + auvmag::formatIsoTime(fom.end_s, 3) +
             R"("]}, "levelling": {"model": "constant"}, "grid": {"field": "anomaly_lev"},
    "target_detection": {}, "outputs": {"dir": "out"}})";
  return auvmag::project::readProject((dir / "project.json").string());
}

double residualRms(const auvmag::report::TargetPanel& p) {
  double sum2 = 0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < p.observed_nT.size(); ++k) {
    if (!std::isfinite(p.observed_nT[k])) continue;
    sum2 += std::pow(p.observed_nT[k] - p.modelled_nT[k], 2);
    ++n;
  }
  return std::sqrt(sum2 / static_cast<double>(n));
}

}  // namespace

TEST_CASE("buildReport: the target chapter holds targets.csv's numbers and a panel per target") {
  const auto p = detectionProject(auvmag::testing::freshOutputDir("report_targets"));
  const auvmag::report::ReportData r = auvmag::report::buildReport(p);
  REQUIRE(r.target_chapter.has_value());
  const auto& c = *r.target_chapter;
  const auto csv = auvmag::targets::readTargetList(p.outputs.targets);
  REQUIRE(c.targets.size() == csv.size());
  REQUIRE(c.panels.size() == csv.size());
  CHECK(c.field == "anomaly_lev");
  CHECK(c.threshold_nT_per_m > 0);
  std::size_t fitted = 0;
  for (std::size_t k = 0; k < csv.size(); ++k) {
    const auto& t = c.targets[k];
    const auto& row = csv[k];
    INFO("target " << t.id);
    REQUIRE(t.id == row.id);
    CHECK(t.status == row.status);
    // targets.csv holds positions to the centimetre, the rest as the report prints them.
    CHECK_THAT(t.easting_m, WithinAbs(row.easting_m, 0.006));
    CHECK_THAT(t.northing_m, WithinAbs(row.northing_m, 0.006));
    CHECK(t.n_samples == row.n_samples);
    const auto& panel = c.panels[k];
    const auto samples = std::count_if(panel.observed_nT.begin(), panel.observed_nT.end(),
                                       [](double v) { return std::isfinite(v); });
    CHECK(static_cast<std::size_t>(samples) == t.n_samples);
    // The crop is about the target, cut from the delivered grid.
    const auto& g = panel.crop;
    REQUIRE(g.cols > 0);
    CHECK(g.cell_m == r.product_map.grid.cell_m);
    CHECK(t.easting_m > g.west_m);
    CHECK(t.easting_m < g.west_m + g.cols * g.cell_m);
    CHECK(t.northing_m < g.north_m);
    CHECK(t.northing_m > g.north_m - g.rows * g.cell_m);
    if (t.status != TargetStatus::Fitted) continue;
    ++fitted;
    CHECK_THAT(t.depth_m, WithinAbs(row.depth_m, 0.006));
    CHECK_THAT(t.fit_rms_nT, WithinAbs(row.fit_rms_nT, 0.006));
    CHECK_THAT(t.sigma_h_m, WithinAbs(row.sigma_h_m, 0.006));
    // Observed minus modelled on the panel's samples: the fit's own residual.
    CHECK_THAT(residualRms(panel), WithinRel(t.fit_rms_nT, 0.02));
  }
  CHECK(fitted >= 1);
  // The crop's cells are the grid's: its first cell is one of the product grid's.
  const auto& first = c.panels.front().crop;
  const auto& grid = r.product_map.grid;
  const int col = static_cast<int>(std::lround((first.west_m - grid.west_m) / grid.cell_m));
  const int row = static_cast<int>(std::lround((grid.north_m - first.north_m) / grid.cell_m));
  const double a = first.at(0, 0), b = grid.at(col, row);
  CHECK(((std::isnan(a) && std::isnan(b)) || a == b));

  // Known targets: the wreck matched within 0.5 m to the target named so, the buoy not.
  REQUIRE(c.known.size() == 2);
  CHECK(c.known[0].known.name == "wreck");
  REQUIRE(c.known[0].target_id > 0);
  CHECK(c.known[0].distance_m < 0.5);
  const auto wreck = std::find_if(c.targets.begin(), c.targets.end(),
                                  [&](const auto& t) { return t.id == c.known[0].target_id; });
  REQUIRE(wreck != c.targets.end());
  CHECK(wreck->known_target == "wreck");
  CHECK(c.known[1].target_id == 0);
  CHECK(c.known[1].distance_m > 500);
}
