#pragma once
// What a run keeps of its dive log once the log is handed to processing (which frees it): the
// title page's facts (files, warnings, size, time span, extent) and the samples of the FoMs that
// Table 1's figures plot. The log itself is the largest thing a run holds.

#include <cstddef>
#include <limits>
#include <vector>

#include "common/time.hpp"
#include "io/dive_log.hpp"

namespace auvmag::project {

struct LogSummary {
  io::LoadReport report;  ///< the read's files and warnings
  std::size_t samples = 0;
  double start_s = 0, end_s = 0;  ///< first and last sample (Unix s); 0 without samples
  bool has_position = false;
  /// The positions' bounding box (latLonBounds of the log).
  double lat_min_deg = std::numeric_limits<double>::quiet_NaN();
  double lat_max_deg = std::numeric_limits<double>::quiet_NaN();
  double lon_min_deg = std::numeric_limits<double>::quiet_NaN();
  double lon_max_deg = std::numeric_limits<double>::quiet_NaN();
  /// The log's samples that lie within any of the FoMs, in time order, with their time,
  /// position and attitude only (the other channels empty).
  io::DiveLog fom_samples;
};

/// The summary of `log` with the samples within `foms` (inclusive ends).
LogSummary summarizeLog(const io::DiveLog& log, const std::vector<TimeInterval>& foms);

/// The positions' bounding box (WGS84 degrees, non-finite pairs left out); NaN without any.
void latLonBounds(const std::vector<double>& lat_deg, const std::vector<double>& lon_deg,
                  double& lat_min_deg, double& lat_max_deg, double& lon_min_deg,
                  double& lon_max_deg);

}  // namespace auvmag::project
