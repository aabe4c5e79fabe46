#pragma once
// The processing step (docs/spec.md §4): the calibration applied to every sample, the IGRF,
// the optional base-station correction, the zero-phase low-pass, the profiles and the
// per-profile levelling; and, levelled the same way, the raw field's anomaly that the paper
// sets beside the calibrated one. `auvmag process`, `auvmag run`, the report and the
// workstation's processing job all call process().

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
  /// The base-station records used; empty (no time_s) without settings.base_station.
  processing::BaseStationSeries base_station;
};

/// Throws what readIaga2002 and processLog throw; Cancelled on cancel.
ProcessOutcome process(const io::DiveLog& log, const calibration::CalibrationParams& params,
                       const ProcessSettings& settings, const Progress* progress = nullptr);

}  // namespace auvmag::pipeline
