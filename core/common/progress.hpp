#pragma once
// Progress and cancellation token handed to long-running core functions (in the manner of
// QGIS's QgsFeedback). The same function serves the CLI (progress bar on stderr) and the
// workstation (a worker thread forwarding to a QProgressBar; Cancel sets the flag).

#include <atomic>
#include <functional>
#include <string>

namespace auvmag {

class Progress {
 public:
  /// fraction in [0, 1]; stage is a short human-readable name of the current step.
  using Callback = std::function<void(double fraction, const std::string& stage)>;

  Progress() = default;
  explicit Progress(Callback callback) : callback_(std::move(callback)) {}

  /// Reports progress and throws Cancelled if cancel() was called (from any thread).
  void update(double fraction, const std::string& stage) const;

  /// Safe to call from any thread.
  void cancel() { cancelled_.store(true, std::memory_order_relaxed); }
  bool isCancelled() const { return cancelled_.load(std::memory_order_relaxed); }
  /// Throws Cancelled if cancel() was called.
  void checkCancelled() const;

 private:
  Callback callback_;
  std::atomic<bool> cancelled_{false};
};

/// A Progress for one stage of a longer job: its fractions map onto [from, to] of `whole`
/// (null: reports nowhere). `whole` must outlive it; cancelling `whole` stops the stage at its
/// next update(), which throws Cancelled.
Progress stageProgress(const Progress* whole, double from, double to);

}  // namespace auvmag
