#include "pipeline/calibrate.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "calibration/fom_detect.hpp"
#include "calibration/fom_directions.hpp"
#include "common/error.hpp"
#include "common/progress.hpp"

namespace auvmag::pipeline {
namespace {

// Samples two FoMs share enter the joint fit twice, weighting that stretch double.
std::vector<std::string> overlapWarnings(const std::vector<calibration::TimeInterval>& foms) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < foms.size(); ++i) {
    for (std::size_t j = i + 1; j < foms.size(); ++j) {
      const double shared_s = calibration::sharedSeconds(foms[i], foms[j]);
      if (shared_s <= 0.0) continue;
      char text[200];
      std::snprintf(text, sizeof text,
                    "FoMs %zu and %zu overlap by %.1f s: their shared samples count twice in "
                    "the joint fit",
                    i + 1, j + 1, shared_s);
      out.push_back(text);
    }
  }
  return out;
}

// The file's bytes are the product, so params.json of the run is the given one to the byte.
CalibrationOutcome givenCalibration(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the calibration " + path + " (calibration.params)");
  std::stringstream text;
  text << in.rdbuf();
  CalibrationOutcome out;
  out.params_json_text = text.str();
  out.params = calibration::parseParamsJson(out.params_json_text, path);
  out.reference = out.params.reference == "column" ? calibration::Reference::Column
                                                   : calibration::Reference::Igrf;
  out.result.final_fit.quality = out.params.quality;
  return out;
}

}  // namespace

void requireFoms(const CalibrationSettings& settings, const std::string& where) {
  if (settings.foms.empty() && !settings.detect_foms && settings.params.empty()) {
    throw Error((where.empty() ? "" : where + ": ") +
                "calibration.foms names no manoeuvre: list the intervals (\"START/END\", "
                "ISO 8601) or use \"detect\"");
  }
}

CalibrationOutcome calibrate(const io::DiveLog& log, const CalibrationSettings& settings,
                             const Progress* progress) {
  requireFoms(settings, "");
  if (!settings.params.empty()) return givenCalibration(settings.params);
  CalibrationOutcome out;
  out.reference = settings.reference;
  out.foms = settings.foms;
  // The quality of every FoM is measured against the whole log's offset: fitted once.
  const calibration::FieldOffset offset = calibration::estimateFieldOffset(log);
  if (settings.detect_foms) {
    // A detected manoeuvre overlapping a listed one is that one again, or part of it.
    const std::vector<calibration::TimeInterval> listed = out.foms;
    for (const auto& q : calibration::detectFoms(log, offset)) {
      if (!calibration::overlapsAny(q.interval, listed)) out.foms.push_back(q.interval);
    }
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
    out.quality.push_back(calibration::assessFom(log, out.foms[i], offset));
  }
  // The fit gets the caller's Progress itself: Ceres polls its cancel flag between iterations.
  out.result = calibration::calibrateFoms(out.samples, settings.fit, settings.strategy, progress);
  if (!out.result.final_fit.isSolutionUsable()) {
    throw Error("the calibration failed: " + out.result.final_fit.message);
  }
  for (std::string& w : overlapWarnings(out.foms)) out.result.warnings.push_back(std::move(w));
  out.params_json_text = calibration::paramsJsonText(out.result, out.foms, settings.reference,
                                                     log.report.files, &out.quality);
  out.params = calibration::parseParamsJson(out.params_json_text, "params.json");
  return out;
}

std::string verdictText(const calibration::FitQuality& quality) {
  std::string text = "quality: " + calibration::verdictName(quality.verdict);
  for (const auto& reason : quality.reasons) text += "\n  - " + reason;
  return text;
}

void requireAcceptable(const CalibrationOutcome& outcome, const CalibrationSettings& settings,
                       const std::string& how_to_accept) {
  const calibration::FitQuality& quality = outcome.result.final_fit.quality;
  if (quality.verdict != calibration::Verdict::Failed || settings.accept_failed) return;
  throw Error("the calibration failed: " + quality.reasons.front() +
              " (the verdict's other reasons and the warnings say more); nothing was written: " +
              how_to_accept + " to write it anyway");
}

}  // namespace auvmag::pipeline
