#pragma once
// Calibration manoeuvres ("figures of merit", FoM) in a dive log: the time intervals named on
// the command line and the samples they hold, with the reference total field of each sample
// (docs/spec.md §2 `calibrate`, §3).

#include <string>
#include <string_view>
#include <vector>

#include "calibration/fit.hpp"
#include "io/dive_log.hpp"

namespace auvmag::calibration {

using auvmag::TimeInterval;

/// Seconds the two intervals share (0 when they are disjoint or only touch).
double sharedSeconds(const TimeInterval& a, const TimeInterval& b);
/// Whether `interval` shares any time with one of `listed`.
bool overlapsAny(const TimeInterval& interval, const std::vector<TimeInterval>& listed);

/// Parses "START/END" (ISO 8601 UTC each, docs/spec.md §2). Throws Error saying what is wrong.
TimeInterval parseInterval(std::string_view text);
/// "START/END" with millisecond ISO times.
std::string formatInterval(const TimeInterval& interval);

enum class Reference {
  Igrf,    ///< IGRF-14 total intensity at each sample's lat, lon, height = −depth and time
  Column,  ///< the log's f_ref column (a scalar magnetometer)
};

/// "IGRF-14" or "column" (the params.json spelling, docs/spec.md §3).
std::string referenceName(Reference reference);

/// The samples of `log` in `interval`, with their reference field. Samples with NaN in a
/// needed channel are left out and counted in FitSamples::skipped_nan. Throws Error for an
/// interval outside the log, a missing channel ("the log has no lat/lon/depth: use
/// --reference column with an f_ref column"), or fewer than `min_samples` usable samples.
FitSamples extractSamples(const io::DiveLog& log, const TimeInterval& interval, Reference reference,
                          std::size_t min_samples = 50);

}  // namespace auvmag::calibration
