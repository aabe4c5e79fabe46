#include "calibration/fom_detect.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <limits>

#include "calibration/fit.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

namespace auvmag::calibration {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr int kCells = Observability::kSphereCells;

// What one sample adds to a window; −1 and NaN where unknown.
struct SampleDirection {
  int heading_bin = -1;    ///< 1° bin of coverageHeading
  double held_deg = kNaN;  ///< unwrapped, followed through the play (followWithPlay_deg)
  int sphere_cell = -1;    ///< the equal-area cell of directionCoverage
};

std::vector<SampleDirection> sampleDirections(const io::DiveLog& log, const FieldOffset& offset) {
  std::vector<SampleDirection> out(log.size());
  double previous = kNaN, held = kNaN;
  for (std::size_t i = 0; i < log.size(); ++i) {
    SampleDirection& s = out[i];
    const double h = coverageHeading(log, i, offset);
    if (std::isfinite(h)) {
      s.heading_bin = std::min(359, static_cast<int>(h));
      previous = std::isnan(previous) ? h : previous + headingStep_deg(h, previous);
      s.held_deg = held = followWithPlay_deg(held, previous);
    }
    if (!log.mag_x_nT.empty()) {
      const Eigen::Vector3d v(log.mag_x_nT[i], log.mag_y_nT[i], log.mag_z_nT[i]);
      s.sphere_cell = sphereCell(v - offset.offset_nT);
    }
  }
  return out;
}

// The samples [first, last) of a window that slides forward, with what the criteria need
// updated in constant time per sample: heading and sphere-cell counts, and the extremes of the
// held heading (monotonic deques).
class Window {
 public:
  Window(const std::vector<SampleDirection>& samples, const DetectOptions& options)
      : s_(samples),
        options_(options),
        cells_needed_(static_cast<int>(std::ceil(options.min_sphere_coverage * kCells - 1e-9))) {}

  void add(std::size_t j) {
    const SampleDirection& s = s_[j];
    if (s.heading_bin >= 0 && heading_count_[s.heading_bin]++ == 0) gap_stale_ = true;
    if (s.sphere_cell >= 0 && cell_count_[s.sphere_cell]++ == 0) ++cells_hit_;
    if (std::isnan(s.held_deg)) return;
    while (!highest_.empty() && s_[highest_.back()].held_deg <= s.held_deg) highest_.pop_back();
    highest_.push_back(j);
    while (!lowest_.empty() && s_[lowest_.back()].held_deg >= s.held_deg) lowest_.pop_back();
    lowest_.push_back(j);
  }

  // i must be the window's first sample.
  void dropFirst(std::size_t i) {
    const SampleDirection& s = s_[i];
    if (s.heading_bin >= 0 && --heading_count_[s.heading_bin] == 0) gap_stale_ = true;
    if (s.sphere_cell >= 0 && --cell_count_[s.sphere_cell] == 0) --cells_hit_;
    if (!highest_.empty() && highest_.front() == i) highest_.pop_front();
    if (!lowest_.empty() && lowest_.front() == i) lowest_.pop_front();
  }

  bool meetsCriteria() {
    if (cells_hit_ >= cells_needed_) return true;
    if (highest_.empty()) return false;
    const double turn_deg = s_[highest_.front()].held_deg - s_[lowest_.front()].held_deg;
    if (turn_deg < options_.min_turn_deg) return false;
    // The gap is only recounted when a heading bin was emptied or filled.
    if (gap_stale_) gap_deg_ = largestGap_deg(heading_count_), gap_stale_ = false;
    return 360.0 - gap_deg_ >= options_.min_coverage_deg;
  }

