#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "common/format.hpp"
#include "common/path_guard.hpp"
#include "export/geopackage.hpp"
#include "export/geotiff.hpp"
#include "io/targets.hpp"
#include "pipeline/grid.hpp"
#include "processing/processed_csv.hpp"
#include "targets/detect.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

struct TargetsArgs {
  std::string processed;
  std::string grid;
  std::string out;
  std::string gpkg;
  std::string known;
  targets::DetectionOptions options;
};

void addDetectionOptions(CLI::App& app, targets::DetectionOptions& o) {
  app.add_option("--field", o.field,
                 "Processed field inverted and gridded (default anomaly_lev when the survey has "
                 "it, else anomaly)");
  app.add_option("--threshold-nT-per-m", o.threshold_nT_per_m,
                 "Analytic-signal threshold of a pick (nT/m); 0 = --noise-factor x the map's "
                 "robust noise")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--noise-factor", o.noise_factor,
                 "Threshold as a multiple of the analytic signal's 1.4826 x MAD")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--min-separation-m", o.min_separation_m,
                 "Of two picks closer than this (m) the higher wins")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--sample-radius-m", o.sample_radius_m,
                 "Along-track samples within this (m) of a pick are fitted")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--min-samples", o.min_samples, "Fewer samples: unresolved")
      ->capture_default_str();
  app.add_option("--min-explained", o.min_explained,
                 "Share of the samples' variance a fitted dipole explains at least (else "
                 "poor_fit)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  app.add_option("--lowpass", o.lowpass_Hz,
                 "The low-pass processed.csv was made with (Hz, `auvmag process --lowpass`): "
                 "the dipole model goes through it; 0 = fit the unfiltered model")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--order", o.order,
                 "Butterworth order processed.csv was made with (`auvmag process --order`)")
      ->check(CLI::Range(1, 20))
      ->capture_default_str();
  app.add_flag("--euler,!--no-euler", o.euler,
               "Euler deconvolution (structural index 3) as a second depth")
      ->capture_default_str();
  app.add_option("--euler-window-m", o.euler_window_m, "Euler window's side (m)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--min-chain", o.min_chain, "Picks a linear feature has at least")
      ->check(CLI::Range(2, 1000000))
      ->capture_default_str();
  app.add_option("--chain-link-m", o.chain_link_m,
                 "A linear feature's picks are each within this (m) of the next")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--chain-max-offset-m", o.chain_max_offset_m,
                 "A linear feature's picks are all within this (m) of its trace")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--match-radius-m", o.match_radius_m,
                 "A known target matches the nearest target within this (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

void printTargets(const targets::DetectionResult& r) {
  std::printf("field       %s\n", r.field.c_str());
  std::printf("noise       %s nT/m (1.4826 x MAD of the analytic signal)\n",
              formatFixed(r.noise_nT_per_m, 4, "-").c_str());
  std::printf("threshold   %s nT/m\n", formatFixed(r.threshold_nT_per_m, 4, "-").c_str());
  std::size_t linear = 0;
  for (const auto& t : r.targets) linear += t.status == targets::TargetStatus::Linear;
  std::printf("picks       %zu, %zu targets (%zu linear features)\n", r.picks, r.targets.size(),
              linear);
  std::printf("%4s %-10s %11s %12s %7s %7s %9s %8s %6s %6s %6s %6s %s\n", "id", "status",
              "easting_m", "northing_m", "depth_m", "burial", "moment", "ampl_nT", "rms_nT",
              "sig_h", "sig_z", "n", "known");
  for (const auto& t : r.targets) {
    std::printf("%4d %-10s %11s %12s %7s %7s %9s %8s %6s %6s %6s %6zu %s\n", t.id,
                targets::statusName(t.status), formatFixed(t.easting_m, 2, "-").c_str(),
                formatFixed(t.northing_m, 2, "-").c_str(), formatFixed(t.depth_m, 2, "-").c_str(),
                formatFixed(t.burial_m, 2, "-").c_str(), formatFixed(t.moment_Am2, 2, "-").c_str(),
                formatFixed(t.amplitude_nT, 1, "-").c_str(),
                formatFixed(t.fit_rms_nT, 2, "-").c_str(), formatFixed(t.sigma_h_m, 2, "-").c_str(),
                formatFixed(t.sigma_depth_m, 2, "-").c_str(), t.n_samples, t.known_target.c_str());
  }
  for (const auto& k : r.known)
    std::printf("known       %s: %s (%s m)\n", k.known.name.c_str(),
                k.target_id ? ("target " + std::to_string(k.target_id)).c_str() : "no target",
                formatFixed(k.distance_m, 2, "-").c_str());
}

}  // namespace

Runner addTargetsVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<TargetsArgs>();
  app.footer(
      "Target detection (docs/spec.md §17): picks the local maxima of the grid's analytic "
      "signal above a threshold, fits a point dipole and a background plane to each pick's "
      "along-track samples, chains picks along cables into linear features, and writes the "
      "target list targets.csv (docs/spec.md §17.1). Without --grid the field is gridded as "
      "`grid` does by default (1.5 m natural neighbour, the survey's UTM zone).");
  app.add_option("PROCESSED", args->processed, "processed.csv (docs/spec.md §4)")->required();
  app.add_option("--grid", args->grid, "GeoTIFF of the field (the survey's UTM zone)")
      ->check(CLI::ExistingFile);
  app.add_option("--out", args->out, "targets.csv to write")->required();
  app.add_option("--gpkg", args->gpkg,
                 "GeoPackage to write as well: targets (points) and target_traces (lines)");
  app.add_option("--known", args->known, "Known targets (CSV name,lat,lon) to match")
      ->check(CLI::ExistingFile);
  addDetectionOptions(app, args->options);
  return [args, &global] {
    requireDistinctPaths(
        {{args->processed, "PROCESSED"}, {args->grid, "--grid"}, {args->known, "--known"}},
        {{args->out, "--out"}, {args->gpkg, "--gpkg"}});
    const processing::ProcessedSurvey survey = processing::readProcessedCsv(args->processed);
    const std::vector<io::Target> known =
        args->known.empty() ? std::vector<io::Target>{} : io::readTargetsCsv(args->known);
    TerminalProgress bar(global.quiet);
    gridding::Grid grid;
    if (args->grid.empty()) {
      pipeline::GridSettings settings;
      settings.field =
          args->options.field.empty() ? targets::defaultField(survey) : args->options.field;
      const Progress stage = stageProgress(&bar.progress(), 0, 0.5);
      grid = pipeline::grid(survey, settings, &stage);
    } else {
      grid = exporting::readGeoTiff(args->grid);
    }
    const Progress stage = stageProgress(&bar.progress(), args->grid.empty() ? 0.5 : 0, 1);
    const targets::DetectionResult result =
        targets::detectTargets(survey, grid, args->options, known, &stage);
    targets::writeTargetList(args->out, result.targets);
    if (!args->gpkg.empty()) {
      exporting::GeoPackageOptions gpkg;
      gpkg.targets = &result.targets;
      gpkg.targets_zone = {grid.utm_zone, grid.northern};
      exporting::writeGeoPackage(args->gpkg, survey, nullptr, gpkg);
    }
    bar.finish();
    for (const auto& w : result.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    printTargets(result);
    std::printf("wrote %s\n", args->out.c_str());
    if (!args->gpkg.empty()) std::printf("wrote %s\n", args->gpkg.c_str());
  };
}

}  // namespace auvmag::cli
