#pragma once
// Survey profiles (docs/spec.md §4 `line`): the log's own line column when it has one, otherwise
// the straight runs of steady course found in the track. A run is a stretch of samples whose course
// over ground (from the positions, so a crab angle does not matter) stays within max_spread_deg of
// the run's mean course; a turn, a gap or a missing position ends it. Only runs at least
// min_length_m long and min_duration_s long are profiles, which leaves out turns, calibration
// manoeuvres (circles and figure-8s turn continuously) and short transits; where the log has pitch,
// a sample pitched more than max_pitch_deg also ends a run, since survey lines are flown level and
// the straight legs of a calibration square climb and dive. Straight transits and the legs joining
// tie lines are straight runs too; with survey_axes_only (the default) only runs along the survey's
// two axes (the directions holding the most run length: the lines, and the tie lines at least 4 ×
// axis_tolerance_deg away) and at least min_length_fraction of the median length along their axis
// are profiles, and where there are tie lines, only runs that cross a run of the other axis.

#include <cstdint>
#include <string>
#include <vector>

#include "io/dive_log.hpp"

namespace auvmag::processing {

struct ProfileOptions {
  double max_spread_deg = 10.0;  ///< course deviation from the run's mean course
  double min_length_m = 50.0;    ///< straight-line length of a profile
  double min_duration_s = 30.0;
  /// Course of a sample: direction of the displacement over this distance centred on it, so
  /// position noise of a few decimetres does not scatter it.
  double course_baseline_m = 6.0;
  double max_step_s = 2.0;  ///< a time step longer than this ends a run
  double max_pitch_deg = 10.0;
  bool survey_axes_only = true;
  double axis_tolerance_deg = 6.0;   ///< a run's direction (modulo 180°) from its axis
  double min_length_fraction = 0.5;  ///< of the median run length along the same axis
};

struct Profiles {
  std::vector<std::int32_t> line;  ///< per sample; -1 = on no profile
  std::vector<std::string> names;
  bool from_log = false;  ///< taken from the log's line column
};

/// Profiles found from the track (named P1, P2, … in time order). Needs lat/lon; pitch_deg
/// may be empty (no pitch criterion) or one per sample.
Profiles detectProfiles(const std::vector<double>& time_s, const std::vector<double>& lat_deg,
                        const std::vector<double>& lon_deg, const std::vector<double>& pitch_deg,
                        const ProfileOptions& options = {});

/// The log's line column when present, otherwise detectProfiles. Throws Error when neither
/// (no line column and no position).
Profiles profilesOf(const io::DiveLog& log, const ProfileOptions& options = {});

}  // namespace auvmag::processing
