#include "report/campaign_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <tuple>

#include "gridding/utm.hpp"

namespace auvmag::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

DiveReport diveReport(const project::Dive& dive, const project::RunReport& run) {
  DiveReport d;
  d.name = dive.name;
  d.log_files = run.log.report.files;
  d.samples = run.log.samples;
  d.profiles = run.processing.processed.survey.line_names.size();
  d.start_s = run.log.start_s;
  d.end_s = run.log.end_s;
  d.calibration_source = dive.calibration_source;
  if (dive.calibration_source == project::CalibrationSource::FromDive)
    d.calibration_from = dive.calibration_dive;
  if (dive.calibration_source == project::CalibrationSource::Params)
    d.calibration_from = dive.calibration_params;
  d.has_verdict = run.calibration.params.has_quality;
  d.verdict = run.calibration.params.quality.verdict;
  for (std::size_t i = 0; i < run.calibration.foms.size(); ++i)
    d.foms.push_back(fomTableRow(run, i));
  d.warnings = runWarnings(run);
  return d;
}

// The corrections of each dive's profiles: corrections follow the merged survey's line names,
// whose dives dive_of_line gives.
CampaignLevelling levellingSummary(const project::Campaign& campaign,
                                   const project::MergeReport& merge) {
  const levelling::LevelResult& result = merge.levelling->result;
  CampaignLevelling s;
  s.model = result.model;
  s.hold_profile = result.hold_profile;
  s.before = result.before;
  s.after = result.after;
  for (const project::Dive& dive : campaign.dives) {
    DiveLevelling d;
    d.dive = dive.name;
    double sum_nT = 0, max_abs_nT = 0, max_drift = 0;
    for (std::size_t k = 0; k < result.corrections.size(); ++k) {
      if (k >= merge.dive_of_line.size() || merge.dive_of_line[k] != dive.name) continue;
      ++d.profiles;
      const levelling::ProfileCorrection& c = result.corrections[k];
      if (!c.solved) continue;
      ++d.solved;
      sum_nT += c.offset_nT;
      max_abs_nT = std::max(max_abs_nT, std::abs(c.offset_nT));
      max_drift = std::max(max_drift, std::abs(c.drift_nT_per_s) * 3600);
    }
    d.mean_offset_nT = d.solved ? sum_nT / static_cast<double>(d.solved) : kNaN;
    d.max_abs_offset_nT = d.solved ? max_abs_nT : kNaN;
    d.max_abs_drift_nT_per_h = d.solved ? max_drift : kNaN;
    s.dives.push_back(d);
  }
  return s;
}

// Each dive's samples in the mosaic's zone, a point kept when it is `step_m` from the last one
// kept on its profile, so that a day-long dive draws as a few thousand vertices.
std::vector<DiveTrack> diveTracks(const project::Campaign& campaign,
                                  const project::MergeReport& merge, const gridding::Grid& mosaic) {
  std::vector<DiveTrack> tracks(campaign.dives.size());
  const processing::ProcessedSurvey& survey = merge.survey;
  if (mosaic.cols <= 0 || survey.lat_deg.empty()) return tracks;
  std::vector<int> dive_of_line;
  for (const std::string& name : merge.dive_of_line) {
    const auto dive = std::find_if(campaign.dives.begin(), campaign.dives.end(),
                                   [&](const project::Dive& d) { return d.name == name; });
    dive_of_line.push_back(
        dive == campaign.dives.end() ? -1 : static_cast<int>(dive - campaign.dives.begin()));
  }
  const double step_m = std::max(mosaic.cols, mosaic.rows) * mosaic.cell_m / 600.0;
  const gridding::UtmZone zone{mosaic.utm_zone, mosaic.northern};
  int last_line = -1;
  double last_e = kNaN, last_n = kNaN;
  for (std::size_t i = 0; i < survey.time_s.size(); ++i) {
    const int line = survey.line[i];
    if (line < 0 || static_cast<std::size_t>(line) >= dive_of_line.size() ||
        dive_of_line[static_cast<std::size_t>(line)] < 0)
      continue;
    double e = 0, n = 0;
    if (!std::isfinite(survey.lat_deg[i]) || !std::isfinite(survey.lon_deg[i])) continue;
    gridding::toUtm(zone, survey.lat_deg[i], survey.lon_deg[i], e, n);
    DiveTrack& track = tracks[static_cast<std::size_t>(dive_of_line[line])];
    if (line != last_line) {
      if (!track.east_m.empty()) {
        track.east_m.push_back(kNaN);
        track.north_m.push_back(kNaN);
      }
    } else if (std::hypot(e - last_e, n - last_n) < step_m) {
      continue;
    }
    track.east_m.push_back(e);
    track.north_m.push_back(n);
    last_line = line;
    last_e = e;
    last_n = n;
  }
  return tracks;
}

void describeCampaign(const project::Campaign& campaign, const project::CampaignReport& run,
                      CampaignReportData& r) {
  r.software_version = AUVMAG_VERSION;
  r.campaign_path = campaign.path;
  r.survey = campaign.survey;
  r.survey_name = campaign.survey.name.empty()
                      ? std::filesystem::path(campaign.path).stem().string()
                      : campaign.survey.name;
  r.start_s = std::numeric_limits<double>::infinity();
  r.end_s = -std::numeric_limits<double>::infinity();
  for (const DiveReport& d : r.dives) {
    r.samples += d.samples;
    if (d.samples == 0) continue;
    r.start_s = std::min(r.start_s, d.start_s);
    r.end_s = std::max(r.end_s, d.end_s);
  }
  if (!std::isfinite(r.start_s)) r.start_s = r.end_s = kNaN;
  project::latLonBounds(run.merge.survey.lat_deg, run.merge.survey.lon_deg, r.lat_min_deg,
                        r.lat_max_deg, r.lon_min_deg, r.lon_max_deg);
}

}  // namespace

CampaignReportData campaignReport(const project::Campaign& campaign,
                                  const project::CampaignReport& run) {
  CampaignReportData r;
  for (std::size_t k = 0; k < campaign.dives.size() && k < run.dives.size(); ++k) {
    r.dives.push_back(diveReport(campaign.dives[k], run.dives[k]));
    r.written.insert(r.written.end(), run.dives[k].written.begin(), run.dives[k].written.end());
  }
  describeCampaign(campaign, run, r);
  const project::MergeReport& merge = run.merge;
  r.crossovers = merge.split;
  if (merge.levelling) r.levelling = levellingSummary(campaign, merge);
  r.mosaic = {campaign.grid.field, merge.mosaic};
  std::tie(r.colour_lo_nT, r.colour_hi_nT) = quantileRange({&r.mosaic.grid}, 0.02, 0.98);
  r.tracks = diveTracks(campaign, merge, merge.mosaic);
  r.warnings = merge.warnings;
  for (const project::CampaignCrossoverTable& x : r.crossovers) {
    if (x.all.skipped_nan > 0) r.warnings.push_back(skippedCrossingsWarning(x.all));
  }
  r.written.insert(r.written.end(), merge.written.begin(), merge.written.end());
  return r;
}

}  // namespace auvmag::report
