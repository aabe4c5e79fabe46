#pragma once
// Base-station records in the INTERMAGNET IAGA-2002 exchange format, and the external-field
// (diurnal) correction they give. Format: header records ending with '|' (" Format IAGA-2002",
// " IAGA CODE", " Reported XYZF", comment records " # …"), then the column header record
// "DATE TIME DOY <code>X <code>Y <code>Z <code>F |", then one data record per time:
// "YYYY-MM-DD hh:mm:ss.sss DOY v1 v2 v3 v4" in nT (D in minutes of arc); 99999 marks a missing
// value and 88888 an element not recorded.

#include <string>
#include <vector>

namespace auvmag::processing {

struct BaseStationSeries {
  std::string station;         ///< IAGA code
  std::string components;      ///< e.g. "XYZF", "HDZF", from the column header
  std::vector<double> time_s;  ///< Unix seconds, increasing
  /// Total intensity (nT): the F column where it holds a value, else from the components
  /// (|XYZ| or √(H² + Z²)); NaN when neither.
  std::vector<double> total_nT;
};

/// Parses IAGA-2002 text; `name` is used in messages. Throws InputError (name, line, column)
/// for a malformed file, a record that is not increasing in time, or components from which F
/// cannot be formed.
BaseStationSeries parseIaga2002(const std::string& text, const std::string& name);
/// Reads a file (Error when it cannot be read) and parses it.
BaseStationSeries readIaga2002(const std::string& path);

struct ExternalCorrection {
  /// Per sample (nT): the base station's F minus its mean over the records used, interpolated
  /// linearly to the sample time; NaN outside the records' span or across missing records.
  std::vector<double> variation_nT;
  double mean_nT = 0;       ///< the mean removed
  std::size_t outside = 0;  ///< samples that got NaN
  std::vector<std::string> warnings;
};

/// The variation to subtract from the survey's total field at the given sample times. The mean
/// is taken over the base records within the survey's time span (all records if none), so the
/// correction keeps the survey's level. Records further apart than max_step_s are not
/// interpolated across.
ExternalCorrection externalCorrection(const BaseStationSeries& base,
                                      const std::vector<double>& time_s, double max_step_s = 300.0);

}  // namespace auvmag::processing
