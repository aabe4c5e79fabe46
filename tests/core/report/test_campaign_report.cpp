// core/report: the campaign report's model, from a hand-made runCampaign result whose every
// number is known (tests/campaign_report_fixture.hpp).

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "campaign_report_fixture.hpp"
#include "report/campaign_report.hpp"

using Catch::Matchers::WithinAbs;

TEST_CASE("campaignReport: dives, sources and each dive's Table 1 from its params.json") {
  const auto [campaign, run] = auvmag::testing::handMadeCampaign();
  const auvmag::report::CampaignReportData r = auvmag::report::campaignReport(campaign, run);
  REQUIRE(r.survey_name == "Golfe 2026");
  REQUIRE(r.survey.client == "SHOM");
  REQUIRE(r.dives.size() == 3);
  REQUIRE(r.samples == 9);
  REQUIRE(r.start_s == 1714554000);
  REQUIRE(r.end_s == 1714726800 + 3600);

  const auto& d1 = r.dives[0];
  REQUIRE(d1.name == "D01");
  REQUIRE(d1.log_files == std::vector<std::string>{"/data/1714554000.csv"});
  REQUIRE(d1.profiles == 2);
  REQUIRE(d1.calibration_source == auvmag::project::CalibrationSource::Own);
  REQUIRE(d1.has_verdict);
  REQUIRE(d1.verdict == auvmag::calibration::Verdict::Poor);
  REQUIRE(d1.foms.size() == 1);
  REQUIRE(d1.foms[0].record.std_raw_nT == 41.25);
  REQUIRE(d1.foms[0].record.std_cal_nT == 1.25);
  REQUIRE(d1.foms[0].heading_effect_raw_nT == 82.5);
  REQUIRE(d1.foms[0].heading_effect_cal_nT == 2.5);
  REQUIRE(d1.foms[0].interval.start_s == 1714554060);
  REQUIRE(d1.foms[0].time_s.empty());  // a table row, not a figure's samples

  REQUIRE(r.dives[1].calibration_source == auvmag::project::CalibrationSource::FromDive);
  REQUIRE(r.dives[1].calibration_from == "D01");
  REQUIRE(r.dives[2].calibration_source == auvmag::project::CalibrationSource::Params);
  REQUIRE(r.dives[2].calibration_from == "/survey/params/spring.json");
  REQUIRE(r.dives[2].foms.empty());
  REQUIRE_FALSE(r.dives[2].has_verdict);

  REQUIRE(r.dives[1].warnings.size() == 1);
  REQUIRE(r.dives[1].warnings[0].text == "D02: a gap of 12 s");
  REQUIRE(r.written == std::vector<std::string>{"/survey/out/D01/processed.csv",
                                                "/survey/out/campaign/mosaic.tif"});
}

TEST_CASE("campaignReport: Table 2 as split, its skipped crossings warned, levelling by dive") {
  const auto [campaign, run] = auvmag::testing::handMadeCampaign();
  const auvmag::report::CampaignReportData r = auvmag::report::campaignReport(campaign, run);
  REQUIRE(r.crossovers.size() == 1);
  const auto& x = r.crossovers[0];
  REQUIRE(x.intra_dive.count + x.inter_dive.count == x.all.count);
  REQUIRE(x.all.std_nT == 2.5);
  REQUIRE(x.inter_dive.mean_nT == 0.875);
  REQUIRE(r.warnings == std::vector<std::string>{
                            "D02/L1 crosses no other profile: left unlevelled",
                            "3 crossings of anomaly left out: the field is empty (NaN) there"});

  REQUIRE(r.levelling);
  REQUIRE(r.levelling->before.std_nT == 4.75);
  REQUIRE(r.levelling->after.std_nT == 0.625);
  const auto& l = r.levelling->dives;
  REQUIRE(l.size() == 3);
  REQUIRE(l[0].profiles == 2);
  REQUIRE(l[0].solved == 2);
  REQUIRE(l[0].mean_offset_nT == -0.75);
  REQUIRE(l[0].max_abs_offset_nT == 3.0);
  REQUIRE_THAT(l[0].max_abs_drift_nT_per_h, WithinAbs(3.6, 1e-12));
  REQUIRE(l[1].profiles == 1);
  REQUIRE(l[1].solved == 0);
  REQUIRE(std::isnan(l[1].mean_offset_nT));
  REQUIRE(l[2].profiles == 0);
}

TEST_CASE("campaignReport: each dive's track thinned on the mosaic, broken between profiles") {
  const auto [campaign, run] = auvmag::testing::handMadeCampaign();
  const auvmag::report::CampaignReportData r = auvmag::report::campaignReport(campaign, run);
  REQUIRE(r.mosaic.field == "anomaly_lev");
  // 220 columns of −11 … 10.9 nT, 40 cells each: order statistics 175.98 and 8623.02 of 8800
  // fall in columns 4 and 215.
  REQUIRE_THAT(r.colour_lo_nT, WithinAbs(-10.6, 1e-9));
  REQUIRE_THAT(r.colour_hi_nT, WithinAbs(10.5, 1e-9));
  REQUIRE(r.tracks.size() == 3);
  const auto& t1 = r.tracks[0];
  const auto breaks =
      std::count_if(t1.east_m.begin(), t1.east_m.end(), [](double v) { return std::isnan(v); });
  REQUIRE(breaks == 1);
  // 440 m / 600 = 0.73 m: the 1 m samples all kept, 401 a profile.
  REQUIRE(t1.east_m.size() == 2 * 401 + 1);
  REQUIRE(r.tracks[1].east_m.size() == 401);
  REQUIRE(r.tracks[2].east_m.empty());
  // D02/L1 is 40 m north of D01/L1, along the mosaic's rows.
  REQUIRE_THAT(r.tracks[1].north_m.front() - t1.north_m.front(), WithinAbs(40, 0.5));
  // 400 m on the sphere the fixture's degrees are of, 0.3 % longer in UTM 2° off its meridian.
  REQUIRE_THAT(t1.east_m[400] - t1.east_m[0], WithinAbs(401.2, 0.2));
}
