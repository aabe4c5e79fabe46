#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>
#include <string>

#include "common/format.hpp"
#include "common/path_guard.hpp"
#include "levelling/levelling.hpp"
#include "pipeline/level.hpp"
#include "processing/processed_csv.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

struct LevelArgs {
  std::string input;
  std::string model = "constant";
  std::string hold_profile;
  std::string out;
  std::string corrections;
};

void printStd(const char* label, const crossovers::CrossoverSummary& s) {
  std::printf("%-34s %6zu crossings  STD %s nT  max |diff| %s nT\n", label, s.count,
              formatFixed(s.std_nT, 3, "-").c_str(), formatFixed(s.max_abs_nT, 3, "-").c_str());
}

}  // namespace

Runner addLevelVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<LevelArgs>();
  app.footer(
      "Tie-line levelling (docs/spec.md §5.5): from the crossings of two profiles, one "
      "correction per profile by least squares, as GMT x2sys_solve -Ec (constant) or -Et "
      "(drift: offset + rate x (t - t0), t0 the profile's first sample). The levelled field is "
      "tmi_filt - igrf_f - base_var (before the per-profile median); levelled.csv is "
      "processed.csv with anomaly_lev = that field - the profile's correction. The level is "
      "fixed by the offsets summing to 0, or by --hold-profile. Profiles joined to the others "
      "by no crossing are left unlevelled, with a warning.");
  app.add_option("PROCESSED", args->input, "processed.csv (docs/spec.md §4)")->required();
  app.add_option("--model", args->model, "constant or drift")
      ->check(CLI::IsMember({"constant", "drift"}))
      ->capture_default_str();
  app.add_option("--hold-profile", args->hold_profile,
                 "Profile held at 0 (offset and drift) instead of the mean of the offsets");
  app.add_option("--out", args->out, "levelled.csv to write: processed.csv plus anomaly_lev")
      ->required();
  app.add_option("--corrections", args->corrections,
                 "CSV to write: line,offset_nT,drift_nT_per_s,t0,crossings");
  return [args, &global] {
    requireDistinctPaths({{args->input, "PROCESSED"}},
                         {{args->out, "--out"}, {args->corrections, "--corrections"}});
    TerminalProgress bar(global.quiet);
    processing::ProcessedSurvey survey = processing::readProcessedCsv(args->input);
    pipeline::LevellingSettings settings;
    settings.enabled = true;
    settings.options = {levelling::parseModel(args->model), args->hold_profile};
    const pipeline::LevelOutcome lev = pipeline::level(survey, settings, &bar.progress());
    const pipeline::CrossoverOutcome after =
        pipeline::analyseCrossovers(survey, {{"tmi_filt", "anomaly", levelling::kLevelledField}});
    bar.finish();
    printStd("before (tmi_filt - igrf_f - base_var)", lev.result.before);
    printStd("after  (anomaly_lev)", lev.result.after);
    for (const auto& w : lev.result.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
    for (const auto& w : pipeline::levellingWarnings(after, &lev))
      std::fprintf(stderr, "warning: %s\n", w.c_str());
    processing::writeProcessedCsv(args->out, survey);
    std::printf("wrote %s\n", args->out.c_str());
    if (!args->corrections.empty()) {
      levelling::writeCorrectionsCsv(args->corrections, lev.result);
      std::printf("wrote %s\n", args->corrections.c_str());
    }
  };
}

}  // namespace auvmag::cli
