#pragma once
// `auvmag run project.json`: the steps of core/pipeline in order, each product written as
// soon as its step is done. The outcomes are kept so that the QA report (core/report) shows
// the very numbers of the products, without computing any of them again.

#include <optional>
#include <string>
#include <vector>

#include "export/geopackage.hpp"
#include "gridding/grid.hpp"
#include "pipeline/calibrate.hpp"
#include "pipeline/crossovers.hpp"
#include "pipeline/level.hpp"
#include "pipeline/process.hpp"
#include "pipeline/targets.hpp"
#include "pipeline/transforms.hpp"
#include "project/log_summary.hpp"
#include "project/manifest.hpp"
#include "project/project.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::project {

struct RunReport {
  /// What the report shows of the log: processing takes the log itself and frees it.
  LogSummary log;
  pipeline::CalibrationOutcome calibration;
  /// Without cleaned_nT (no product or page shows it; the workstation processes on its own).
  pipeline::ProcessOutcome processing;
  /// With Project::levelling.enabled: the corrections and the residual's crossings.
  std::optional<pipeline::LevelOutcome> levelling;
  /// One table per Project::crossovers.fields entry, then anomaly_lev's when levelling is on.
  pipeline::CrossoverOutcome crossovers;
  /// The levelling's own (profiles left unlevelled) and the steps that raised the crossover
  /// STD (levelling/warnings.hpp); also in `warnings`.
  std::vector<std::string> levelling_warnings;
  /// The crossings of the grid's field: crossovers.csv and the GeoPackage layer.
  crossovers::CrossoverResult grid_field_crossings;
  gridding::Grid grid;  ///< of Project::grid.field
  /// With Project::target_detection.enabled: the targets (reviews applied), also targets.csv
  /// and the GeoPackage's targets layers.
  std::optional<pipeline::TargetOutcome> targets;
  /// Project::transforms.ops of `grid`, in that order (written beside outputs.grid).
  std::vector<pipeline::TransformedGrid> transforms;
  std::vector<std::string> written;   ///< every product, in the order written
  std::vector<std::string> warnings;  ///< the log's and processing's
  RunManifest manifest;               ///< run.json as written, status "complete"
};

/// The whole chain: read → calibrate → process → level (when on) → crossovers → grid →
/// targets (when on) → GeoTIFF/GeoPackage, targets.csv.
/// Every product is written atomically; progress is reported per stage and Cancel stops it
/// between and within stages, leaving the products of the stages already done. run.json
/// (manifest.hpp) is written first, "running", and last, "complete" (or "cancelled", "failed").
RunReport runProject(const Project& project, const Progress* progress = nullptr);
/// As runProject with the calibration step's outcome given instead of fitted from
/// project.calibration: a campaign's dive calibrated on another dive's FoMs (campaign.hpp).
/// `fitted_on`: the files that calibration was fitted on (the other dive's logs), listed in
/// run.json's inputs beside the project's own.
RunReport runProjectCalibrated(const Project& project,
                               const pipeline::CalibrationOutcome& calibration,
                               const std::vector<NamedPath>& fitted_on,
                               const Progress* progress = nullptr);

/// The crossings as GeoPackage records (profile names instead of indices).
std::vector<exporting::CrossoverRecord> crossoverRecords(const crossovers::CrossoverResult& result);

}  // namespace auvmag::project
