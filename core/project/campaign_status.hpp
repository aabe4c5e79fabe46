#pragma once
// What a campaign's products on disk say about it, for the workstation's dive list: each
// dive's run.json status and params.json calibration, and the merge's crossover statistics.
// Read from the files alone, so a campaign run by `auvmag run`, a Slurm job array or the
// workstation reads the same.

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "calibration/fit_quality.hpp"
#include "calibration/params_json.hpp"
#include "project/campaign.hpp"

namespace auvmag::project {

struct DiveProductStatus {
  /// run.json "status" ("running", "complete", "cancelled", "failed"); empty when the dive
  /// was not run (no run.json in its product folder).
  std::string run_status;
  std::string run_error;  ///< run.json "error" of a failed run
  /// params.json's verdict and FoM statistics, when the dive's params.json exists.
  std::optional<calibration::FitQuality> quality;
  std::vector<calibration::FomRecord> foms;
  /// The mean over those FoMs of the STD of F − reference before and after calibration, as
  /// the paper's Table 1 gives it (NaN without params.json).
  double mean_fom_std_raw_nT = std::numeric_limits<double>::quiet_NaN();
  double mean_fom_std_cal_nT = std::numeric_limits<double>::quiet_NaN();
  /// The dive's own crossovers of its grid field (its crossovers_summary.json), when run.
  std::optional<crossovers::CrossoverSummary> crossovers;
  /// Why run.json or params.json could not be read (they are then taken as absent).
  std::string problem;
};

/// The dive's run.json, params.json and crossovers_summary.json in its outputs.dir.
DiveProductStatus readDiveProductStatus(const Dive& dive);

/// The merge's crossovers_summary.json (Campaign::outputs), each compared field's crossings
/// all together and split intra- and inter-dive; empty when the merge did not run. Throws
/// InputError on a malformed file.
std::vector<CampaignCrossoverTable> readMergeCrossoverTables(const Campaign& campaign);

}  // namespace auvmag::project
