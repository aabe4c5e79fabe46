#include "terminal_progress.hpp"

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <ctime>

namespace auvmag::cli {
namespace {

constexpr int kCancellingSignals[] = {SIGINT, SIGTERM, SIGHUP};

std::atomic<Progress*> g_interruptible{nullptr};
volatile std::sig_atomic_t g_signal = 0;
// Lock-free atomics are what a signal handler may touch.
static_assert(std::atomic<Progress*>::is_always_lock_free &&
              std::atomic<bool>::is_always_lock_free);

volatile std::sig_atomic_t g_first_signal_s = 0;

// clock_gettime is async-signal-safe (POSIX.1-2008), std::chrono is not guaranteed to be.
std::sig_atomic_t monotonicSeconds() {
  timespec now{};
  clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::sig_atomic_t>(now.tv_sec);
}

extern "C" void onCancellingSignal(int signo) {
  if (g_signal != 0) {
    // `timeout` and a shell's job control may deliver one request twice (to the process and
    // to its group): a repeat within 2 s is the same request.
    if (monotonicSeconds() - g_first_signal_s < 2) return;
    // A later signal: the work is not reaching its next progress check; stop at once, as
    // the signal would without a handler (unnamed temporary files vanish with the process).
    std::signal(signo, SIG_DFL);
    std::raise(signo);
    return;
  }
  g_first_signal_s = monotonicSeconds();
  g_signal = signo;
  if (Progress* progress = g_interruptible.load()) progress->cancel();
}

void handleCancellingSignals(void (*handler)(int)) {
  for (const int signo : kCancellingSignals) std::signal(signo, handler);
}

}  // namespace

int cancellingSignal() { return g_signal; }

TerminalProgress::TerminalProgress(bool quiet)
    : progress_([this](double f, const std::string& s) { report(f, s); }),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) != 0) {
  g_interruptible = &progress_;
  handleCancellingSignals(onCancellingSignal);
}

TerminalProgress::~TerminalProgress() {
  finish();
  handleCancellingSignals(SIG_DFL);
  g_interruptible = nullptr;
}

void TerminalProgress::finish() {
  if (drawn_ && tty_) std::fputc('\n', stderr);
  drawn_ = false;
}

void TerminalProgress::report(double fraction, const std::string& stage) {
  if (quiet_) return;
  const int percent = static_cast<int>(fraction * 100.0 + 0.5);
  const auto now = std::chrono::steady_clock::now();
  // Work that ends within a second needs no progress report.
  if (!drawn_ && last_percent_ < 0 && now - start_ < std::chrono::seconds(1)) return;
  if (tty_) {
    // Redraw at most 20 times a second.
    if (percent == last_percent_ && stage == last_stage_) return;
    if (percent != 100 && now - last_draw_ < std::chrono::milliseconds(50)) return;
    constexpr int kWidth = 30;
    const int filled = percent * kWidth / 100;
    std::fprintf(stderr, "\r%-24.24s [%.*s%*s] %3d%%", stage.c_str(), filled,
                 "##############################", kWidth - filled, "", percent);
    std::fflush(stderr);
    drawn_ = true;
  } else {
    // Plain lines: one per stage and per 10 %.
    if (stage == last_stage_ && percent / 10 == last_percent_ / 10) return;
    std::fprintf(stderr, "%s: %d%%\n", stage.c_str(), percent);
  }
  last_percent_ = percent;
  last_stage_ = stage;
  last_draw_ = now;
}

}  // namespace auvmag::cli
