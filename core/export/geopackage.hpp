#pragma once
// The survey as vector layers of one GeoPackage (OGR "GPKG"), for QGIS next to the GeoTIFF:
//   tracks      one LineString per profile: line, samples, start, end, mean_<field> per field
//   samples     points (optional, every Nth sample): time, line and every field
//   crossovers  points with the docs/spec.md §5 columns
//   masks       the cleaning's masks (docs/spec.md §4.3): kind, reason, samples; a polygon
//               mask as its polygon, a time or range mask as the stretches of track it covers
//   targets     the target list (docs/spec.md §17.1): one point per target, every targets.csv
//               field; target_traces: one LineString per linear feature (id, length, azimuth)
// In WGS 84 (EPSG:4326, x = lon, y = lat) or in a WGS 84 / UTM zone (326zz / 327zz).

#include <cstddef>
#include <string>
#include <vector>

#include "cleaning/cleaning.hpp"
#include "gridding/utm.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::targets {
struct Target;
}

namespace auvmag::exporting {

/// One row of crossovers.csv (docs/spec.md §5).
struct CrossoverRecord {
  double time_a_s = 0, time_b_s = 0;  ///< Unix seconds, UTC
  std::string line_a, line_b;
  double lat_deg = 0, lon_deg = 0;
  double value_a = 0, value_b = 0, difference = 0;  ///< nT
};

/// Reads crossovers.csv (docs/spec.md §5 columns by name, any order; times ISO 8601 or Unix
/// seconds). Throws InputError (file:line:column) on a malformed file or a missing column.
std::vector<CrossoverRecord> readCrossoversCsv(const std::string& path);

struct GeoPackageOptions {
  int epsg = 4326;              ///< 4326 or a WGS 84 / UTM code 32601–32660, 32701–32760
  std::size_t sample_step = 0;  ///< 0: no samples layer; N: every Nth sample
  /// The masks layer, written when both are set and there are masks: the settings the survey
  /// was processed with and what they covered (CleaningReport::mask_runs, indices into it).
  const cleaning::CleaningSettings* cleaning = nullptr;
  const cleaning::CleaningReport* cleaning_report = nullptr;
  /// The targets and target_traces layers, written when set (even empty, so a survey without
  /// targets says so); their positions are in targets_zone, the grid's.
  const std::vector<targets::Target>* targets = nullptr;
  gridding::UtmZone targets_zone;
};

/// Writes the layers atomically (temporary file beside `path`, then renamed). The crossovers
/// layer is written only when `crossovers` is not null. Throws Error naming the path; Cancelled
/// from progress.
void writeGeoPackage(const std::string& path, const processing::ProcessedSurvey& survey,
                     const std::vector<CrossoverRecord>* crossovers,
                     const GeoPackageOptions& options = {}, const Progress* progress = nullptr);

}  // namespace auvmag::exporting
