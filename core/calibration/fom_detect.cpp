#include "calibration/fom_detect.hpp"

#include <array>
#include <cmath>

#include "common/error.hpp"

namespace auvmag::calibration {

std::vector<FomQuality> detectFoms(const io::DiveLog& log, const DetectOptions& options,
                                   const Progress* progress) {
  if (!(options.min_coverage_deg > 0.0 && options.min_coverage_deg <= 360.0)) {
    throw Error("the heading coverage to reach must be in (0, 360] degrees");
  }
  if (!(options.max_duration_s > 0.0) || !(options.max_footprint_m > 0.0) ||
      !(options.step_s > 0.0) || !(options.merge_gap_s >= 0.0)) {
    throw Error("the duration, footprint, step and merge gap of fom detect must be positive");
  }
  if (log.heading_deg.empty() && log.mag_x_nT.empty()) {
    throw Error("the log has neither heading nor mag_x/mag_y: no heading coverage to measure");
  }
  const std::size_t n = log.size();
  const int bins_needed = static_cast<int>(std::ceil(options.min_coverage_deg / 10.0 - 1e-9));
  std::vector<int> bin(n, -1);
  for (std::size_t i = 0; i < n; ++i) {
    const double h = coverageHeading(log, i);
    if (std::isfinite(h)) bin[i] = std::min(35, static_cast<int>(h / 10.0));
  }

  // Two pointers: the shortest window [i, j) reaching the coverage only grows at its end as
  // its start advances, so the histogram is updated incrementally.
  std::array<int, 36> count{};
  int occupied = 0;
  std::size_t j = 0;
  std::vector<std::pair<std::size_t, std::size_t>> candidates;
  double next_start_s = n > 0 ? log.time_s[0] : 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (progress != nullptr && i % 4096 == 0) progress->update(double(i) / n, "detecting FoMs");
    while (j < n && occupied < bins_needed) {
      if (bin[j] >= 0 && count[bin[j]]++ == 0) ++occupied;
      ++j;
    }
    // Only minimal windows (dropping sample i would lose a bin), so a transit before the turn
    // does not stretch the candidate.
    const bool minimal =
        occupied >= bins_needed && bin[i] >= 0 && count[bin[i]] == 1 && occupied == bins_needed;
    if (minimal && log.time_s[i] >= next_start_s &&
        log.time_s[j - 1] - log.time_s[i] <= options.max_duration_s) {
      next_start_s = log.time_s[i] + options.step_s;
      const FomQuality q = assessSamples(log, i, j);
      if (!q.has_position || q.footprint_m <= options.max_footprint_m) {
        if (!candidates.empty() && i < candidates.back().second) {
          candidates.back().second = std::max(candidates.back().second, j);
        } else {
          candidates.push_back({i, j});
        }
      }
    }
    if (bin[i] >= 0 && --count[bin[i]] == 0) --occupied;
  }
  std::vector<std::pair<std::size_t, std::size_t>> manoeuvres;
  std::vector<FomQuality> out;
  for (const auto& [a, b] : candidates) {
    if (!out.empty() &&
        log.time_s[a] - log.time_s[manoeuvres.back().second - 1] <= options.merge_gap_s) {
      FomQuality joined = assessSamples(log, manoeuvres.back().first, b);
      if (!joined.has_position || joined.footprint_m <= options.max_footprint_m) {
        manoeuvres.back().second = b;
        out.back() = std::move(joined);
        continue;
      }
    }
    manoeuvres.push_back({a, b});
    out.push_back(assessSamples(log, a, b));
  }
  return out;
}

}  // namespace auvmag::calibration
