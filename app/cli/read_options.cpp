#include "read_options.hpp"

#include <CLI/CLI.hpp>

namespace auvmag::cli {

void addReadOptions(CLI::App& app, io::ReadOptions& options) {
  app.add_option("--format", options.format,
                 "Format file (JSON) mapping this layout's columns to auvmag's");
  app.add_option("--max-gap", options.max_gap_s,
                 "Longest gap (s) in a secondary stream bridged by interpolation")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--max-field", options.max_field_nT,
                 "Largest plausible |component| of the magnetometer and f_ref (nT); rows beyond "
                 "are skipped")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  app.add_option("--max-skipped", options.max_skipped_pct,
                 "Share of a file's rows (%) that may be skipped before the log is refused")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0));
  app.add_flag("--strict", options.strict,
               "Refuse the log at the first bad row instead of skipping and counting it");
}

std::vector<NamedPath> logInputs(const std::vector<std::string>& logs,
                                 const io::ReadOptions& options) {
  std::vector<NamedPath> in;
  for (const auto& log : logs) in.push_back({log, "LOG"});
  in.push_back({options.format, "--format"});
  return in;
}

}  // namespace auvmag::cli
