// A campaign's dives on a pool of threads, then the merge. Each dive is runProject of its own
// project into its own folder, so the pool changes when a dive runs, never what it writes.

#include <algorithm>
#include <atomic>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "io/dive_log.hpp"
#include "pipeline/calibrate.hpp"
#include "project/campaign.hpp"

namespace auvmag::project {
namespace {

// The source dive's fit, on its logs with its settings: its params.json to the byte, whatever
// the order the two dives run in.
pipeline::CalibrationOutcome sourceCalibration(const Campaign& c, const Dive& dive,
                                               const Progress* progress) {
  const Project& source = c.dives[c.diveIndex(dive.calibration_dive)].project;
  pipeline::requireFoms(source.calibration, c.path + ": dive " + dive.calibration_dive);
  const Progress read_progress = stageProgress(progress, 0.0, 0.1);
  const io::DiveLog log = io::readDiveLog(source.logs, source.read, &read_progress);
  if (progress) progress->update(0.1, "calibrating on dive " + dive.calibration_dive);
  pipeline::CalibrationOutcome outcome = pipeline::calibrate(log, source.calibration, progress);
  pipeline::requireAcceptable(outcome, source.calibration,
                              "set \"accept_failed\": true in dive " + dive.calibration_dive +
                                  "'s calibration in " + c.path);
  return outcome;
}

// What the source dive's fit read: its logs and their format.
std::vector<NamedPath> sourceFiles(const Campaign& c, const Dive& dive) {
  const Project& source = c.dives[c.diveIndex(dive.calibration_dive)].project;
  const std::string role = "calibration.from_dive " + dive.calibration_dive + " ";
  std::vector<NamedPath> out;
  for (std::size_t i = 0; i < source.logs.size(); ++i)
    out.push_back({source.logs[i], role + "logs[" + std::to_string(i) + "]"});
  out.push_back({source.read.format, role + "format"});
  return out;
}

// Every dive's share of the whole, summed: each worker sets its own, one report at a time.
// The stage counts the dives done rather than naming one dive's step, which would change
// with every report of the dives running side by side.
class SharedProgress {
 public:
  SharedProgress(const Progress* whole, std::size_t dives, double to)
      : whole_(whole), done_(dives, 0.0), to_(to) {}

  Progress::Callback forDive(std::size_t i) {
    return [this, i](double f, const std::string&) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_[i] = f;
      double sum = 0;
      std::size_t finished = 0;
      for (double d : done_) {
        sum += d;
        finished += d >= 1.0;
      }
      if (!whole_) return;
      whole_->update(
          to_ * sum / static_cast<double>(done_.size()),
          "dives (" + std::to_string(finished) + " of " + std::to_string(done_.size()) + " done)");
    };
  }

 private:
  const Progress* whole_;
  std::mutex mutex_;
  std::vector<double> done_;
  double to_;
};

// A campaign's caller reads a dive's tables, warnings, products, log summary and time span; its
// survey and grid are in its products, and twelve dives of a million samples held through the
// merge would take 3 GB beside it (the run keeps only a summary of the log).
// `v = {}` would keep the capacity (it assigns an empty initializer list).
template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

void releaseSamples(RunReport& r) {
  processing::ProcessedSurvey& s = r.processing.processed.survey;
  release(s.time_s);
  release(s.lat_deg);
  release(s.lon_deg);
  release(s.depth_m);
  for (auto& field : s.fields) release(field);
  release(s.line);
  release(s.flag);
  r.grid = gridding::Grid{};
}

}  // namespace

RunReport runDive(const Campaign& c, std::size_t i, const Progress* progress) {
  if (i >= c.dives.size()) throw Error(c.path + " has no dive " + std::to_string(i + 1));
  const Dive& dive = c.dives[i];
  if (dive.calibration_source != CalibrationSource::FromDive)
    return runProject(dive.project, progress);
  const Progress fit_progress = stageProgress(progress, 0.0, 0.3);
  const pipeline::CalibrationOutcome outcome = sourceCalibration(c, dive, &fit_progress);
  const Progress run_progress = stageProgress(progress, 0.3, 1.0);
  return runProjectCalibrated(dive.project, outcome, sourceFiles(c, dive), &run_progress);
}

CampaignReport runCampaign(const Campaign& c, unsigned threads, const Progress* progress) {
  const std::size_t n = c.dives.size();
  if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t workers = std::min<std::size_t>(threads, n);
  SharedProgress shared(progress, n, 0.8);
  std::vector<std::unique_ptr<Progress>> dive_progress;
  for (std::size_t i = 0; i < n; ++i)
    dive_progress.push_back(std::make_unique<Progress>(shared.forDive(i)));

  CampaignReport report;
  report.dives.resize(n);
  std::vector<std::exception_ptr> errors(n);
  std::atomic<std::size_t> next{0};
  std::atomic<bool> stop{false};
  const auto work = [&] {
    for (std::size_t i = next++; i < n && !stop; i = next++) {
      try {
        report.dives[i] = runDive(c, i, dive_progress[i].get());
        releaseSamples(report.dives[i]);
      } catch (...) {
        errors[i] = std::current_exception();
        // One dive failing (or Cancel) stops the others at their next report.
        stop = true;
        for (auto& p : dive_progress) p->cancel();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t k = 1; k < workers; ++k) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  // The first dive's own error, not the Cancelled it caused in the others.
  std::exception_ptr first_cancel;
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors[i]) continue;
    try {
      std::rethrow_exception(errors[i]);
    } catch (const Cancelled&) {
      if (!first_cancel) first_cancel = errors[i];
    } catch (const UsageError& e) {
      throw UsageError(c.path + ": dive " + c.dives[i].name + ": " + e.what());
    } catch (const std::exception& e) {
      throw Error(c.path + ": dive " + c.dives[i].name + ": " + e.what());
    }
  }
  if (first_cancel) std::rethrow_exception(first_cancel);
  const Progress merge_progress = stageProgress(progress, 0.8, 1.0);
  report.merge = mergeCampaign(c, &merge_progress);
  return report;
}

}  // namespace auvmag::project
