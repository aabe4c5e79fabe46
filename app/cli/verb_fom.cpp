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
      "Candidate calibration manoeuvres: stretches of at most --max-duration seconds over at "
      "most --max-footprint metres where the heading turns --min-turn degrees in one sense "
      "and its samples leave no gap wider than 360 - --min-coverage degrees, or where the "
      "offset-corrected field directions cover --min-sphere-coverage of the sphere "
      "(overlapping windows merged)");
  detect->add_option("LOG", args->logs, "Dive log CSV files (docs/spec.md §1)")->required();
  detect->add_option(
      "--json", args->json_path,
      "Write the candidates as a JSON list (start, end, kind, heading_coverage_deg, ...)");
  detect
      ->add_option("--min-coverage", args->detect.min_coverage_deg,
                   "Heading coverage to reach: 360 less the largest gap between the headings "
                   "visited (degrees)")
      ->capture_default_str()
      ->check(CLI::Range(10.0, 360.0));
  detect
      ->add_option("--min-turn", args->detect.min_turn_deg,
                   "Turn to reach in one sense: range of the unwrapped heading (degrees)")
      ->capture_default_str()
      ->check(CLI::Range(10.0, 36000.0));
  detect
      ->add_option("--min-sphere-coverage", args->detect.min_sphere_coverage,
                   "Or: share of the sphere the offset-corrected field directions cover (0-1)")
      ->capture_default_str()
      ->check(CLI::Range(0.01, 1.0));
  detect
      ->add_option("--max-duration", args->detect.max_duration_s,
                   "Longest window that may meet the criteria (s)")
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
    requireDistinctPaths(logInputs(args->logs, args->read), {{args->json_path, "--json"}});
    TerminalProgress bar(global.quiet);
    // What the detection and the manoeuvres' quality read (their place, attitude and field).
    io::ReadOptions read = args->read;
    read.channels = io::channelSet({io::Channel::lat, io::Channel::lon, io::Channel::depth,
                                    io::Channel::heading, io::Channel::pitch, io::Channel::roll,
                                    io::Channel::mag_x, io::Channel::mag_y, io::Channel::mag_z});
    const io::DiveLog log = io::readDiveLog(args->logs, read, &bar.progress());
    const auto found = cal::detectFoms(log, args->detect, &bar.progress());
    bar.finish();
    std::printf("%zu candidate manoeuvre%s\n", found.size(), found.size() == 1 ? "" : "s");
    if (!found.empty()) {
      std::printf(
          " #  start                     end                       dur_s  kind     heading_deg"
          "  gap_deg  turn_deg  footprint_m  pitch_deg        roll_deg         igrf_nT/m"
          "  sphere_%%\n");
    }
    for (std::size_t i = 0; i < found.size(); ++i) {
      const auto& q = found[i];
      std::printf(
          "%2zu  %s  %s  %5.0f  %-7s  %11.0f  %7.0f  %8.0f  %11s  %-15s  %-15s  %9s  %7.1f\n",
          i + 1, formatIsoTime(q.interval.start_s, 3).c_str(),
          formatIsoTime(q.interval.end_s, 3).c_str(), q.duration_s, cal::fomKindName(q.kind),
          q.heading_coverage_deg, q.heading_gap_deg, q.heading_turn_deg,
          q.has_position ? formatFixed(q.footprint_m, 0, "-").c_str() : "-",
          (formatFixed(q.pitch_min_deg, 1, "-") + " to " + formatFixed(q.pitch_max_deg, 1, "-"))
              .c_str(),
          (formatFixed(q.roll_min_deg, 1, "-") + " to " + formatFixed(q.roll_max_deg, 1, "-"))
              .c_str(),
          formatFixed(q.igrf_gradient_nT_per_m, 4, "-").c_str(), 100.0 * q.sphere_coverage);
    }
    if (!found.empty() && found.front().heading_source == "mag_xy") {
      const cal::OffsetMethod method = cal::estimateFieldOffset(log).method;
      if (method == cal::OffsetMethod::None) {
        std::printf(
            "(no heading column: headings from the raw mag_x/mag_y, offset undetermined)\n");
      } else {
        std::printf(
            "(no heading column: headings from mag_x/mag_y less the log's offset, a %s fit)\n",
            cal::offsetMethodName(method));
      }
    }
    if (!args->json_path.empty()) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& q : found) {
        nlohmann::json j = nlohmann::json::parse(cal::fomQualityJsonText(q));
        j["kind"] = cal::fomKindName(q.kind);
        j["heading_gap_deg"] = q.heading_gap_deg;
        j["heading_turn_deg"] = q.heading_turn_deg;
        list.push_back(std::move(j));
      }
      const std::string text = list.dump(2) + "\n";
      writeFileAtomically(args->json_path, [&](std::ostream& out) { out << text; });
    }
  };
}

}  // namespace auvmag::cli
