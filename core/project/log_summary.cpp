#include "project/log_summary.hpp"

#include <algorithm>
#include <cmath>

namespace auvmag::project {
namespace {

// Marks the samples of each interval by binary search: the log's times are increasing.
std::vector<std::size_t> samplesWithin(const std::vector<double>& time_s,
                                       const std::vector<TimeInterval>& foms) {
  std::vector<bool> within(time_s.size(), false);
  for (const TimeInterval& fom : foms) {
    const auto first = std::lower_bound(time_s.begin(), time_s.end(), fom.start_s);
    const auto last = std::upper_bound(first, time_s.end(), fom.end_s);
    std::fill(within.begin() + (first - time_s.begin()), within.begin() + (last - time_s.begin()),
              true);
  }
  std::vector<std::size_t> picked;
  for (std::size_t i = 0; i < within.size(); ++i) {
    if (within[i]) picked.push_back(i);
  }
  return picked;
}

}  // namespace

void latLonBounds(const std::vector<double>& lat_deg, const std::vector<double>& lon_deg,
                  double& lat_min_deg, double& lat_max_deg, double& lon_min_deg,
                  double& lon_max_deg) {
  lat_min_deg = lon_min_deg = std::numeric_limits<double>::infinity();
  lat_max_deg = lon_max_deg = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < std::min(lat_deg.size(), lon_deg.size()); ++i) {
    if (!std::isfinite(lat_deg[i]) || !std::isfinite(lon_deg[i])) continue;
    lat_min_deg = std::min(lat_min_deg, lat_deg[i]);
    lat_max_deg = std::max(lat_max_deg, lat_deg[i]);
    lon_min_deg = std::min(lon_min_deg, lon_deg[i]);
    lon_max_deg = std::max(lon_max_deg, lon_deg[i]);
  }
  if (!std::isfinite(lat_min_deg)) {
    lat_min_deg = lat_max_deg = lon_min_deg = lon_max_deg =
        std::numeric_limits<double>::quiet_NaN();
  }
}

LogSummary summarizeLog(const io::DiveLog& log, const std::vector<TimeInterval>& foms) {
  LogSummary s;
  s.report = log.report;
  s.samples = log.size();
  if (!log.time_s.empty()) {
    s.start_s = log.time_s.front();
    s.end_s = log.time_s.back();
  }
  s.has_position = log.hasPosition();
  latLonBounds(log.lat_deg, s.has_position ? log.lon_deg : std::vector<double>{}, s.lat_min_deg,
               s.lat_max_deg, s.lon_min_deg, s.lon_max_deg);
  const std::vector<std::size_t> picked = samplesWithin(log.time_s, foms);
  const auto pick = [&picked](const auto& from, auto& to) {
    if (from.empty()) return;
    to.reserve(picked.size());
    for (const std::size_t i : picked) to.push_back(from[i]);
  };
  io::DiveLog& f = s.fom_samples;
  pick(log.time_s, f.time_s);
  pick(log.lat_deg, f.lat_deg);
  pick(log.lon_deg, f.lon_deg);
  pick(log.heading_deg, f.heading_deg);
  pick(log.pitch_deg, f.pitch_deg);
  pick(log.roll_deg, f.roll_deg);
  return s;
}

}  // namespace auvmag::project
