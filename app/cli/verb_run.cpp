#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <string>

#include "cleaning/summary.hpp"
#include "common/error.hpp"
#include "common/format.hpp"
#include "common/time.hpp"
#include "gridding/interpolate.hpp"
#include "project/campaign.hpp"
#include "project/project.hpp"
#include "project/run.hpp"
#include "run_campaign.hpp"
#include "targets/target.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

// The paper's Table 1: per FoM, max heading effect and STD against the reference, before/after.
void printCalibrationTable(const pipeline::CalibrationOutcome& c) {
  std::printf("\nCalibration (Oehler et al. 2024 Table 1 style), solution: %s\n",
              calibration::solutionName(c.result).c_str());
  std::printf(" FoM  %-24s %-24s  heading effect raw -> cal (nT)   STD raw -> cal (nT)\n", "start",
              "end");
  for (std::size_t i = 0; i < c.foms.size(); ++i) {
    const auto& s = c.result.final_stats[i];
    std::printf(" %3zu  %-24s %-24s  %9.1f -> %6.1f               %7.2f -> %5.2f\n", i + 1,
                formatIsoTime(c.foms[i].start_s).c_str(), formatIsoTime(c.foms[i].end_s).c_str(),
                s.heading_effect_raw_nT, s.heading_effect_cal_nT, s.std_raw_nT, s.std_cal_nT);
  }
  std::printf("%s\n", pipeline::verdictText(c.result.final_fit.quality).c_str());
}

// The paper's Table 2: crossover differences per field.
void printCrossoverTable(const pipeline::CrossoverOutcome& crossovers) {
  std::printf("\nCrossovers (Oehler et al. 2024 Table 2 style)\n");
  std::printf(" %-11s %6s %10s %12s %10s\n", "field", "count", "STD (nT)", "max |d| (nT)",
              "mean (nT)");
  for (const auto& table : crossovers.tables) {
    const auto& s = table.summary;
    std::printf(" %-11s %6zu %10.2f %12.2f %10.2f\n", s.field.c_str(), s.count, s.std_nT,
                s.max_abs_nT, s.mean_nT);
  }
}

// The short list; targets.csv holds every column.
void printTargetTable(const pipeline::TargetOutcome& outcome) {
  const targets::DetectionResult& d = outcome.detection;
  std::printf("\nTargets (%s, threshold %s nT/m): %zu\n", d.field.c_str(),
              formatFixed(d.threshold_nT_per_m, 3, "-").c_str(), d.targets.size());
  std::printf(" %4s %-10s %11s %12s %7s %9s %7s %-10s %s\n", "id", "status", "easting_m",
              "northing_m", "depth_m", "moment", "sig_h", "review", "known");
  for (const targets::Target& t : d.targets) {
    std::printf(" %4d %-10s %11s %12s %7s %9s %7s %-10s %s\n", t.id, targets::statusName(t.status),
                formatFixed(t.easting_m, 2, "-").c_str(), formatFixed(t.northing_m, 2, "-").c_str(),
                formatFixed(t.depth_m, 2, "-").c_str(), formatFixed(t.moment_Am2, 2, "-").c_str(),
                formatFixed(t.sigma_h_m, 2, "-").c_str(), targets::reviewName(t.review),
                t.known_target.c_str());
  }
}

// What `auvmag run project.json` prints after the chain.
void printRun(const project::Project& p, const project::RunReport& r) {
  for (const auto& w : r.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  for (const auto& w : r.calibration.result.final_fit.warnings)
    std::fprintf(stderr, "warning: %s\n", w.c_str());
  const std::string sparse = gridding::coverageWarning(r.grid, p.grid.options);
  if (!sparse.empty()) std::fprintf(stderr, "warning: %s\n", sparse.c_str());
  const processing::ProcessReport& processed = r.processing.processed.report;
  std::printf("%zu samples, %zu profiles (%s)\n", processed.samples, processed.profiles,
              processed.profiles_from_log ? "from the log's line column" : "found from the track");
  for (const auto& line :
       cleaning::cleaningSummary(p.processing.options.cleaning, processed.cleaning))
    std::printf("cleaning: %s\n", line.c_str());
  if (p.calibration.params.empty()) {
    printCalibrationTable(r.calibration);
  } else {
    std::printf("\nCalibration: %s applied as it is\n", p.calibration.params.c_str());
  }
  printCrossoverTable(r.crossovers);
  std::printf("\ngrid %d x %d cells of %.2f m, EPSG:%d\n", r.grid.cols, r.grid.rows, r.grid.cell_m,
              r.grid.epsg());
  if (r.targets) printTargetTable(*r.targets);
  for (const auto& f : r.written) std::printf("wrote %s\n", f.c_str());
}

}  // namespace

Runner addRunVerb(CLI::App& app, const GlobalOptions& global) {
  auto path = std::make_shared<std::string>();
  auto campaign = std::make_shared<CampaignOptions>();
  app.add_option("PROJECT", *path,
                 "Project or campaign file (JSON; see the README, \"Project files\", and "
                 "docs/campaign.md)")
      ->required();
  app.add_option("--dive", campaign->dive,
                 "Campaign: run this dive alone, by its 1-based index (SLURM_ARRAY_TASK_ID) or "
                 "its name");
  app.add_flag("--merge", campaign->merge,
               "Campaign: the campaign-wide steps alone, on the products the dives wrote");
  app.add_option("--threads", campaign->threads,
                 "Campaign: dives run at once (default 0: as many as cores)")
      ->check(CLI::Range(0u, 1024u));
  app.add_flag("--list-dives", campaign->list_dives,
               "Campaign: print the dive names, one per line, and exit");
  app.footer(
      "Runs read -> calibrate -> process -> crossovers -> grid -> targets (with a\n"
      "target_detection key) -> GeoTIFF, GeoPackage and targets.csv, writing every product the\n"
      "project names into its output folder. A campaign (a file with \"dives\") runs every dive\n"
      "so, in parallel, then merges them: crossovers across the dives, levelling, one mosaic.");
  return [path, campaign, &global] {
    if (project::isCampaignFile(*path)) {
      runCampaignFile(*path, *campaign, global.quiet, printRun);
      return;
    }
    if (!campaign->dive.empty() || campaign->merge || campaign->threads != 0 ||
        campaign->list_dives)
      throw UsageError(
          "--dive, --merge, --threads and --list-dives are for a campaign file "
          "(one with \"dives\"), and " +
          *path + " is a project");
    const project::Project p = project::readProject(*path);
    TerminalProgress bar(global.quiet);
    const project::RunReport r = project::runProject(p, &bar.progress());
    bar.finish();
    printRun(p, r);
  };
}

}  // namespace auvmag::cli
