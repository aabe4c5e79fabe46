// core/report: the campaign report's model, from a hand-made runCampaign result whose every
// number is known (tests/campaign_report_fixture.hpp), and from a campaign of three simulated
// dives run for real, against the files it wrote.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "calibration/params_json.hpp"
#include "campaign_report_fixture.hpp"
#include "common/time.hpp"
#include "report/campaign_report.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;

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

namespace {

// Three simulated nemosens dives a day apart over the same ground (seeds 1–3, six lines and two
// ties each): D01 and D02 calibrated on their own FoM, D03 with D01's; levelled together.
auvmag::project::Campaign simulatedCampaign(const fs::path& dir) {
  std::string dives;
  for (int k = 1; k <= 3; ++k) {
    auvmag::simulation::SimulationConfig config = auvmag::simulation::preset("nemosens");
    config.start_s += 86400.0 * (k - 1);
    config.survey.lines = 6;
    config.survey.tie_lines = 2;
    const auto dive = auvmag::simulation::simulate(config, static_cast<std::uint64_t>(k));
    const std::string name = "D0" + std::to_string(k);
    auvmag::simulation::writeSimulation(dive, (dir / name).string());
    const auto& fom = dive.truth.foms.at(0);
    const std::string calibration = k == 3
                                        ? R"({"from_dive": "D01"})"
                                        : R"({"foms": [")" + auvmag::formatIsoTime(fom.start_s, 3) +
                                              "/" + auvmag::formatIsoTime(fom.end_s, 3) + R"("]})";
    dives += std::string(k > 1 ? ", " : "") + R"({"name": ")" + name + R"(", "logs": [")" + name +
             R"(/log.csv"], "calibration": )" + calibration + "}";
  }
  std::ofstream(dir / "campaign.json")
      << R"({"survey": {"name": "Toulon 2024"}, "dives": [)" + dives +
             R"(], "levelling": {"model": "constant"}, "outputs": {"dir": "out"}})";
  return auvmag::project::readCampaign((dir / "campaign.json").string());
}

}  // namespace

TEST_CASE("campaignReport of a run campaign: the numbers of its params.json and summary") {
  const fs::path dir = auvmag::testing::freshOutputDir("campaign_report_run");
  const auvmag::project::Campaign campaign = simulatedCampaign(dir);
  const auvmag::report::CampaignReportData r =
      auvmag::report::campaignReport(campaign, auvmag::project::runCampaign(campaign, 2));
  REQUIRE(r.dives.size() == 3);
  for (std::size_t k = 0; k < 2; ++k) {
    const auto params = auvmag::calibration::readParamsJson(
        (dir / "out" / r.dives[k].name / "params.json").string());
    REQUIRE(r.dives[k].foms.size() == params.foms.size());
    REQUIRE(r.dives[k].foms[0].record.std_raw_nT == params.foms[0].std_raw_nT);
    REQUIRE(r.dives[k].foms[0].record.std_cal_nT == params.foms[0].std_cal_nT);
    REQUIRE(r.dives[k].foms[0].record.std_cal_nT < 0.1 * params.foms[0].std_raw_nT);
    REQUIRE(r.dives[k].verdict == params.quality.verdict);
  }
  REQUIRE(r.dives[2].calibration_source == auvmag::project::CalibrationSource::FromDive);
  REQUIRE(r.dives[2].calibration_from == "D01");
  REQUIRE(r.samples == r.dives[0].samples + r.dives[1].samples + r.dives[2].samples);

  const auto summary = nlohmann::json::parse(
      auvmag::testing::fileText(dir / "out" / "campaign" / "crossovers_summary.json"));
  REQUIRE(r.crossovers.size() == summary.size());
  REQUIRE(r.crossovers.back().field == "anomaly_lev");
  for (std::size_t k = 0; k < r.crossovers.size(); ++k) {
    const auto& x = r.crossovers[k];
    const auto& j = summary[k];
    REQUIRE(x.field == j["field"]);
    REQUIRE(x.intra_dive.count + x.inter_dive.count == x.all.count);
    REQUIRE(x.inter_dive.count > 0);
    REQUIRE(x.all.count == j["count"].get<std::size_t>());
    REQUIRE(x.all.std_nT == j["std_nT"].get<double>());
    REQUIRE(x.intra_dive.std_nT == j["intra_dive"]["std_nT"].get<double>());
    REQUIRE(x.inter_dive.max_abs_nT == j["inter_dive"]["max_abs_nT"].get<double>());
    REQUIRE(x.inter_dive.mean_nT == j["inter_dive"]["mean_nT"].get<double>());
  }
  REQUIRE(r.levelling);
  std::size_t profiles = 0;
  for (const auto& d : r.levelling->dives) profiles += d.profiles;
  REQUIRE(profiles == r.dives[0].profiles + r.dives[1].profiles + r.dives[2].profiles);
  REQUIRE(r.mosaic.grid.cols > 0);
  for (const auto& t : r.tracks) REQUIRE(t.east_m.size() > 100);
}
