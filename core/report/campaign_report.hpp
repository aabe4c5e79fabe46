#pragma once
// The campaign's client QA report (`auvmag report campaign.json --out report.pdf`) as plain
// data: what runCampaign computed, gathered for widgets/render as buildReport gathers one
// project's run. Per dive: its logs, samples, calibration source and verdict, its Table 1
// and its warnings; campaign-wide: Table 2 split into intra- and inter-dive crossings, the
// mosaic with every dive's track, and the levelling corrections by dive. The numbers are
// those of the products the campaign wrote.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "calibration/fit_quality.hpp"
#include "levelling/levelling.hpp"
#include "project/campaign.hpp"
#include "report/report.hpp"

namespace auvmag::report {

struct DiveReport {
  std::string name;
  std::vector<std::string> log_files;
  std::size_t samples = 0, profiles = 0;
  double start_s = 0, end_s = 0;  ///< first and last sample (Unix seconds)
  project::CalibrationSource calibration_source = project::CalibrationSource::Own;
  /// FromDive: that dive's name; Params: the params.json applied.
  std::string calibration_from;
  /// The applied calibration's verdict; has_verdict is false for a params.json without one.
  calibration::Verdict verdict = calibration::Verdict::Good;
  bool has_verdict = false;
  /// Table 1: the FoMs fitted in this dive's run (fomTableRow: no samples), none for a
  /// params.json.
  std::vector<FomSeries> foms;
  std::vector<Warning> warnings;  ///< runWarnings of the dive's run
};

/// The tie-line corrections of one dive's profiles (levelling across the campaign).
struct DiveLevelling {
  std::string dive;
  std::size_t profiles = 0, solved = 0;
  double mean_offset_nT = 0;     ///< of the solved profiles, NaN without one
  double max_abs_offset_nT = 0;  ///< NaN without a solved profile
  double max_abs_drift_nT_per_h = 0;
};

struct CampaignLevelling {
  levelling::LevelModel model = levelling::LevelModel::Constant;
  std::string hold_profile;
  crossovers::CrossoverSummary before, after;  ///< of the residual's crossings
  std::vector<DiveLevelling> dives;            ///< in campaign order
};

/// One dive's track on the mosaic: its samples in the mosaic's UTM zone, thinned to about a
/// six-hundredth of the mosaic's larger side, NaN between profiles.
struct DiveTrack {
  std::vector<double> east_m, north_m;
};

struct CampaignReportData {
  std::string software_version;  ///< AUVMAG_VERSION
  std::string campaign_path;
  /// campaign.json's survey.name, else the campaign file's name without extension
  std::string survey_name;
  project::SurveyInfo survey;
  std::size_t samples = 0;        ///< of every dive
  double start_s = 0, end_s = 0;  ///< first and last sample of any dive
  /// Bounding box of every dive's positions (WGS84 degrees); NaN without position.
  double lat_min_deg = 0, lat_max_deg = 0, lon_min_deg = 0, lon_max_deg = 0;

  std::vector<DiveReport> dives;
  /// Table 2: every crossovers.fields entry (anomaly_lev too when levelled).
  std::vector<project::CampaignCrossoverTable> crossovers;
  std::optional<CampaignLevelling> levelling;

  AnomalyMap mosaic;
  double colour_lo_nT = 0, colour_hi_nT = 0;  ///< its 2nd and 98th percentiles
  std::vector<DiveTrack> tracks;              ///< parallel to dives

  std::vector<std::string> warnings;  ///< the merge's own
  std::vector<std::string> written;   ///< every product of the dives and the merge
};

/// Gathers the report of `campaign` from what runCampaign returned for it.
CampaignReportData campaignReport(const project::Campaign& campaign,
                                  const project::CampaignReport& run);

}  // namespace auvmag::report
