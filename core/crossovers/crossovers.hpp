#pragma once
// Crossover analysis (docs/spec.md §5): where two different profiles of a survey cross, the same
// point of the seabed was measured twice, so the difference of the two values measures what the
// processing left uncorrected (levelling, heading effect, diurnal variation, noise).
//
// Geometry: positions are projected to local metres about the survey's centre
// (geodesy::LocalProjection, continuous across the equator), each profile becomes the
// polyline through its consecutive samples, and the segments of different profiles are
// intersected with the help of a uniform grid of buckets, so the cost grows with the number of
// samples and crossings, not with the number of profile pairs.
//
// Order of the pair: profile a is the one that comes first in line_names (first flown in a
// processed.csv), so difference = value_a − value_b has the same sign for every crossing of the
// same two profiles. A profile never crosses itself (docs/spec.md §5: two different profiles).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag::crossovers {

struct Crossing {
  double time_a_s = 0, time_b_s = 0;      ///< Unix seconds, interpolated along each profile
  std::int32_t line_a = -1, line_b = -1;  ///< indices into CrossoverResult::line_names, a < b
  double lat_deg = 0, lon_deg = 0;        ///< WGS84, interpolated along profile a
  double value_a = 0, value_b = 0;        ///< the field on each profile at the crossing (nT)

  double difference() const { return value_a - value_b; }
};

struct CrossoverResult {
  std::string field;
  std::vector<std::string> line_names;
  /// Sorted by (line_a, line_b, time_a_s).
  std::vector<Crossing> crossings;
  /// Geometric crossings left out because the field is NaN at either end of a segment there.
  std::size_t skipped_nan = 0;
};

/// The samples crossovers need, as parallel arrays of equal length (positions NaN = unknown:
/// the profile is broken there). line: index into line_names, −1 = on no profile.
struct TrackColumns {
  const std::vector<double>* time_s = nullptr;
  const std::vector<double>* lat_deg = nullptr;
  const std::vector<double>* lon_deg = nullptr;
  const std::vector<std::int32_t>* line = nullptr;
  const std::vector<std::string>* line_names = nullptr;
  const std::vector<double>* value = nullptr;  ///< the field compared at crossings (nT)
};

/// Where two different profiles cross, whatever the field: segment i (of profile a) at
/// parameter ta meets segment j at tb, segment k joining samples k and k + 1.
struct CrossingPoint {
  std::uint32_t i = 0, j = 0;
  double ta = 0, tb = 0;
};

/// The crossings of a survey's tracks before any field is read at them. A survey's fields
/// share its tracks, so one geometry serves every field's crossings (the crossover table of
/// five fields, the levelling residual's): projecting and intersecting is most of the cost.
struct CrossingGeometry {
  std::vector<std::string> line_names;
  std::vector<CrossingPoint> points;  ///< in the order found, before any sorting
  std::size_t samples = 0;            ///< of the columns it was found on
};

/// The crossings of `columns` (its value is not read). Throws, reports progress and honours
/// cancellation as findCrossovers.
CrossingGeometry findCrossingGeometry(const TrackColumns& columns,
                                      const Progress* progress = nullptr);
/// findCrossovers's result from a geometry of the same columns (the same time, lat, lon and
/// line arrays): the same crossings, bit for bit. Throws Error when the columns do not match.
CrossoverResult crossingsAt(const CrossingGeometry& geometry, const TrackColumns& columns,
                            const std::string& field_name);
CrossoverResult crossingsAt(const CrossingGeometry& geometry,
                            const processing::ProcessedSurvey& survey, const std::string& field);
/// The geometry of a processed survey's tracks.
CrossingGeometry findCrossingGeometry(const processing::ProcessedSurvey& survey,
                                      const Progress* progress = nullptr);

/// Every crossing of two different profiles. Consecutive samples of the same profile are joined
/// by a segment; a crossing exactly at a sample is found once. Segments that are parallel or
/// collinear give no crossing point (an overlap of two profiles is not a crossing). Throws Error
/// for arrays of unequal length or latitudes beyond ±90°; reports progress and honours
/// cancellation.
CrossoverResult findCrossovers(const TrackColumns& columns, const std::string& field_name,
                               const Progress* progress = nullptr);

/// The same on a processed survey; field: any numeric column (tmi_raw, tmi_cal, tmi_filt,
/// igrf_f, anomaly, extra columns, or depth). Throws Error naming the fields there are when
/// the field is absent.
CrossoverResult findCrossovers(const processing::ProcessedSurvey& survey, const std::string& field,
                               const Progress* progress = nullptr);

}  // namespace auvmag::crossovers
