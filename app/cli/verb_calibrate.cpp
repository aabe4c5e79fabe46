#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "calibration/fom.hpp"
#include "calibration/olsen9_units.hpp"
#include "common/atomic_file.hpp"
#include "common/format.hpp"
#include "common/time.hpp"
#include "io/dive_log.hpp"
#include "pipeline/calibrate.hpp"
#include "read_options.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

namespace cal = auvmag::calibration;

struct CalibrateArgs {
  std::vector<std::string> logs;
  io::ReadOptions read;
  std::vector<std::string> foms;
  pipeline::CalibrationSettings settings;
  std::string out;
};

void printQuality(const std::vector<cal::FomQuality>& quality) {
  std::printf(
      "FoM quality  duration_s  heading_deg  footprint_m  pitch_deg        roll_deg"
      "         igrf_nT/m  sphere_%%\n");
  for (std::size_t i = 0; i < quality.size(); ++i) {
    const auto& q = quality[i];
    std::printf(
        "%4zu         %10.1f  %11.0f  %11s  %-15s  %-15s  %9s  %7.1f\n", i + 1, q.duration_s,
        q.heading_coverage_deg, q.has_position ? formatFixed(q.footprint_m, 0, "-").c_str() : "-",
        (formatFixed(q.pitch_min_deg, 1, "-") + " to " + formatFixed(q.pitch_max_deg, 1, "-"))
            .c_str(),
        (formatFixed(q.roll_min_deg, 1, "-") + " to " + formatFixed(q.roll_max_deg, 1, "-"))
            .c_str(),
        formatFixed(q.igrf_gradient_nT_per_m, 4, "-").c_str(), 100.0 * q.sphere_coverage);
  }
  std::printf("\n");
}

void printReport(const cal::MultiFomResult& r, const std::vector<cal::TimeInterval>& intervals,
                 cal::Reference reference) {
  std::printf("reference   %s\n", cal::referenceName(reference).c_str());
  std::printf("solution    %s%s\n", cal::solutionName(r).c_str(),
              r.solution == cal::Solution::Joint && r.per_fom.size() > 1
                  ? (" over " + std::to_string(r.used_foms.size()) + " FoMs").c_str()
                  : "");
  std::printf(
      "\n FoM  start                     end                       samples"
      "  std raw -> cal (nT)   p2p raw -> cal (nT)  heading effect removed %%\n");
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    const cal::ResidualStats& s = r.final_stats[i];
    std::printf("%4zu  %s  %s  %7zu  %8.2f -> %7.2f   %8.1f -> %7.1f  %5s%s\n", i + 1,
                formatIsoTime(intervals[i].start_s, 3).c_str(),
                formatIsoTime(intervals[i].end_s, 3).c_str(), s.samples, s.std_raw_nT, s.std_cal_nT,
                s.p2p_raw_nT, s.p2p_cal_nT,
                formatFixed(s.heading_effect_removed_pct, 1, "-").c_str(),
                r.per_fom[i].flagged ? "  (flagged)" : "");
  }
  const cal::FitResult& f = r.final_fit;
  std::printf("\nparameters (± one sigma)%s\n", r.per_fom.size() > 1 ? "      per FoM:" : "");
  for (int k = 0; k < 9; ++k) {
    std::printf("  %-3s %12.6f ± %-10.6f %-3s", cal::Olsen9::kNames[k],
                cal::displayValue(f.params, k), cal::displayValue(f.sigma, k), cal::displayUnit(k));
    if (r.per_fom.size() > 1) {
      for (const auto& pf : r.per_fom) std::printf(" %12.6f", cal::displayValue(pf.fit.params, k));
    }
    std::printf("%s\n", f.observability.held[k] ? "  (held)" : "");
  }
  std::printf("  %s\n", f.briefReport().c_str());
  if (r.per_fom.size() > 1) {
    std::printf(
        "\ncross-validation: STD (nT) of F_cal - F_ref, row = calibrated on, column = "
        "applied to\n");
    for (int i = 0; i < r.cross_std_nT.rows(); ++i) {
      std::printf("  FoM %-3d", i + 1);
      for (int j = 0; j < r.cross_std_nT.cols(); ++j) std::printf(" %9.2f", r.cross_std_nT(i, j));
      std::printf("%s\n", i == r.selected ? "  <- best on the others" : "");
    }
  }
  std::vector<std::string> warnings = f.warnings;
  warnings.insert(warnings.end(), r.warnings.begin(), r.warnings.end());
  if (!warnings.empty()) std::printf("\nwarnings\n");
  for (const auto& w : warnings) std::printf("  - %s\n", w.c_str());
}

}  // namespace

