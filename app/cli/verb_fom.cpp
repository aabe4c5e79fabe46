#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/fom_detect.hpp"
#include "calibration/params_json.hpp"
#include "common/atomic_file.hpp"
#include "common/format.hpp"
#include "common/time.hpp"
#include "io/dive_log.hpp"
#include "read_options.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

namespace cal = auvmag::calibration;

struct FomArgs {
  std::vector<std::string> logs;
  io::ReadOptions read;
  cal::DetectOptions detect;
  std::string json_path;
};

}  // namespace

Runner addFomVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<FomArgs>();
  app.require_subcommand(1);
  CLI::App* detect = app.add_subcommand(
      "detect",
      "Candidate calibration manoeuvres: stretches where the heading covers at least "
      "--min-coverage degrees within --max-duration seconds over at most --max-footprint "
      "metres (overlapping windows merged)");
  detect->add_option("LOG", args->logs, "Dive log CSV files (docs/spec.md §1)")->required();
  detect->add_option("--json", args->json_path,
                     "Write the candidates as a JSON list (start, end, heading_coverage_deg, ...)");
  detect
      ->add_option("--min-coverage", args->detect.min_coverage_deg,
                   "Heading coverage to reach (degrees, 10-degree bins)")
      ->capture_default_str()
      ->check(CLI::Range(10.0, 360.0));
  detect
      ->add_option("--max-duration", args->detect.max_duration_s,
                   "Longest window that may reach the coverage (s)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  detect
      ->add_option("--max-footprint", args->detect.max_footprint_m,
                   "Largest footprint (diagonal of the track's box, m)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  detect->add_option("--step", args->detect.step_s, "Spacing of the windows' starts (s)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  detect
      ->add_option("--merge-gap", args->detect.merge_gap_s,
                   "Candidates this close (s) that fit the footprint together are one manoeuvre")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  addReadOptions(*detect, args->read);
  return [args, detect, &global] {
    if (!detect->parsed()) return;
    TerminalProgress bar(global.quiet);
    const io::DiveLog log = io::readDiveLog(args->logs, args->read, &bar.progress());
    const auto found = cal::detectFoms(log, args->detect, &bar.progress());
    bar.finish();
    std::printf("%zu candidate manoeuvre%s\n", found.size(), found.size() == 1 ? "" : "s");
    if (!found.empty()) {
      std::printf(
          " #  start                     end                       dur_s  heading_deg"
          "  footprint_m  pitch_deg        roll_deg         igrf_nT/m  sphere_%%\n");
    }
    for (std::size_t i = 0; i < found.size(); ++i) {
      const auto& q = found[i];
      std::printf(
          "%2zu  %s  %s  %5.0f  %11.0f  %11s  %-15s  %-15s  %9s  %7.1f\n", i + 1,
          formatIsoTime(q.interval.start_s, 3).c_str(), formatIsoTime(q.interval.end_s, 3).c_str(),
          q.duration_s, q.heading_coverage_deg,
          q.has_position ? formatFixed(q.footprint_m, 0, "-").c_str() : "-",
          (formatFixed(q.pitch_min_deg, 1, "-") + " to " + formatFixed(q.pitch_max_deg, 1, "-"))
              .c_str(),
          (formatFixed(q.roll_min_deg, 1, "-") + " to " + formatFixed(q.roll_max_deg, 1, "-"))
              .c_str(),
          formatFixed(q.igrf_gradient_nT_per_m, 4, "-").c_str(), 100.0 * q.sphere_coverage);
    }
    if (!found.empty() && found.front().heading_source == "mag_xy") {
      std::printf("(no heading column: coverage from the direction of mag_x/mag_y)\n");
    }
    if (!args->json_path.empty()) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& q : found) list.push_back(nlohmann::json::parse(cal::fomQualityJsonText(q)));
      const std::string text = list.dump(2) + "\n";
      writeFileAtomically(args->json_path, [&](std::ostream& out) { out << text; });
    }
  };
}

}  // namespace auvmag::cli
