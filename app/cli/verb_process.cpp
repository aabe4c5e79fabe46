#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "calibration/params_json.hpp"
#include "cleaning/summary.hpp"
#include "common/error.hpp"
#include "io/dive_log.hpp"
#include "pipeline/process.hpp"
#include "project/cleaning_json.hpp"
#include "read_options.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

struct ProcessArgs {
  std::vector<std::string> logs;
  io::ReadOptions read;
  std::string params;
  pipeline::ProcessSettings settings;
  std::string out;
  std::string cleaning;  ///< --cleaning FILE
  double despike_threshold_nT = 0;
  int despike_width = cleaning::DespikeSettings{}.width_samples;
  std::string lag;  ///< --lag S | estimate
};

// --cleaning first, then the single options on top of it: --despike-threshold adds (or
// replaces) the tmi_cal entry, --lag replaces the lag.
void applyCleaningOptions(const CLI::App& app, ProcessArgs& a) {
  cleaning::CleaningSettings& c = a.settings.options.cleaning;
  if (!a.cleaning.empty()) c = project::readCleaningFile(a.cleaning);
  if (app.count("--despike-threshold") > 0) {
    cleaning::DespikeSettings d;
    d.threshold_nT = a.despike_threshold_nT;
    d.width_samples = a.despike_width;
    c.despike.erase(std::remove_if(c.despike.begin(), c.despike.end(),
                                   [](const auto& e) { return e.channel == "tmi_cal"; }),
                    c.despike.end());
    c.despike.push_back(d);
  } else if (app.count("--despike-width") > 0) {
    throw UsageError("--despike-width needs --despike-threshold");
  }
  if (a.lag.empty()) return;
  if (a.lag == "estimate") {
    c.lag.mode = cleaning::LagMode::Estimate;
    return;
  }
  try {
    std::size_t used = 0;
    c.lag.lag_s = std::stod(a.lag, &used);
    if (used != a.lag.size() || !(std::abs(c.lag.lag_s) <= 60)) throw std::invalid_argument("");
  } catch (const std::exception&) {
    throw UsageError("--lag: expected seconds (-60 to 60) or \"estimate\", not \"" + a.lag + "\"");
  }
  c.lag.mode = cleaning::LagMode::Fixed;
}

double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

Runner addProcessVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ProcessArgs>();
  app.footer(
      "Applies params.json's calibration to every sample (tmi_cal), adds the IGRF-14 total "
      "field (igrf_f), low-passes tmi_cal with a zero-phase Butterworth (tmi_filt; segments "
      "split at time gaps and NaN), takes the profiles from the log's line column or finds "
      "them as straight runs of steady course, and writes anomaly = tmi_filt - igrf_f - the "
      "profile's median of the same (docs/spec.md §4). --base-station subtracts an IAGA-2002 "
      "observatory's variation about its mean (column base_var).");
  app.add_option("LOG", args->logs, "Dive log CSV files (docs/spec.md §1)")->required();
  app.add_option("--params", args->params, "params.json from `auvmag calibrate`")->required();
  processing::ProcessOptions& process_options = args->settings.options;
  app.add_option("--lowpass", process_options.filter.lowpass_Hz, "Low-pass cutoff (Hz)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--order", process_options.filter.order,
                 "Butterworth order (the forward-backward pass doubles it)")
      ->capture_default_str()
      ->check(CLI::Range(1, 20));
  app.add_option("--base-station", args->settings.base_station,
                 "IAGA-2002 file of a base station for the external-field correction");
  app.add_flag("--detect-profiles", process_options.detect_profiles,
               "Find profiles from the track even when the log has a line column");
  app.add_option("--cleaning", args->cleaning,
                 "JSON file with a cleaning object, as project.json's \"cleaning\" key "
                 "(docs/spec.md §4.3)")
      ->check(CLI::ExistingFile);
  app.add_option("--despike-threshold", args->despike_threshold_nT,
                 "Despike tmi_cal: threshold on the non-linear residual (nT)")
      ->check(CLI::PositiveNumber);
  app.add_option("--despike-width", args->despike_width,
                 "Longest spike in samples (with --despike-threshold)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000));
  app.add_option("--lag", args->lag,
                 "Magnetometer lag behind the navigation: seconds, or \"estimate\" from "
                 "opposite-direction neighbouring lines");
  addReadOptions(app, args->read);
  app.add_option("--out", args->out, "processed.csv to write")->required();
  return [args, &global, &app] {
    std::vector<NamedPath> inputs = logInputs(args->logs, args->read);
    inputs.push_back({args->params, "--params"});
    inputs.push_back({args->settings.base_station, "--base-station"});
    inputs.push_back({args->cleaning, "--cleaning"});
    requireDistinctPaths(inputs, {{args->out, "--out"}});
    if (app.count("--lowpass") > 0) args->settings.options.filter.lowpass_origin = "--lowpass";
    applyCleaningOptions(app, *args);
    const processing::ProcessOptions& options = args->settings.options;
    const auto t_start = std::chrono::steady_clock::now();
    const calibration::CalibrationParams params = calibration::readParamsJson(args->params);
    TerminalProgress bar(global.quiet);
    auto t0 = std::chrono::steady_clock::now();
    args->read.channels = processing::processChannels(options);
    io::DiveLog log = io::readDiveLog(args->logs, args->read, &bar.progress());
    const double read_s = seconds(t0);
    const std::vector<std::string> log_warnings = std::move(log.report.warnings);
    // Given away: the survey takes the log's columns instead of copying them.
    const pipeline::ProcessOutcome outcome = pipeline::process(
        std::move(log), params, args->settings, &bar.progress(), pipeline::ProcessViews::Skipped);
    const processing::ProcessResult& result = outcome.processed;
    t0 = std::chrono::steady_clock::now();
    processing::writeProcessedCsv(args->out, result.survey);
    const double write_s = seconds(t0);
    bar.finish();
    for (const auto& w : log_warnings) std::fprintf(stderr, "log: %s\n", w.c_str());

    const auto& r = result.report;
    const auto& f = r.filter;
    std::printf("samples     %zu at %.2f Hz\n", r.samples, f.sample_rate_Hz);
    std::printf("profiles    %zu (%s), %zu samples on them\n", r.profiles,
                r.profiles_from_log ? "from the log's line column" : "found from the track",
                r.samples_on_profiles);
    std::printf(
        "filter      Butterworth order %d (x2 forward-backward), cutoff %.3f Hz, "
        "%zu segments, %zu filtered\n",
        options.filter.order, options.filter.lowpass_Hz, f.segments, f.filtered_segments);
    if (!args->settings.base_station.empty()) {
      const processing::BaseStationSeries& base = outcome.base_station;
      std::printf("base        %s (%s), %zu records\n", base.station.c_str(),
                  base.components.c_str(), base.time_s.size());
    }
    const auto cleaning_lines = cleaning::cleaningSummary(options.cleaning, r.cleaning);
    for (std::size_t k = 0; k < cleaning_lines.size(); ++k)
      std::printf("%-12s%s\n", k == 0 ? "cleaning" : "", cleaning_lines[k].c_str());
    std::printf("timing      read %.2f s", read_s);
    for (const auto& [stage, s] : r.stage_s) std::printf(", %s %.2f s", stage.c_str(), s);
    std::printf(", write %.2f s, total %.2f s\n", write_s, seconds(t_start));
    if (!r.warnings.empty()) std::printf("warnings\n");
    for (const auto& w : r.warnings) std::printf("  - %s\n", w.c_str());
    std::printf("wrote %s\n", args->out.c_str());
  };
}

}  // namespace auvmag::cli
