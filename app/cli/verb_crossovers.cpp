#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "common/format.hpp"
#include "common/path_guard.hpp"
#include "pipeline/crossovers.hpp"
#include "processing/processed_csv.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

namespace xo = auvmag::crossovers;

struct CrossoversArgs {
  std::string input;
  std::string field = "anomaly";
  std::string summary;
  std::string per_profile;
  std::string out;
};

void printReport(const xo::CrossoverSummary& s,
                 const std::vector<xo::ProfileCrossoverStats>& profiles) {
  std::printf("field        %s\n", s.field.c_str());
  std::printf("crossings    %zu", s.count);
  if (s.skipped_nan > 0) std::printf("  (%zu more skipped: no value there)", s.skipped_nan);
  std::printf("\nstd          %s nT\nmax |diff|   %s nT\nmean         %s nT\n",
              formatFixed(s.std_nT, 3, "-").c_str(), formatFixed(s.max_abs_nT, 3, "-").c_str(),
              formatFixed(s.mean_nT, 3, "-").c_str());
  if (profiles.empty()) return;
  std::printf("\nprofile          n    mean_nT     std_nT     rms_nT\n");
  for (const auto& p : profiles) {
    std::printf("%-12s %5zu %10s %10s %10s\n", p.line.c_str(), p.n,
                formatFixed(p.mean_nT, 3, "-").c_str(), formatFixed(p.std_nT, 3, "-").c_str(),
                formatFixed(p.rms_nT, 3, "-").c_str());
  }
}

}  // namespace

Runner addCrossoversVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CrossoversArgs>();
  app.footer(
      "Finds every crossing of two different profiles of processed.csv (docs/spec.md §4) and "
      "writes one row per crossing (docs/spec.md §5): the field interpolated along each profile "
      "at the crossing point, difference = value_a - value_b, where profile a is the one that "
      "comes first in the file. The default field, anomaly, is levelled per profile, so its "
      "crossover differences measure what the whole chain leaves; tmi_raw, tmi_cal and "
      "tmi_filt compare the stages before levelling. Per profile, n, mean, STD and RMS of the "
      "differences it takes part in are given as seen from that profile (as GMT x2sys_report).");
  app.add_option("PROCESSED", args->input, "processed.csv (docs/spec.md §4)")->required();
  app.add_option("--field", args->field,
                 "Numeric column compared: anomaly, tmi_raw, tmi_cal, tmi_filt, igrf_f, ...")
      ->capture_default_str();
  app.add_option("--summary", args->summary,
                 "JSON to write: field, count, std_nT, max_abs_nT, mean_nT, skipped_nan");
  app.add_option("--per-profile,--per-line", args->per_profile,
                 "CSV to write: line,n,mean_nT,std_nT,rms_nT per profile");
  app.add_option("--out", args->out, "crossovers.csv to write")->required();
  return [args, &global] {
    requireDistinctPaths(
        {{args->input, "PROCESSED"}},
        {{args->out, "--out"}, {args->summary, "--summary"}, {args->per_profile, "--per-profile"}});
    TerminalProgress bar(global.quiet);
    const processing::ProcessedSurvey survey = processing::readProcessedCsv(args->input);
    const pipeline::CrossoverOutcome outcome =
        pipeline::analyseCrossovers(survey, {{args->field}}, &bar.progress());
    bar.finish();
    const pipeline::CrossoverTable& table = outcome.tables.front();
    const xo::CrossoverSummary& summary = table.summary;
    const auto& profiles = table.per_profile;
    printReport(summary, profiles);
    xo::writeCrossoversCsv(args->out, table.result);
    std::printf("\nwrote %s\n", args->out.c_str());
    if (!args->summary.empty()) {
      xo::writeSummaryJson(args->summary, summary);
      std::printf("wrote %s\n", args->summary.c_str());
    }
    if (!args->per_profile.empty()) {
      xo::writePerProfileCsv(args->per_profile, profiles);
      std::printf("wrote %s\n", args->per_profile.c_str());
    }
  };
}

}  // namespace auvmag::cli
