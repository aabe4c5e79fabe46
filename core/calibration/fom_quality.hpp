#pragma once
// What makes a calibration manoeuvre good (Oehler et al. 2024 §3): short, over a small
// footprint where the main field is nearly constant, with headings all round and the
// attitude varied. Measured before fitting, for `calibrate` and `fom detect`.

#include <array>
#include <cstddef>
#include <string>

#include "calibration/fom.hpp"
#include "calibration/fom_directions.hpp"
#include "calibration/fom_kind.hpp"
#include "io/dive_log.hpp"

namespace auvmag::calibration {

struct FomQuality {
  TimeInterval interval;
  std::size_t samples = 0;
  double duration_s = 0;

  bool has_position = false;
  /// Extent of the track's latitude/longitude box in local east/north metres about its centre
  /// (geodesy::LocalProjection), and the diagonal of that box (the footprint).
  double extent_east_m = 0, extent_north_m = 0, footprint_m = 0;
  double depth_min_m = 0, depth_max_m = 0;

  /// "heading" (the log's column) or "mag_xy" (the direction of the horizontal field in the
  /// sensor frame less the log's offset, when the log has no heading: coverageHeading).
  std::string heading_source;
  /// Samples per 10° heading bin, bin b = [10b, 10b + 10).
  std::array<std::size_t, 36> heading_histogram{};
  /// 10° × the number of non-empty bins.
  double heading_coverage_deg = 0;
  /// Largest circular gap between the headings visited, in 1° bins (360 with none): small
  /// when the headings go all round, even if corners are turned between two samples.
  double heading_gap_deg = 360;
  /// Range of the unwrapped heading followed through a play of kHeadingPlay_deg: how far it
  /// turned in one sense (350 for a full turn from a steady heading).
  double heading_turn_deg = 0;
  /// The manoeuvre's shape (classifyFom).
  FomKind kind = FomKind::Other;

  /// NaN when the log has no such column.
  double pitch_min_deg = 0, pitch_max_deg = 0, roll_min_deg = 0, roll_max_deg = 0;

  /// IGRF-14 total field across the footprint at the mean depth and the middle time: range
  /// over the box's corners (nT) and the horizontal gradient at its centre (nT/m). NaN
  /// without position.
  double igrf_range_nT = 0, igrf_gradient_nT_per_m = 0;

  /// Field directions in the sensor frame less the log's offset (see Observability).
  double sphere_coverage = 0, max_angle_from_mean_deg = 0;
};

/// Quality of the samples [begin, end) of `log` (indices), its field directions and headings
/// corrected by `offset` (estimateFieldOffset of the whole log, computed once by the caller).
FomQuality assessSamples(const io::DiveLog& log, std::size_t begin, std::size_t end,
                         const FieldOffset& offset);
/// Quality of the samples of `log` inside `interval`, with the log's offset. Throws Error if
/// no sample is inside.
FomQuality assessFom(const io::DiveLog& log, const TimeInterval& interval);
/// The same with the log's offset given: estimateFieldOffset fits the whole log (a second on
/// a day-long dive), so a caller assessing many FoMs of one log computes it once.
FomQuality assessFom(const io::DiveLog& log, const TimeInterval& interval,
                     const FieldOffset& offset);

}  // namespace auvmag::calibration
