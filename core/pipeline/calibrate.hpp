#pragma once
// The calibration step: the manoeuvres' samples, their quality, the Olsen 9-parameter fit
// over them (docs/spec.md §3) and params.json as text. `auvmag calibrate`, `auvmag run`, the
// report and the workstation's fit job all call calibrate(), so they fit the same samples
// and write the same params.json to the last digit.

#include <string>
#include <vector>

#include "calibration/fom_quality.hpp"
#include "calibration/params_json.hpp"
#include "io/dive_log.hpp"
#include "pipeline/settings.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::pipeline {

struct CalibrationOutcome {
  std::vector<calibration::TimeInterval> foms;   ///< fitted, listed then detected
  std::vector<calibration::FitSamples> samples;  ///< one per foms entry
  std::vector<calibration::FomQuality> quality;  ///< one per foms entry
  calibration::MultiFomResult result;
  calibration::Reference reference = calibration::Reference::Igrf;
  /// params.json of this outcome, and the parameters read back from it: processing uses
  /// what the file holds, so a re-run from the file gives the same products.
  std::string params_json_text;
  calibration::CalibrationParams params;
};

/// Throws Error (prefixed with `where`, e.g. the project file) unless the settings name a
/// manoeuvre or ask for detection: callers check it before the long read of the logs.
void requireFoms(const CalibrationSettings& settings, const std::string& where);

/// Fits settings.foms (plus the detected manoeuvres with detect_foms). Throws Error when no
/// manoeuvre is named or found, or when the fit gives no usable solution; Cancelled on
/// cancel. params.json names the log's files as its inputs.
CalibrationOutcome calibrate(const io::DiveLog& log, const CalibrationSettings& settings,
                             const Progress* progress = nullptr);

/// "quality: good", or the verdict and its reasons, one per line (the CLI's and the run's
/// summary of the final solution's verdict).
std::string verdictText(const calibration::FitQuality& quality);

/// Throws Error with the verdict's reasons when it is failed and settings.accept_failed is
/// not set; `how_to_accept` tells the user the switch (the CLI option or the project key).
void requireAcceptable(const CalibrationOutcome& outcome, const CalibrationSettings& settings,
                       const std::string& how_to_accept);

}  // namespace auvmag::pipeline
