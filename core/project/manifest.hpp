#pragma once
// run.json in the output folder: which inputs a run read and which products it wrote, each
// with its size and SHA-256, the settings and the software, so that whoever holds the files can
// tell which products belong together. A run writes it first with status "running" and last
// with "complete" (or "cancelled", "failed"), so a run that stops half-way never leaves a
// run.json vouching for products of an earlier run.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cleaning/cleaning.hpp"
#include "project/project.hpp"
#include "project/staleness.hpp"

namespace auvmag::project {

struct ManifestFile {
  std::string role;  ///< its project.json key: "project", "logs[0]", "format", "outputs.grid"…
  /// Inputs: relative to the project file's folder, as the settings name them; products:
  /// relative to outputs.dir.
  std::string path;
  std::string file;  ///< the file name alone
  std::uintmax_t size_bytes = 0;
  std::string sha256;  ///< 64 lower-case hex digits
};

/// run.json "cleaning": what a run's cleaning did (docs/spec.md §7.1), the names and reasons
/// taken from the project's cleaning key when written.
struct CleaningCounts {
  std::vector<std::size_t> spikes_found;  ///< per despike entry
  std::size_t spikes_kept = 0, spikes_added = 0;
  std::vector<std::size_t> masked_samples;  ///< per mask
  double lag_s = 0;                         ///< applied
  cleaning::LagEstimate lag_estimate;
  std::size_t spike = 0, masked = 0, lag_edge = 0, skipped = 0;  ///< samples per flag bit
};

/// The counts of `report` (flag bits summed).
CleaningCounts cleaningCounts(const cleaning::CleaningReport& report);

struct RunManifest {
  std::string status;                     ///< "running", "complete", "cancelled" or "failed"
  std::string started_utc, finished_utc;  ///< ISO 8601; finished is empty while running
  std::string error;                      ///< the message a failed run stopped with
  std::vector<ManifestFile> inputs, products;
  /// The stamps each step's products were made with (staleness.hpp), for a complete run.
  std::vector<RecordedStep> steps;
  /// A complete run of a project with a cleaning key.
  std::optional<CleaningCounts> cleaning;
};

/// Now, ISO 8601 UTC to the second: run.json's started_utc and finished_utc.
std::string utcNow();

/// outputs.dir/run.json.
std::string manifestPath(const Project& project);

/// Every file the project reads (the project file, logs, format, base station, targets), and
/// the files of `also` (paths as projectInputs gives them), hashed. Throws Error naming a file
/// that cannot be read.
std::vector<ManifestFile> describeInputs(const Project& project,
                                         const std::vector<NamedPath>& also = {});
/// A product the run wrote (its absolute path, one of projectOutputs), hashed.
ManifestFile describeProduct(const Project& project, const std::string& path);
/// describeProduct of each, in that order, hashed on every core.
std::vector<ManifestFile> describeProducts(const Project& project,
                                           const std::vector<std::string>& paths);

/// A step's record for run.json: `stamps`, and its products relative to outputs.dir.
RecordedStep recordStep(const Project& project, const ProjectStamps& stamps, Step step);

/// After the workstation wrote the products of `written` (made with `stamps`): run.json,
/// "complete", records them and keeps the other steps whose products are still current, so
/// that a reopened project finds them. Throws Error when a file cannot be read or written.
void recordProducts(const Project& project, const ProjectStamps& stamps,
                    const std::vector<Step>& written);

/// run.json's text: the manifest, the settings as projectJsonText gives them, the version.
std::string manifestJsonText(const Project& project, const RunManifest& manifest);
/// Writes manifestJsonText atomically to manifestPath.
void writeManifest(const Project& project, const RunManifest& manifest);

}  // namespace auvmag::project
