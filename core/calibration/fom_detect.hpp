#pragma once
// Finding calibration manoeuvres in a whole dive (docs/spec.md §2 `fom detect`): stretches where
// the heading goes all round within a few minutes over a small footprint.

#include <vector>

#include "calibration/fom_quality.hpp"
#include "common/progress.hpp"
#include "io/dive_log.hpp"

namespace auvmag::calibration {

struct DetectOptions {
  double min_coverage_deg = 300.0;  ///< 10° bins visited
  double max_duration_s = 300.0;    ///< the window that reaches the coverage
  double max_footprint_m = 200.0;   ///< its footprint (ignored without position)
  double step_s = 5.0;              ///< spacing of the windows' starts
  /// Candidates this close in time whose union still fits max_footprint_m are one manoeuvre:
  /// the two circles of a figure-8, or spins flown one after the other.
  double merge_gap_s = 30.0;
};

/// For every window start (every step_s), the shortest window reaching the heading coverage;
/// those no longer than max_duration_s and within max_footprint_m are candidates; overlapping
/// candidates, and those within merge_gap_s whose union stays within max_footprint_m, are
/// merged. Returns the merged intervals' quality, in time order.
std::vector<FomQuality> detectFoms(const io::DiveLog& log, const DetectOptions& options = {},
                                   const Progress* progress = nullptr);

}  // namespace auvmag::calibration
