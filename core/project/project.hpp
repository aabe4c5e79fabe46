#pragma once
// A survey project (project.json): which logs, which manoeuvres, which options, which products.
// `auvmag run project.json` and the workstation's File ▸ Save Project both use this one format,
// documented in the README ("Project files"). Relative paths are relative to the project file.

#include <string>
#include <vector>

#include "calibration/fom.hpp"
#include "calibration/multi_fom.hpp"
#include "crossovers/statistics.hpp"
#include "export/geopackage.hpp"
#include "gridding/grid.hpp"
#include "io/dive_log.hpp"
#include "processing/process.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::project {

/// Who and what the survey is for the client's report ("survey" in project.json); free text.
struct SurveyInfo {
  std::string name, client, vehicle, sensor;
  bool empty() const { return name.empty() && client.empty() && vehicle.empty() && sensor.empty(); }
};

struct Project {
  std::string path;  ///< the project file itself (for messages and relative paths)
  SurveyInfo survey;
  std::vector<std::string> logs;
  io::ReadOptions read;

  // Calibration.
  std::vector<calibration::TimeInterval> foms;  ///< empty with detect_foms: found by fom detect
  /// Manoeuvres the analyst marked but left out of the calibration (the workstation keeps them
  /// so a reopened project shows the same candidates); `auvmag run` ignores them.
  std::vector<calibration::TimeInterval> unused_foms;
  bool detect_foms = false;
  calibration::Reference reference = calibration::Reference::Igrf;
  calibration::FitOptions fit;
  calibration::Strategy strategy = calibration::Strategy::Joint;

  // Processing.
  processing::ProcessOptions process;
  std::string base_station;  ///< IAGA-2002 file, empty = none

  // Crossovers: one table per field (the paper's Table 2 is raw / calibrated / filtered).
  std::vector<std::string> crossover_fields{"tmi_raw", "tmi_cal", "tmi_filt", "anomaly"};

  // Grid.
  std::string grid_field = "anomaly";
  double cell_m = 1.5;
  std::string grid_method = "natural-neighbour";
  double max_distance_m = 0;  ///< 0 = 3 × cell

  /// CSV of known targets (name, lat, lon) shown on the maps; empty = none.
  std::string targets;

  // Products (absolute after readProject); an empty path is not written.
  std::string out_dir;
  std::string params_json, processed_csv, crossovers_csv, crossovers_summary_json, grid_tif,
      geopackage;
};

/// Reads and checks project.json. Throws InputError naming the file and the key.
Project readProject(const std::string& path);

/// The project as project.json text: every key written, paths relative to the directory of
/// `project_path` (products relative to the output folder), so readProject of the text saved
/// at project_path gives the same Project back.
std::string projectJsonText(const Project& project, const std::string& project_path);
/// Writes projectJsonText atomically (temporary file, then rename). Throws Error on failure.
void writeProject(const Project& project, const std::string& project_path);

/// The crossings as GeoPackage records (profile names instead of indices).
std::vector<exporting::CrossoverRecord> crossoverRecords(const crossovers::CrossoverResult& result);

struct CrossoverTable {
  crossovers::CrossoverSummary summary;
  std::vector<crossovers::ProfileCrossoverStats> per_profile;
};

struct RunReport {
  std::vector<calibration::TimeInterval> foms;
  calibration::MultiFomResult calibration;
  processing::ProcessReport processing;
  std::vector<CrossoverTable> crossovers;  ///< one per Project::crossover_fields entry
  int grid_cols = 0, grid_rows = 0, grid_epsg = 0;
  std::vector<std::string> written;  ///< every product, in the order written
  std::vector<std::string> warnings;

  // What the chain worked on, kept for the QA report (core/report) so it shows the very
  // numbers of the products.
  io::DiveLog log;
  std::vector<calibration::FitSamples> fom_samples;   ///< one per foms entry
  std::vector<calibration::FomQuality> fom_quality;   ///< one per foms entry
  std::string params_json_text;                       ///< params.json as written
  processing::ProcessedSurvey survey;                 ///< processed.csv as written
  gridding::Grid grid;                                ///< the grid of Project::grid_field
};

/// The whole chain: read → calibrate → process → crossovers → grid → GeoTIFF/GeoPackage.
/// Every product is written atomically; progress is reported per stage and Cancel stops it
/// between and within stages, leaving the products of the stages already done.
RunReport runProject(const Project& project, const Progress* progress = nullptr);

}  // namespace auvmag::project
