#pragma once
// Progress on stderr for the CLI: a redrawn bar on a terminal, plain lines otherwise (logs, CI).
// SIGINT, SIGTERM and SIGHUP raise the cancel flag of the Progress it owns, so a long verb stops
// cleanly at its next progress check, leaves no half-written output, and exits 128 + the
// signal's number, as a shell reports a process the signal killed.

#include <chrono>
#include <string>

#include "common/progress.hpp"

namespace auvmag::cli {

class TerminalProgress {
 public:
  /// quiet: print nothing (the cancel flag still works).
  explicit TerminalProgress(bool quiet);
  ~TerminalProgress();
  TerminalProgress(const TerminalProgress&) = delete;
  TerminalProgress& operator=(const TerminalProgress&) = delete;

  const Progress& progress() const { return progress_; }
  /// Ends the bar's line on a terminal.
  void finish();

 private:
  void report(double fraction, const std::string& stage);

  Progress progress_;
  bool quiet_;
  bool tty_;
  int last_percent_ = -1;
  std::string last_stage_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_draw_{};
  bool drawn_ = false;
};

/// The signal that cancelled the work (SIGINT, SIGTERM or SIGHUP), 0 when none did.
int cancellingSignal();

}  // namespace auvmag::cli
