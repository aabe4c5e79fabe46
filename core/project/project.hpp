#pragma once
// A survey project (project.json): which logs, which manoeuvres, which options, which products.
// `auvmag run project.json` and the workstation's File ▸ Save Project both use this one format,
// documented in the README ("Project files"). Relative paths are relative to the project file.

#include <string>
#include <vector>

#include "calibration/fom.hpp"
#include "common/path_guard.hpp"
#include "io/dive_log.hpp"
#include "pipeline/settings.hpp"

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

  /// calibration.foms is empty with calibration.detect_foms: found by fom detect.
  pipeline::CalibrationSettings calibration;
  /// Manoeuvres the analyst marked but left out of the calibration (the workstation keeps them
  /// so a reopened project shows the same candidates); `auvmag run` ignores them.
  std::vector<calibration::TimeInterval> unused_foms;
  /// Each FoM's number ("FoM 3"), parallel to calibration.foms and unused_foms: given when the
  /// FoM is made and never changed, so deleting one does not rename the others. readProject
  /// fills both (calibration.fom_ids); lists that do not match the FoMs are numbered 1, 2, …
  /// in time order when written.
  std::vector<int> fom_ids, unused_fom_ids;
  pipeline::ProcessSettings processing;
  pipeline::CrossoverSettings crossovers;
  pipeline::LevellingSettings levelling;
  pipeline::GridSettings grid;  ///< grid.options.max_distance_m 0 = 3 × cell
  pipeline::TransformSettings transforms;
  pipeline::TargetDetectionSettings target_detection;

  /// CSV of known targets (name, lat, lon) shown on the maps; empty = none.
  std::string targets;

  /// project.json "outputs": the products, absolute after readProject; an empty path is not
  /// written.
  struct Outputs {
    std::string dir;
    std::string params, processed, crossovers, crossovers_summary, grid, geopackage;
    std::string corrections;  ///< the levelling corrections, written when levelling is on
    std::string targets;      ///< targets.csv, written when target_detection is on
  } outputs;
};

/// The products in `dir` under the names `auvmag run` gives them by default (params.json,
/// processed.csv, crossovers.csv, crossovers_summary.json, anomaly.tif, survey.gpkg,
/// corrections.csv, targets.csv).
Project::Outputs standardOutputs(const std::string& dir);

/// The files the project reads (the project file, logs, format, base station, targets) and
/// the products it names, each with its project.json key, for requireDistinctPaths.
std::vector<NamedPath> projectInputs(const Project& project);
std::vector<NamedPath> projectOutputs(const Project& project);
/// The GeoTIFFs of the project's transforms (pipeline::transformPath beside outputs.grid, in
/// transforms.ops order); none without an outputs.grid.
std::vector<std::string> transformProducts(const Project& project);

/// Reads and checks project.json. Throws InputError naming the file and the key.
Project readProject(const std::string& path);
/// As readProject on text in memory; `path` places the relative paths and names the messages.
Project parseProject(const std::string& text, const std::string& path);

/// The project as project.json text: every key written, paths relative to the directory of
/// `project_path` (products relative to the output folder), so readProject of the text saved
/// at project_path gives the same Project back.
std::string projectJsonText(const Project& project, const std::string& project_path);
/// Writes projectJsonText atomically (temporary file, then rename). Throws Error on failure.
void writeProject(const Project& project, const std::string& project_path);

}  // namespace auvmag::project
