#include "pipeline/calibrate.hpp"

#include "calibration/fom_detect.hpp"
#include "common/error.hpp"
#include "common/progress.hpp"

namespace auvmag::pipeline {

void requireFoms(const CalibrationSettings& settings, const std::string& where) {
  if (settings.foms.empty() && !settings.detect_foms) {
    throw Error((where.empty() ? "" : where + ": ") +
                "calibration.foms names no manoeuvre: list the intervals (\"START/END\", "
                "ISO 8601) or use \"detect\"");
  }
}

CalibrationOutcome calibrate(const io::DiveLog& log, const CalibrationSettings& settings,
                             const Progress* progress) {
  requireFoms(settings, "");
  CalibrationOutcome out;
  out.reference = settings.reference;
  out.foms = settings.foms;
  if (settings.detect_foms) {
    for (const auto& q : calibration::detectFoms(log)) out.foms.push_back(q.interval);
    if (out.foms.empty()) {
      throw Error(
          "calibration.foms is \"detect\" but no manoeuvre was found in the logs; "
          "name the intervals instead");
    }
  }
  for (std::size_t i = 0; i < out.foms.size(); ++i) {
    if (progress) progress->update(0, "reading FoM " + std::to_string(i + 1));
    out.samples.push_back(calibration::extractSamples(log, out.foms[i], settings.reference,
                                                      settings.fit.min_samples));
    out.quality.push_back(calibration::assessFom(log, out.foms[i]));
  }
  // The fit gets the caller's Progress itself: Ceres polls its cancel flag between iterations.
  out.result = calibration::calibrateFoms(out.samples, settings.fit, settings.strategy, progress);
  if (!out.result.final_fit.isSolutionUsable()) {
    throw Error("the calibration failed: " + out.result.final_fit.message);
  }
  out.params_json_text = calibration::paramsJsonText(out.result, out.foms, settings.reference,
                                                     log.report.files, &out.quality);
  out.params = calibration::parseParamsJson(out.params_json_text, "params.json");
  return out;
}

}  // namespace auvmag::pipeline
