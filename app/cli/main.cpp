// auvmag: the command line over auvmag::core. One program, one verb per step of the chain
// (docs/spec.md §2). Exit status: 0 success, 1 bad data or failed work, 2 usage error, 128 + the
// signal's number when SIGINT, SIGTERM or SIGHUP cancelled the work.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "common/error.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

int main(int argc, char** argv) {
  CLI::App app{"auvmag " AUVMAG_VERSION
               " - AUV magnetometer calibration and magnetic anomaly mapping",
               "auvmag"};
  app.set_version_flag("--version", "auvmag " AUVMAG_VERSION);
  app.require_subcommand(1);
  app.fallthrough();

  auvmag::cli::GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, "No progress output on stderr");

  struct Verb {
    CLI::App* command;
    auvmag::cli::Runner run;
  };
  std::vector<Verb> verbs;
  auto add = [&](const char* name, const char* description, auto factory) {
    CLI::App* sub = app.add_subcommand(name, description);
    verbs.push_back({sub, factory(*sub, global)});
  };
  add("info", "Sample count, rate, time span, columns, gaps and bounding box of a dive log",
      auvmag::cli::addInfoVerb);
  add("igrf", "IGRF-14 field at a place and time: north east down total (nT)",
      auvmag::cli::addIgrfVerb);
  add("simulate", "Synthetic AUV dive with known truth (log.csv, truth.json, truth.csv)",
      auvmag::cli::addSimulateVerb);
  add("fom", "Calibration manoeuvres: `fom detect` finds candidates in a dive log",
      auvmag::cli::addFomVerb);
  add("calibrate", "Fits the 9-parameter scalar calibration on manoeuvres and writes params.json",
      auvmag::cli::addCalibrateVerb);
  add("process", "Applies the calibration, low-passes, finds profiles and writes processed.csv",
      auvmag::cli::addProcessVerb);
  add("crossovers", "Crossover differences of a field between profiles and their statistics",
      auvmag::cli::addCrossoversVerb);
  add("level", "Tie-line levelling from the crossovers: anomaly_lev and per-profile corrections",
      auvmag::cli::addLevelVerb);
  add("grid", "Grids a field of processed.csv to a GeoTIFF (and a GeoPackage of the tracks)",
      auvmag::cli::addGridVerb);
  add("targets", "Target list from processed.csv: analytic-signal picks, dipole fits, cables",
      auvmag::cli::addTargetsVerb);
  add("continue", "Upward continuation of a GeoTIFF grid by a height (FFT)",
      auvmag::cli::addContinueVerb);
  add("transform", "Grid transforms: reduction to the pole, derivatives, analytic signal, tilt",
      auvmag::cli::addTransformVerb);
  add("run", "The whole chain from a project file: calibrate, process, crossovers, grid",
      auvmag::cli::addRunVerb);
  add("report", "The client QA report (PDF) of a project: runs its chain, then draws the pages",
      auvmag::cli::addReportVerb);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    for (const Verb& verb : verbs) {
      if (verb.command->parsed()) verb.run();
    }
  } catch (const auvmag::Cancelled&) {
    std::fprintf(stderr, "auvmag: cancelled; no output was written\n");
    const int signal = auvmag::cli::cancellingSignal();
    return signal != 0 ? 128 + signal : 1;
  } catch (const auvmag::UsageError& e) {
    std::fprintf(stderr, "auvmag: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvmag: error: %s\n", e.what());
    return 1;
  }
  return 0;
}
