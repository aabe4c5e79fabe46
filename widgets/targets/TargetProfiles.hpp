#pragma once
// What the target review plots: the samples a target was fitted on, split into the profiles
// (lines) they lie on, each with its along-track distance, the observed anomaly and the fitted
// dipole's model at those same samples as the fit compared them (DetectionResult::modelled_nT,
// through the processing's low-pass).

#include <cstddef>
#include <string>
#include <vector>

#include "gridding/utm.hpp"
#include "processing/processed_csv.hpp"
#include "targets/target.hpp"

namespace auvmag::widgets {

struct TargetProfile {
  std::string line;  ///< the profile's name ("" for samples on no profile)
  /// Per sample, in the survey's order: its index in the survey, the distance along the track
  /// from the sample closest to the target (m, negative before it), and the anomalies (nT).
  std::vector<std::size_t> samples;
  std::vector<double> distance_m, observed_nT;
  /// Empty unless the target has a dipole model (Fitted or PoorFit).
  std::vector<double> modelled_nT;
  double closest_m = 0;  ///< horizontal distance of the profile's closest sample to the target
};

/// The profiles through `samples` (indices into `survey`, ascending), nearest the target first,
/// at most `max_lines`; the sample positions are projected into `zone`, the target's.
/// modelled_nT: the model at each sample (parallel to `samples`), or empty. Throws Error when
/// the survey lacks `field`.
std::vector<TargetProfile> targetProfiles(const processing::ProcessedSurvey& survey,
                                          const std::string& field,
                                          const std::vector<std::size_t>& samples,
                                          const std::vector<double>& modelled_nT,
                                          const targets::Target& target,
                                          const gridding::UtmZone& zone, std::size_t max_lines = 4);

}  // namespace auvmag::widgets