 private:
  const std::vector<SampleDirection>& s_;
  const DetectOptions& options_;
  const int cells_needed_;
  std::array<int, 360> heading_count_{};
  std::array<int, kCells> cell_count_{};
  int cells_hit_ = 0;
  bool gap_stale_ = true;
  int gap_deg_ = 360;
  std::deque<std::size_t> highest_, lowest_;
};

void checkOptions(const io::DiveLog& log, const DetectOptions& options) {
  if (!(options.min_coverage_deg > 0.0 && options.min_coverage_deg <= 360.0)) {
    throw Error("the heading coverage to reach must be in (0, 360] degrees");
  }
  if (!(options.min_turn_deg > 0.0) || !std::isfinite(options.min_turn_deg)) {
    throw Error("the turn to reach must be a positive number of degrees");
  }
  if (!(options.min_sphere_coverage > 0.0 && options.min_sphere_coverage <= 1.0)) {
    throw Error("the sphere coverage to reach must be a fraction in (0, 1]");
  }
  if (!(options.max_duration_s > 0.0) || !(options.max_footprint_m > 0.0) ||
      !(options.step_s > 0.0) || !(options.merge_gap_s >= 0.0)) {
    throw Error("the duration, footprint, step and merge gap of fom detect must be positive");
  }
  if (log.heading_deg.empty() && log.mag_x_nT.empty()) {
    throw Error("the log has neither heading nor mag_x/mag_y: no heading coverage to measure");
  }
}

using Span = std::pair<std::size_t, std::size_t>;

// Minimal windows meeting the criteria, within the duration and the footprint; overlapping
// ones joined.
std::vector<Span> candidateWindows(const io::DiveLog& log, const FieldOffset& offset,
                                   const DetectOptions& options, const Progress* progress) {
  const std::size_t n = log.size();
  const std::vector<SampleDirection> samples = sampleDirections(log, offset);
  Window window(samples, options);
  // Two pointers: the shortest window [i, j) meeting the criteria only grows at its end as
  // its start advances.
  std::size_t j = 0;
  std::vector<Span> candidates;
  double next_start_s = n > 0 ? log.time_s[0] : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (progress != nullptr && i % 4096 == 0) progress->update(double(i) / n, "detecting FoMs");
    while (j < n && !window.meetsCriteria()) window.add(j++);
    if (!window.meetsCriteria()) break;
    window.dropFirst(i);
    // Only minimal windows (without sample i the criteria fail), so a transit before the turn
    // does not stretch the candidate.
    const bool minimal = !window.meetsCriteria();
    if (!minimal || log.time_s[i] < next_start_s ||
        log.time_s[j - 1] - log.time_s[i] > options.max_duration_s) {
      continue;
    }
    next_start_s = log.time_s[i] + options.step_s;
    const FomQuality q = assessSamples(log, i, j, offset);
    if (q.has_position && q.footprint_m > options.max_footprint_m) continue;
    if (!candidates.empty() && i < candidates.back().second) {
      candidates.back().second = std::max(candidates.back().second, j);
    } else {
      candidates.push_back({i, j});
    }
  }
  return candidates;
}

}  // namespace

std::vector<FomQuality> detectFoms(const io::DiveLog& log, const DetectOptions& options,
                                   const Progress* progress) {
  checkOptions(log, options);
  return detectFoms(log, estimateFieldOffset(log), options, progress);
}

std::vector<FomQuality> detectFoms(const io::DiveLog& log, const FieldOffset& offset,
                                   const DetectOptions& options, const Progress* progress) {
  checkOptions(log, options);
  std::vector<Span> manoeuvres;
  std::vector<FomQuality> out;
  for (const auto& [a, b] : candidateWindows(log, offset, options, progress)) {
    if (!out.empty() &&
        log.time_s[a] - log.time_s[manoeuvres.back().second - 1] <= options.merge_gap_s) {
      FomQuality joined = assessSamples(log, manoeuvres.back().first, b, offset);
      if (!joined.has_position || joined.footprint_m <= options.max_footprint_m) {
        manoeuvres.back().second = b;
        out.back() = std::move(joined);
        continue;
      }
    }
    manoeuvres.push_back({a, b});
    out.push_back(assessSamples(log, a, b, offset));
  }
  return out;
}

}  // namespace auvmag::calibration
