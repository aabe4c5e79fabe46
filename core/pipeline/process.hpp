#pragma once
// The processing step (docs/spec.md §4): the calibration applied to every sample, the IGRF,
// the optional base-station correction, the zero-phase low-pass, the profiles and the
// per-profile levelling; and, levelled the same way, the raw field's anomaly that the paper
// sets beside the calibrated one. `auvmag process`, `auvmag run`, the report and the
// workstation's processing job all call process().

#include <string>
#include <vector>

#include "calibration/params_json.hpp"
#include "io/dive_log.hpp"
#include "pipeline/settings.hpp"
#include "processing/iaga2002.hpp"
#include "processing/process.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::pipeline {

struct ProcessOutcome {
  processing::ProcessResult processed;  ///< processed.csv and what was done
  /// tmi_raw − igrf_f levelled by profile as `anomaly` is (NaN off profile).
  std::vector<double> anomaly_raw_nT;
  /// tmi_cal after cleaning (spikes interpolated or NaN, masks NaN), before the low-pass: the
  /// "after" of the workstation's before/after view; empty without cleaning (tmi_cal is it).
  std::vector<double> cleaned_nT;
  /// The base-station records used; empty (no time_s) without settings.base_station.
  processing::BaseStationSeries base_station;
};

/// What a process() makes beside the survey.
enum class ProcessViews {
  /// anomaly_raw_nT and cleaned_nT too: the workstation's views and the report's raw map.
  Made,
  /// Neither (left empty): for a caller that only writes processed.csv, as `auvmag process`,
  /// so that the raw anomaly's column is not held beside the survey.
  Skipped,
};

/// Throws what readIaga2002 and processLog throw; Cancelled on cancel.
ProcessOutcome process(const io::DiveLog& log, const calibration::CalibrationParams& params,
                       const ProcessSettings& settings, const Progress* progress = nullptr);
/// The same, taking the log (processing::processLog's lean overload): for callers that need
/// only the products, as `auvmag process`. The log is left without data.
ProcessOutcome process(io::DiveLog&& log, const calibration::CalibrationParams& params,
                       const ProcessSettings& settings, const Progress* progress = nullptr,
                       ProcessViews views = ProcessViews::Made);

/// The outcome of an earlier process() from the processed.csv it wrote (the workstation's
/// reopened project): the survey, the levelled raw anomaly from its tmi_raw and igrf_f, the
/// report's sample and profile counts, and the base station of `settings`. Throws what
/// readProcessedCsv and readIaga2002 throw.
ProcessOutcome reloadProcessed(const std::string& processed_csv, const ProcessSettings& settings);

}  // namespace auvmag::pipeline
