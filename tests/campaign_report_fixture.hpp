#pragma once
// A campaign of three dives and what runCampaign would return for it, made by hand with
// known numbers: D01 calibrated on its own FoM, D02 with D01's parameters, D03 with a
// params.json; three profiles (two of D01, one of D02) levelled together; a mosaic in UTM 31N
// with the profiles across it. For the campaign report's model and its PDF.

#include <cmath>
#include <string>
#include <utility>

#include "gridding/utm.hpp"
#include "project/campaign.hpp"

namespace auvmag::testing {

inline project::RunReport handMadeDiveRun(double start_s, double std_raw_nT, double std_cal_nT,
                                          const std::string& warning) {
  project::RunReport run;
  run.log.samples = 3;
  run.log.start_s = start_s;
  run.log.end_s = start_s + 3600;
  run.log.report.files = {"/data/" + std::to_string(static_cast<long long>(start_s)) + ".csv"};
  run.log.report.warnings = {warning};
  calibration::FomRecord record;
  record.interval = {start_s + 60, start_s + 360};
  record.samples = 3000;
  record.std_raw_nT = std_raw_nT;
  record.std_cal_nT = std_cal_nT;
  record.p2p_raw_nT = 4 * std_raw_nT;
  record.p2p_cal_nT = 4 * std_cal_nT;
  run.calibration.foms = {record.interval};
  run.calibration.quality.resize(1);
  run.calibration.params.foms = {record};
  run.calibration.params.has_quality = true;
  run.calibration.params.quality.verdict = calibration::Verdict::Poor;
  calibration::ResidualStats stats;
  stats.heading_effect_raw_nT = 2 * std_raw_nT;
  stats.heading_effect_cal_nT = 2 * std_cal_nT;
  run.calibration.result.final_stats = {stats};
  run.processing.processed.survey.line_names = {"L1", "L2"};
  return run;
}

// Three east-going profiles 20 m apart, 1 m between samples, 400 m long.
inline processing::ProcessedSurvey handMadeMergedSurvey() {
  processing::ProcessedSurvey s;
  s.line_names = {"D01/L1", "D01/L2", "D02/L1"};
  for (int line = 0; line < 3; ++line) {
    for (int k = 0; k <= 400; ++k) {
      s.time_s.push_back(1714554000.0 + line * 1000 + k);
      s.lat_deg.push_back(43.0 + line * 20 / 111120.0);
      s.lon_deg.push_back(5.0 + k / (111120.0 * std::cos(43.0 * M_PI / 180)));
      s.depth_m.push_back(30);
      s.line.push_back(line);
    }
  }
  return s;
}

inline std::pair<project::Campaign, project::CampaignReport> handMadeCampaign() {
  project::Campaign c;
  c.path = "/survey/campaign.json";
  c.survey.name = "Golfe 2026";
  c.survey.client = "SHOM";
  c.grid.field = "anomaly_lev";
  c.dives.resize(3);
  c.dives[0].name = "D01";
  c.dives[1].name = "D02";
  c.dives[1].calibration_source = project::CalibrationSource::FromDive;
  c.dives[1].calibration_dive = "D01";
  c.dives[2].name = "D03";
  c.dives[2].calibration_source = project::CalibrationSource::Params;
  c.dives[2].calibration_params = "/survey/params/spring.json";

  project::CampaignReport r;
  r.dives.push_back(handMadeDiveRun(1714554000, 41.25, 1.25, "D01: 3 rows skipped"));
  r.dives.push_back(handMadeDiveRun(1714640400, 41.25, 1.25, "D02: a gap of 12 s"));
  r.dives.push_back(handMadeDiveRun(1714726800, 0, 0, "D03: 1 row skipped"));
  r.dives[2].calibration.foms.clear();
  r.dives[2].calibration.params.foms.clear();
  r.dives[2].calibration.params.has_quality = false;
  r.dives[0].written = {"/survey/out/D01/processed.csv"};

  project::MergeReport& m = r.merge;
  m.survey = handMadeMergedSurvey();
  m.dive_of_line = {"D01", "D01", "D02"};
  pipeline::LevelOutcome levelled;
  levelled.result.corrections = {{"D01/L1", 1.5, 0, 0, 4, true},
                                 {"D01/L2", -3.0, 0.001, 0, 4, true},
                                 {"D02/L1", 0, 0, 0, 0, false}};
  levelled.result.before.count = 8;
  levelled.result.before.std_nT = 4.75;
  levelled.result.after.count = 8;
  levelled.result.after.std_nT = 0.625;
  m.levelling = levelled;
  project::CampaignCrossoverTable x;
  x.field = "anomaly";
  x.all = {"anomaly", 12, 2.5, 6.25, 0.5, 3};
  x.intra_dive = {"anomaly", 7, 1.75, 4.5, 0.25, 0};
  x.inter_dive = {"anomaly", 5, 3.25, 6.25, 0.875, 3};
  m.split = {x};
  gridding::Grid& g = m.mosaic;
  g.utm_zone = 31;
  g.cell_m = 2;
  g.cols = 220;
  g.rows = 40;
  double east_m = 0, north_m = 0;
  gridding::toUtm({31, true}, 43.0, 5.0, east_m, north_m);
  g.west_m = std::floor(east_m) - 20;
  g.north_m = std::floor(north_m) + 60;
  for (int k = 0; k < g.cols * g.rows; ++k) g.values.push_back((k % g.cols) / 10.0 - 11);
  m.warnings = {"D02/L1 crosses no other profile: left unlevelled"};
  m.written = {"/survey/out/campaign/mosaic.tif"};
  return {c, r};
}

}  // namespace auvmag::testing
