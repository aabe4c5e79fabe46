#pragma once
// processed.csv (docs/spec.md §4) in memory: what `process` writes and `crossovers`, `grid` and the
// workstation read. Columns in this order first: time,lat,lon,depth,line,tmi_raw,tmi_cal,
// tmi_filt,igrf_f,anomaly; further numeric columns may follow.

#include <cstdint>
#include <string>
#include <vector>

namespace auvmag::processing {

/// The extra field of the log's altitude above the seabed (m), when the log has one.
inline constexpr const char* kAltitudeField = "altitude";

struct ProcessedSurvey {
  std::vector<double> time_s;            ///< Unix seconds, UTC
  std::vector<double> lat_deg, lon_deg;  ///< WGS84
  std::vector<double> depth_m;           ///< positive down
  /// Profile per sample as an index into line_names; -1 = on no profile (empty `line`).
  std::vector<std::int32_t> line;
  std::vector<std::string> line_names;
  /// Numeric fields in file order after `line` (tmi_raw, tmi_cal, tmi_filt, igrf_f, anomaly,
  /// then any extra), each size() long, in nT but for `altitude` (m); NaN = empty cell.
  std::vector<std::string> field_names;
  std::vector<std::vector<double>> fields;
  /// Per sample, cleaning::SampleFlag bits (the `flag` column); empty = every sample clean
  /// (a processed.csv written before cleaning existed).
  std::vector<std::uint8_t> flag;

  std::size_t size() const { return time_s.size(); }
  /// The named field; throws Error naming the fields there are when it is absent.
  const std::vector<double>& field(const std::string& name) const;
};

/// Reads processed.csv. Throws InputError (file:line:column) on a malformed file or a missing
/// docs/spec.md §4 column.
ProcessedSurvey readProcessedCsv(const std::string& path);
/// Writes processed.csv atomically (docs/spec.md §4 column order, then the extra fields).
void writeProcessedCsv(const std::string& path, const ProcessedSurvey& survey);

}  // namespace auvmag::processing
