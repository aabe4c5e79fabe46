#include "pipeline/targets.hpp"

#include "common/format.hpp"

namespace auvmag::pipeline {

std::string detectionField(const processing::ProcessedSurvey& survey,
                           const TargetDetectionSettings& settings) {
  return settings.options.field.empty() ? targets::defaultField(survey) : settings.options.field;
}

targets::DetectionOptions detectionOptions(const TargetDetectionSettings& settings,
                                           const ProcessSettings& processing) {
  targets::DetectionOptions options = settings.options;
  options.lowpass_Hz = processing.options.filter.lowpass_Hz;
  options.order = processing.options.filter.order;
  return options;
}

TargetOutcome detect(const processing::ProcessedSurvey& survey, const gridding::Grid& grid,
                     const TargetDetectionSettings& settings, const ProcessSettings& processing,
                     const std::vector<io::Target>& known, const Progress* progress) {
  TargetOutcome out;
  out.detection =
      targets::detectTargets(survey, grid, detectionOptions(settings, processing), known, progress);
  out.unmatched_reviews =
      targets::applyReviews(out.detection.targets, settings.reviews, settings.review_tolerance_m);
  out.warnings = out.detection.warnings;
  for (const targets::TargetReview& r : out.unmatched_reviews) {
    out.warnings.push_back(
        "the review \"" + std::string(targets::reviewName(r.review)) + "\" at E " +
        formatFixed(r.easting_m, 1) + " m, N " + formatFixed(r.northing_m, 1) +
        " m matches no target within target_detection.review_tolerance_m (" +
        formatFixed(settings.review_tolerance_m, 1) +
        " m): the detection settings changed since it was made; review the targets again or "
        "remove it from the project");
  }
  return out;
}

}  // namespace auvmag::pipeline
