#pragma once
// Target detection (docs/spec.md §17), as UX-Detect and UXO Wizard do it: candidates are local
// maxima of the grid's analytic signal (core/transforms) above a threshold with a minimum
// separation; each candidate's along-track samples within a radius (the calibrated anomaly
// itself, not the grid) are fitted with a point dipole and a background plane by Ceres, whose
// covariance gives the σ; chains of picks along one line are merged into linear features
// (cables, pipes); Euler deconvolution (structural index 3) gives a second depth.

#include <cstddef>
#include <string>
#include <vector>

#include "common/progress.hpp"
#include "gridding/grid.hpp"
#include "io/targets.hpp"
#include "processing/processed_csv.hpp"
#include "targets/target.hpp"

namespace auvmag::targets {

/// project.json `target_detection` (without `enabled` and `reviews`) and `auvmag targets`'
/// options, by the same names.
struct DetectionOptions {
  /// The processed field inverted; empty = anomaly_lev when the survey has it, else anomaly.
  std::string field;
  /// Analytic-signal threshold (nT/m); 0 = noise_factor × the map's robust noise (1.4826 × MAD
  /// of the analytic signal).
  double threshold_nT_per_m = 0;
  double noise_factor = 6;
  double min_separation_m = 4;   ///< between two picks
  double sample_radius_m = 12;   ///< along-track samples within this of a pick are fitted
  std::size_t min_samples = 20;  ///< fewer: Unresolved
  double min_explained = 0.8;    ///< below: PoorFit
  /// The low-pass processed.csv was made with (project.json `processing`, `auvmag process
  /// --lowpass/--order`): the dipole model goes through it (fit_samples.hpp); 0 = fit the
  /// unfiltered model.
  double lowpass_Hz = 0.3;
  int order = 3;
  bool euler = true;
  double euler_window_m = 6;  ///< square window of grid cells about the pick
  /// Linear features: at least min_chain picks, each within chain_link_m of the next, all
  /// within chain_max_offset_m of one straight or gently curving trace. A cable's picks lie
  /// where it crosses the lines (line spacing / sin of the crossing angle apart) and wander
  /// ±3 m about it with the sign of its remanence, hence 20 m and 4 m.
  std::size_t min_chain = 4;
  double chain_link_m = 20;
  double chain_max_offset_m = 4;
  /// A known target matches the nearest target within this distance.
  double match_radius_m = 5;
};

/// A known target and the detection's nearest target (0 = none within match_radius_m).
struct KnownMatch {
  io::Target known;
  double easting_m = 0, northing_m = 0;
  int target_id = 0;
  double distance_m = 0;  ///< to the nearest target, matched or not (NaN without targets)
};

struct DetectionResult {
  std::vector<Target> targets;
  /// Per target, the indices (into the survey) of the samples it was fitted on, ascending.
  std::vector<std::vector<std::size_t>> samples;
  /// Per target, its model at those samples as fitted (through the processing's low-pass);
  /// empty for a target without a dipole model.
  std::vector<std::vector<double>> modelled_nT;
  gridding::Grid analytic_signal;
  double noise_nT_per_m = 0, threshold_nT_per_m = 0;
  /// Analytic-signal maxima picked, before the side lobes were dropped and chains merged.
  std::size_t picks = 0;
  std::string field;  ///< the field inverted
  std::vector<KnownMatch> known;
  std::vector<std::string> warnings;
};

/// The field inverted when DetectionOptions::field is empty: anomaly_lev when the survey has
/// it (levelled), else anomaly.
std::string defaultField(const processing::ProcessedSurvey& survey);

/// Detects the targets of `survey` from `grid` (the survey's field gridded, in the survey's UTM
/// zone). Burial comes from the survey's `altitude` field (m above the seabed) when it has
/// one. The main field's direction is the IGRF's at the survey's centre and mid time. Throws Error
/// for a missing field or a grid it cannot transform; Cancelled through `progress`.
DetectionResult detectTargets(const processing::ProcessedSurvey& survey, const gridding::Grid& grid,
                              const DetectionOptions& options,
                              const std::vector<io::Target>& known = {},
                              const Progress* progress = nullptr);

}  // namespace auvmag::targets