Runner addCalibrateVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CalibrateArgs>();
  app.footer(
      "Fits the 9-parameter scalar calibration (docs/spec.md §3: S, u, O of Olsen et al. 2003) on "
      "the named manoeuvres against the IGRF-14 or the log's f_ref column, and writes "
      "params.json.\nStrategies with several --fom: 'joint' (default) fits all FoMs not "
      "flagged as inconsistent together; 'best' takes the FoM whose own fit gives the lowest "
      "mean STD on the other FoMs. Each FoM's own fit, the cross-validation matrix and the "
      "selected FoM are always written (per_fom, cross_validation, selected).\nThe verdict "
      "(docs/spec.md §3.7) is good, poor or failed; on failed nothing is written and the exit "
      "status is 1, unless --accept-failed.");
  app.add_option("LOG", args->logs, "Dive log CSV files (docs/spec.md §1)")->required();
  app.add_option("--fom", args->foms,
                 "Calibration manoeuvre START/END (ISO 8601 UTC); repeat for several")
      ->required()
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  pipeline::CalibrationSettings& s = args->settings;
  app.add_option("--reference", s.reference,
                 "Reference total field: igrf (IGRF-14 at lat/lon/-depth/time) or column (f_ref)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, cal::Reference>{
          {"igrf", cal::Reference::Igrf}, {"column", cal::Reference::Column}}))
      ->default_str("igrf");
  app.add_option("--loss", s.fit.loss, "Robust loss: none or huber")
      ->transform(CLI::CheckedTransformer(std::map<std::string, cal::RobustLoss>{
          {"none", cal::RobustLoss::None}, {"huber", cal::RobustLoss::Huber}}))
      ->default_str("none");
  app.add_option("--huber-nT", s.fit.huber_nT, "Huber scale (nT): larger residuals count linearly")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--offset-limit-factor", s.fit.offset_limit_factor,
                 "Offsets up to this many times the largest reference field are plausible")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--poor-noise-factor", s.fit.poor_noise_factor,
                 "Verdict: a residual RMS above this many times the sensor noise is poor")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_flag("--accept-failed", s.accept_failed,
               "Write params.json even when the verdict is failed (exit status 0)");
  app.add_option("--strategy", s.strategy, "With several FoMs: joint or best (see above)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, cal::Strategy>{
          {"joint", cal::Strategy::Joint}, {"best", cal::Strategy::Best}}))
      ->default_str("joint");
  addReadOptions(app, args->read);
  app.add_option("--out", args->out, "params.json to write")->required();
  return [args, &global] {
    requireDistinctPaths(logInputs(args->logs, args->read), {{args->out, "--out"}});
    pipeline::CalibrationSettings settings = args->settings;
    for (const auto& text : args->foms) settings.foms.push_back(cal::parseInterval(text));

    TerminalProgress bar(global.quiet);
    // Every channel and every row, though the fit uses fewer: a row the whole read skips (a
    // temp that is no number) must be skipped here too, or run would fit other samples; and
    // the FoM quality is measured against the whole log's offset (estimateFieldOffset).
    const io::DiveLog log = io::readDiveLog(args->logs, args->read, &bar.progress());
    const pipeline::CalibrationOutcome outcome =
        pipeline::calibrate(log, settings, &bar.progress());
    bar.finish();
    for (const auto& w : log.report.warnings) std::fprintf(stderr, "log: %s\n", w.c_str());
    printQuality(outcome.quality);
    printReport(outcome.result, outcome.foms, outcome.reference);
    std::printf("\n%s\n", pipeline::verdictText(outcome.result.final_fit.quality).c_str());
    pipeline::requireAcceptable(outcome, settings, "pass --accept-failed");
    writeFileAtomically(args->out, [&](std::ostream& o) { o << outcome.params_json_text; });
    std::printf("\nwrote %s\n", args->out.c_str());
  };
}

}  // namespace auvmag::cli
