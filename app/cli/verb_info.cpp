#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "common/atomic_file.hpp"
#include "common/time.hpp"
#include "io/dive_log.hpp"
#include "read_options.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

struct InfoArgs {
  std::vector<std::string> logs;
  io::ReadOptions read;
  std::string json_path;
};

std::string join(const std::vector<std::string>& items, const char* sep) {
  std::string s;
  for (const auto& item : items) {
    if (!s.empty()) s += sep;
    s += item;
  }
  return s;
}

nlohmann::json summaryJson(const io::DiveLog& log, const io::LogSummary& s) {
  nlohmann::json j;
  j["files"] = log.report.files;
  j["samples"] = s.samples;
  j["rate_Hz"] = s.rate_Hz;
  j["start"] = formatIsoTime(s.start_s, 6);
  j["end"] = formatIsoTime(s.end_s, 6);
  j["duration_s"] = s.end_s - s.start_s;
  j["columns"] = s.columns;
  j["gaps"] = nlohmann::json::array();
  for (const auto& [a, b] : s.gaps)
    j["gaps"].push_back(
        {{"start", formatIsoTime(a, 6)}, {"end", formatIsoTime(b, 6)}, {"duration_s", b - a}});
  if (s.has_bbox) {
    j["bbox"] = {{"lat_min_deg", s.lat_min_deg}, {"lat_max_deg", s.lat_max_deg},
                 {"lon_min_deg", s.lon_min_deg}, {"lon_max_deg", s.lon_max_deg},
                 {"depth_min_m", s.depth_min_m}, {"depth_max_m", s.depth_max_m}};
  }
  j["rows_read"] = log.report.rows_read;
  j["rows_skipped"] = log.report.rows_skipped;
  j["warnings"] = log.report.warnings;
  return j;
}

void printSummary(const io::DiveLog& log, const io::LogSummary& s) {
  std::vector<std::string> names;
  for (const auto& f : log.report.files) names.push_back(std::filesystem::path(f).filename());
  std::printf("files       %s\n", join(names, ", ").c_str());
  std::printf("samples     %zu\n", s.samples);
  std::printf("rate        %.3f Hz\n", s.rate_Hz);
  std::printf("time span   %s to %s (%.3f s)\n", formatIsoTime(s.start_s, 3).c_str(),
              formatIsoTime(s.end_s, 3).c_str(), s.end_s - s.start_s);
  std::printf("columns     %s\n", join(s.columns, ", ").c_str());
  if (s.gaps.empty()) {
    std::printf("gaps        none\n");
  } else {
    std::printf("gaps        %zu\n", s.gaps.size());
    for (const auto& [a, b] : s.gaps)
      std::printf("            %s to %s (%.3f s)\n", formatIsoTime(a, 3).c_str(),
                  formatIsoTime(b, 3).c_str(), b - a);
  }
  if (s.has_bbox) {
    std::printf("lat         %.6f to %.6f deg\n", s.lat_min_deg, s.lat_max_deg);
    std::printf("lon         %.6f to %.6f deg\n", s.lon_min_deg, s.lon_max_deg);
    std::printf("depth       %.2f to %.2f m\n", s.depth_min_m, s.depth_max_m);
  } else {
    std::printf("position    none (lat/lon absent: only --reference column is possible)\n");
  }
  std::printf("rows        %zu read, %zu skipped\n", log.report.rows_read, log.report.rows_skipped);
  for (const auto& w : log.report.warnings) std::printf("warning     %s\n", w.c_str());
}

}  // namespace

Runner addInfoVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<InfoArgs>();
  app.add_option("LOG", args->logs, "Dive log CSV files (docs/spec.md §1)")->required();
  addReadOptions(app, args->read);
  app.add_option("--json", args->json_path, "Also write the summary as JSON to this file");
  return [args, &global] {
    requireDistinctPaths(logInputs(args->logs, args->read), {{args->json_path, "--json"}});
    TerminalProgress bar(global.quiet);
    // What the summary prints, and no more.
    io::ReadOptions read = args->read;
    read.channels = io::channelSet({io::Channel::lat, io::Channel::lon, io::Channel::depth});
    const io::DiveLog log = io::readDiveLog(args->logs, read, &bar.progress());
    bar.finish();
    const io::LogSummary summary = io::summarize(log, args->read.max_gap_s);
    printSummary(log, summary);
    if (!args->json_path.empty()) {
      const std::string text = summaryJson(log, summary).dump(2) + "\n";
      writeFileAtomically(args->json_path, [&](std::ostream& out) { out << text; });
    }
  };
}

}  // namespace auvmag::cli
