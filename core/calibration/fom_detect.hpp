#pragma once
// Finding calibration manoeuvres in a whole dive (docs/spec.md §2 `fom detect`): stretches of a
// few minutes over a small footprint where the heading turns all the way round in one sense,
// or where the field directions, once the log's offset is removed, cover much of the sphere.

#include <vector>

#include "calibration/fom_quality.hpp"
#include "common/progress.hpp"
#include "io/dive_log.hpp"

namespace auvmag::calibration {

struct DetectOptions {
  /// Headings visited: 360° less the largest gap between them (FomQuality::heading_gap_deg).
  /// A gap, not a count of bins, so corners turned between two samples still count.
  double min_coverage_deg = 260.0;
  /// How far the heading turned (FomQuality::heading_turn_deg): about a full turn in one
  /// sense, which the U-turns between survey lines (half a turn, alternating) never make.
  double min_turn_deg = 330.0;
  /// Or: share of the sphere's cells (Observability::kSphereCells) hit by the offset-corrected
  /// field directions, for a sensor turned by hand without attitude data.
  double min_sphere_coverage = 0.5;
  double max_duration_s = 300.0;   ///< the window that meets the criteria
  double max_footprint_m = 200.0;  ///< its footprint (ignored without position)
  double step_s = 5.0;             ///< spacing of the windows' starts
  /// Candidates this close in time whose union still fits max_footprint_m are one manoeuvre:
  /// the two circles of a figure-8, or spins flown one after the other.
  double merge_gap_s = 30.0;
};

/// Estimates the log's offset once (estimateFieldOffset). Then for every window start (every
/// step_s), the shortest window where (coverage ≥ min_coverage_deg and turn ≥ min_turn_deg)
/// or sphere coverage ≥ min_sphere_coverage, kept if no sample can be dropped from its start
/// without losing that; those no longer than max_duration_s and within max_footprint_m are
/// candidates; overlapping candidates, and those within merge_gap_s whose union stays within
/// max_footprint_m, are merged. Returns the merged intervals' quality (with their kind), in
/// time order. Linear in the log's length.
std::vector<FomQuality> detectFoms(const io::DiveLog& log, const DetectOptions& options = {},
                                   const Progress* progress = nullptr);
/// The same with the log's offset given (a caller that also assesses listed FoMs fits it once).
std::vector<FomQuality> detectFoms(const io::DiveLog& log, const FieldOffset& offset,
                                   const DetectOptions& options = {},
                                   const Progress* progress = nullptr);

}  // namespace auvmag::calibration
