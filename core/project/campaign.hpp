#pragma once
// A campaign (campaign.json, docs/campaign.md): several dives, each a project of its own
// (logs, FoMs or a shared calibration, processing overrides), delivered as one map. The unit
// of work is the dive: `auvmag run campaign.json --dive K` runs one dive's chain
// (project::runProject) into <outputs.dir>/<dive name>/, and `--merge` runs the campaign-wide
// steps (crossovers across all profiles, levelling, the mosaic grid) on the products the dives
// wrote, so a batch engine (Slurm job arrays, docs/campaign.md) and the local thread pool give
// the same products byte for byte.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "gridding/grid.hpp"
#include "pipeline/crossovers.hpp"
#include "pipeline/level.hpp"
#include "pipeline/settings.hpp"
#include "processing/processed_csv.hpp"
#include "project/manifest.hpp"
#include "project/project.hpp"
#include "project/run.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::project {

/// Where a dive's calibration comes from (campaign.json dives[].calibration).
enum class CalibrationSource {
  Own,       ///< its own FoMs (the dive's "calibration" group, as in project.json)
  FromDive,  ///< another dive's: fitted on that dive's logs and FoMs, so the params are that
             ///< dive's params.json byte for byte, with no order between the two dives
  Params     ///< a params.json applied as it is
};

struct Dive {
  /// Unique in the campaign, letters, digits, '-' and '_': names its product folder and
  /// prefixes its profiles in the merged products ("D01/L3").
  std::string name;
  /// The campaign's "defaults" with the dive's own keys over them, outputs in
  /// <campaign outputs.dir>/<name>/ (standardOutputs).
  Project project;
  CalibrationSource calibration_source = CalibrationSource::Own;
  std::string calibration_dive;    ///< FromDive: that dive's name
  std::string calibration_params;  ///< Params: the params.json (absolute)
};

struct Campaign {
  std::string path;  ///< campaign.json itself
  SurveyInfo survey;
  std::vector<Dive> dives;
  /// The campaign-wide steps' settings ("crossovers", "levelling", "grid" at the top level;
  /// the dives' own groups of the same names serve their per-dive products).
  pipeline::CrossoverSettings crossovers;
  pipeline::LevellingSettings levelling;
  pipeline::GridSettings grid;
  /// The merge's products in <outputs.dir>/campaign/: processed.csv (every dive's profiles,
  /// names prefixed, with anomaly_lev when levelling is on), crossovers.csv,
  /// crossovers_summary.json (intra- and inter-dive apart), corrections.csv, mosaic.tif,
  /// survey.gpkg; run.json beside them.
  Project::Outputs outputs;

  /// The dive called `name` (throws InputError naming the campaign file when there is none).
  std::size_t diveIndex(const std::string& name) const;
};

/// Reads and checks campaign.json. Throws InputError naming the file and the key (a dive's
/// key as "dives[2].calibration.foms").
Campaign readCampaign(const std::string& path);
Campaign parseCampaign(const std::string& text, const std::string& path);
/// True when the JSON file at `path` is a campaign (has a top-level "dives"); `auvmag run`
/// and the workstation tell the two file kinds apart by this.
bool isCampaignFile(const std::string& path);

/// `--dive K`: K is the 1-based index (Slurm's SLURM_ARRAY_TASK_ID) or the dive's name.
std::size_t resolveDive(const Campaign& campaign, const std::string& dive);

/// One dive's chain (runProject of Dive::project, with the calibration from its source) into
/// its product folder.
RunReport runDive(const Campaign& campaign, std::size_t dive, const Progress* progress = nullptr);

/// One field's crossings split by whether the two profiles are of the same dive.
struct CampaignCrossoverTable {
  std::string field;
  crossovers::CrossoverSummary all, intra_dive, inter_dive;
};

struct MergeReport {
  /// Every dive's processed.csv, profiles renamed "<dive>/<line>", in dive order; with
  /// levelling on, anomaly_lev levelled across the campaign.
  processing::ProcessedSurvey survey;
  std::vector<std::string> dive_of_line;  ///< parallel to survey's line names
  std::vector<std::size_t> dive_samples;  ///< samples of each dive's processed.csv
  std::optional<pipeline::LevelOutcome> levelling;
  pipeline::CrossoverOutcome crossovers;      ///< one table per crossovers.fields entry
  std::vector<CampaignCrossoverTable> split;  ///< parallel to crossovers.tables
  gridding::Grid mosaic;                      ///< of grid.field (anomaly_lev when levelled)
  std::vector<std::string> written, warnings;
  RunManifest manifest;
};

/// `--merge`: the campaign-wide steps on the dives' products as they are on disk. Throws
/// InputError naming the dive whose products are missing or incomplete (run.json not
/// "complete").
MergeReport mergeCampaign(const Campaign& campaign, const Progress* progress = nullptr);

struct CampaignReport {
  /// In campaign order, each without its samples (the log's channels but time_s, the processed
  /// survey's columns and fields, the grid): those are in the dive's products.
  std::vector<RunReport> dives;
  MergeReport merge;
};

/// Every dive on a pool of `threads` workers (0 = as many as cores), then the merge: the
/// same products as runDive for each dive one by one and then mergeCampaign.
CampaignReport runCampaign(const Campaign& campaign, unsigned threads = 0,
                           const Progress* progress = nullptr);

}  // namespace auvmag::project
