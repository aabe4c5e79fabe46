#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>

#include "common/time.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

struct SimulateArgs {
  std::string preset;
  std::uint64_t seed = 1;
  std::string out;
  std::optional<int> lines, tie_lines;
  std::optional<double> line_length_m, line_spacing_m;
  std::optional<double> altitude_m, wreck_nT;
  std::optional<double> lat_deg, lon_deg;
  std::string start;
  bool f_ref = false;
  bool no_attitude = false;
};

}  // namespace

Runner addSimulateVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<SimulateArgs>();
  app.add_option("--preset", args->preset, "Vehicle, rate and calibration manoeuvre")
      ->required()
      ->check(CLI::IsMember(simulation::presetNames()));
  app.add_option("--seed", args->seed, "Seed of the noise (same seed, same files)")
      ->capture_default_str();
  app.add_option("--out", args->out, "Folder for log.csv, truth.json and truth.csv")->required();
  app.add_option("--lines", args->lines, "Number of survey lines (preset: 8-10)")
      ->check(CLI::Range(1, 100000));
  app.add_option("--line-length", args->line_length_m, "Length of each survey line, metres")
      ->check(CLI::Range(10.0, 1e6));
  app.add_option("--line-spacing", args->line_spacing_m, "Distance between survey lines, metres")
      ->check(CLI::Range(1.0, 1e5));
  app.add_option("--tie-lines", args->tie_lines, "Number of tie lines across the survey lines")
      ->check(CLI::Range(0, 100000));
  app.add_option("--altitude", args->altitude_m,
                 "Altitude above the seabed on lines, ties and turns, metres (default 3; the "
                 "seabed is lowered by the difference)")
      ->check(CLI::Range(0.5, 1000.0));
  app.add_option("--wreck-nT", args->wreck_nT,
                 "Peak of the wreck's anomaly at the survey altitude, nT (its moment scaled)")
      ->check(CLI::Range(0.1, 1e6));
  app.add_option("--lat", args->lat_deg, "Latitude of the start point, degrees (default 43.05)")
      ->check(CLI::Range(-85.0, 85.0));
  app.add_option("--lon", args->lon_deg, "Longitude of the start point, degrees (default 5.95)")
      ->check(CLI::Range(-360.0, 360.0));
  app.add_option("--start", args->start,
                 "UTC time of the first sample, ISO 8601 (default 2024-05-01T09:00:00Z)")
      ->check(CLI::Validator(
          [](std::string& text) {
            return parseIsoTime(text) ? std::string()
                                      : "'" + text + "' is not an ISO 8601 UTC time";
          },
          "ISO8601"));
  app.add_flag("--f-ref", args->f_ref,
               "Add an f_ref column: the true total field as a scalar reference would read it");
  app.add_flag("--no-attitude", args->no_attitude,
               "Leave out the heading, pitch and roll columns (a magnetometer logged alone)");
  app.footer(
      "Example (a day-long dive of ~750,000 samples):\n"
      "  auvmag simulate --preset nemosens --seed 7 --lines 60 --line-length 1700 "
      "--tie-lines 6 --out dive");
  return [args, &global] {
    simulation::SimulationConfig config = simulation::preset(args->preset);
    if (args->lines) config.survey.lines = *args->lines;
    if (args->tie_lines) config.survey.tie_lines = *args->tie_lines;
    if (args->line_length_m) config.survey.line_length_m = *args->line_length_m;
    if (args->line_spacing_m) config.survey.line_spacing_m = *args->line_spacing_m;
    if (args->altitude_m) simulation::setSurveyAltitude(config, *args->altitude_m);
    if (args->wreck_nT) simulation::scaleWreckPeak(config, *args->wreck_nT);
    if (args->lat_deg) config.origin_lat_deg = *args->lat_deg;
    if (args->lon_deg) config.origin_lon_deg = *args->lon_deg;
    if (!args->start.empty()) config.start_s = *parseIsoTime(args->start);
    config.scalar_reference.enabled = args->f_ref;
    config.attitude_columns = !args->no_attitude;

    TerminalProgress bar(global.quiet);
    const simulation::SimulatedDive dive =
        simulation::simulate(config, args->seed, &bar.progress());
    simulation::writeSimulation(dive, args->out, &bar.progress());
    bar.finish();
    const auto& t = dive.truth;
    std::printf("wrote %s: %zu samples at %.0f Hz, %s to %s\n", args->out.c_str(), dive.log.size(),
                config.sample_rate_Hz, formatIsoTime(dive.log.time_s.front(), 3).c_str(),
                formatIsoTime(dive.log.time_s.back(), 3).c_str());
    for (const auto& f : t.foms)
      std::printf("manoeuvre   %s %s/%s\n", f.kind.c_str(), formatIsoTime(f.start_s, 3).c_str(),
                  formatIsoTime(f.end_s, 3).c_str());
    std::printf("profiles    %zu (%d lines, %d ties)\n", t.lines.size(), config.survey.lines,
                config.survey.tie_lines);
    std::printf("noise floor %.3f nT\n", t.noise_floor_nT);
  };
}

}  // namespace auvmag::cli
