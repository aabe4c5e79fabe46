#pragma once
// The target detection step (docs/spec.md §17): after the grid, targets::detectTargets on the
// product grid and the processed survey, then the analyst's reviews from the project given to
// the targets they were made on. `auvmag run`, the report and the workstation call detect().

#include <string>
#include <vector>

#include "gridding/grid.hpp"
#include "io/targets.hpp"
#include "pipeline/settings.hpp"
#include "processing/processed_csv.hpp"
#include "targets/detect.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::pipeline {

struct TargetOutcome {
  /// The detection, its targets carrying the reviews.
  targets::DetectionResult detection;
  /// The reviews that lie within review_tolerance_m of no target (the settings changed since
  /// they were made); each is also named in `warnings`.
  std::vector<targets::TargetReview> unmatched_reviews;
  /// The detection's warnings, then one per unmatched review.
  std::vector<std::string> warnings;
};

/// The field the detection inverts: settings.options.field, else targets::defaultField.
std::string detectionField(const processing::ProcessedSurvey& survey,
                           const TargetDetectionSettings& settings);

/// The detection's options with the low-pass the survey was processed with (lowpass_Hz, order
/// from `processing`): the dipole model goes through the same filter as the data it is fitted
/// to, so the project holds the filter once, in `processing`.
targets::DetectionOptions detectionOptions(const TargetDetectionSettings& settings,
                                           const ProcessSettings& processing);

/// Detects the targets of `survey` on `grid` (the detection field gridded) with
/// detectionOptions and applies the reviews. Throws what detectTargets throws; Cancelled
/// through `progress`.
TargetOutcome detect(const processing::ProcessedSurvey& survey, const gridding::Grid& grid,
                     const TargetDetectionSettings& settings, const ProcessSettings& processing,
                     const std::vector<io::Target>& known = {}, const Progress* progress = nullptr);

}  // namespace auvmag::pipeline
