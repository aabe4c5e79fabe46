#pragma once
// The client QA report (`auvmag report project.json --out report.pdf`) as plain data: the
// whole chain run once through project::runProject, and everything the report shows gathered
// from what that run computed (Oehler et al. 2024: Figs 4, 8, 10 per manoeuvre, Fig. 11 and
// the cross-validation, Tables 1 and 2, the raw and calibrated anomaly maps). No drawing here:
// widgets/render renders it; the numbers are those of the products the run wrote.

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "calibration/params_json.hpp"
#include "crossovers/statistics.hpp"
#include "gridding/grid.hpp"
#include "io/targets.hpp"
#include "pipeline/targets.hpp"
#include "project/manifest.hpp"
#include "project/project.hpp"
#include "project/run.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::report {

/// One calibration manoeuvre as Figs 4, 8 and 10 show it.
struct FomSeries {
  calibration::TimeInterval interval;
  calibration::FomQuality quality;
  /// The log's samples inside the interval: track and attitude (NaN where the log has none).
  std::vector<double> time_s;
  std::vector<double> east_m, north_m;  ///< UTM of the survey's zone, about the first sample
  std::vector<double> heading_deg, pitch_deg, roll_deg;
  /// The fit's samples: F − F_ref raw (F = |H_mes|) and calibrated with the final parameters.
  std::vector<double> residual_time_s;
  std::vector<double> residual_raw_nT, residual_cal_nT;
  /// The final parameters on this FoM (params.json `foms` entry).
  calibration::FomRecord record;
  /// Table 1: heading effect (peak-to-peak of the 10° heading-binned mean), NaN without heading.
  double heading_effect_raw_nT = 0, heading_effect_cal_nT = 0;
};

/// One row of Table 2 and the differences behind it (for the histogram).
struct CrossoverField {
  std::string field;
  crossovers::CrossoverSummary summary;
  std::vector<double> differences_nT;
};

struct AnomalyMap {
  std::string field;  ///< what was gridded
  gridding::Grid grid;
};

struct MapTarget {
  io::Target target;
  double east_m = 0, north_m = 0;  ///< in the maps' UTM zone
};

/// One target's panel in the target chapter: the grid about it and its samples.
struct TargetPanel {
  /// The product grid cropped to a square about the target (about 2.5 × sample_radius_m).
  gridding::Grid crop;
  /// The target's samples in time order, passes separated by NaN: position (the grid's UTM),
  /// distance along them (m, the passes 2 m apart), the field inverted and the fitted dipole's
  /// model there (NaN without a fit: unresolved and linear targets).
  std::vector<double> east_m, north_m, along_m, observed_nT, modelled_nT;
};

/// The target chapter (docs/spec.md §12, §17), with target_detection on: the very targets of
/// targets.csv, the known targets' matches and one panel per target.
struct TargetChapter {
  std::string field;  ///< inverted
  double noise_nT_per_m = 0, threshold_nT_per_m = 0;
  std::vector<targets::Target> targets;  ///< targets.csv's rows, id order
  std::vector<TargetPanel> panels;       ///< parallel to targets
  std::vector<targets::KnownMatch> known;
};

enum class WarningSource { Log, Calibration, Fom, Processing, Crossovers, Targets };

struct Warning {
  WarningSource source = WarningSource::Log;
  int fom = 0;  ///< 1-based, for WarningSource::Fom
  std::string text;
};

struct ReportData {
  std::string software_version;  ///< AUVMAG_VERSION
  std::string project_path;
  /// project.json's survey.name, else the project file's name without extension
  std::string survey_name;
  std::vector<std::string> log_files;
  std::size_t samples = 0;
  double start_s = 0, end_s = 0;  ///< first and last sample (Unix seconds)
  /// Bounding box of the positions (WGS84 degrees); NaN without position.
  double lat_min_deg = 0, lat_max_deg = 0, lon_min_deg = 0, lon_max_deg = 0;

  /// The exact settings used: every key of the project file with its value (JSON text),
  /// flattened to "calibration.reference" style names, in the file's order.
  std::vector<std::pair<std::string, std::string>> settings;
  project::Project project;

  std::vector<FomSeries> foms;
  /// params.json as written: final parameters, sigma, warnings.
  calibration::CalibrationParams params;
  /// Per-FoM fits (Fig. 11), cross-validation matrix, selection, observability.
  calibration::MultiFomResult calibration;

  processing::ProcessReport processing;
  std::vector<CrossoverField> crossovers;  ///< one per Project::crossover_fields entry

  /// Raw: tmi_raw − igrf_f levelled by profile (processing::levelByProfile); calibrated: the
  /// processed `anomaly`. Same grid options and extent rule, so the two line up.
  AnomalyMap raw_map, calibrated_map;
  /// Shared colour range of both maps: the 2nd and 98th percentiles of their finite cells (nT).
  double colour_lo_nT = 0, colour_hi_nT = 0;
  /// The product grid (the GeoTIFF) when its field is not `anomaly` (e.g. anomaly_lev), with
  /// its own colour range: a tie-line levelled field keeps the survey's mean level, which the
  /// median-levelled pair does not share. Empty (no cells) when the product is the anomaly.
  AnomalyMap product_map;
  double product_lo_nT = 0, product_hi_nT = 0;
  std::vector<MapTarget> targets;
  /// With target_detection on; drawn on the delivered grid (product_map when it has cells,
  /// else calibrated_map), which the panels' crops are cut from.
  std::optional<TargetChapter> target_chapter;

  std::vector<std::string> written;  ///< the products the run wrote
  /// run.json's files, which the report names by file name and SHA-256, never by the
  /// analyst's paths.
  std::vector<project::ManifestFile> inputs, products;
  std::vector<Warning> warnings;  ///< every warning raised, each once, in chain order
};

/// Runs the project's chain (writing the products it names, as `auvmag run` does) and gathers
/// the report. Throws what runProject and readTargetsCsv throw; Cancelled on cancel.
ReportData buildReport(const project::Project& project, const Progress* progress = nullptr);

/// FoM `index` of the run as Table 1 shows it: interval, quality, params.json's record and the
/// heading effects, without the samples of the figures.
FomSeries fomTableRow(const project::RunReport& run, std::size_t index);

/// Every warning the run raised, each once, in chain order.
std::vector<Warning> runWarnings(const project::RunReport& run);
/// "N crossings of <field> left out: the field is empty (NaN) there".
std::string skippedCrossingsWarning(const crossovers::CrossoverSummary& summary);

/// The chapter of `outcome`'s targets on `map` (the product grid), from the survey they were
/// detected in.
TargetChapter targetChapter(const pipeline::TargetOutcome& outcome,
                            const processing::ProcessedSurvey& survey, const gridding::Grid& map,
                            double sample_radius_m);

/// The `lo` and `hi` quantiles (0–1, linear between order statistics) of the finite values of
/// every grid, as {lo, hi}; {NaN, NaN} when there is none.
std::pair<double, double> quantileRange(const std::vector<const gridding::Grid*>& grids, double lo,
                                        double hi);

/// A JSON text's scalar leaves as (dotted key, value as JSON text), in the text's order; list
/// elements of scalars are joined into one "[a, b]" value.
std::vector<std::pair<std::string, std::string>> flattenJson(const std::string& json_text);

}  // namespace auvmag::report
