#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "project/campaign.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using auvmag::project::CalibrationSource;
using auvmag::project::readCampaign;

namespace {

const char* kFom = R"("2031-01-01T00:00:00Z/2031-01-01T00:05:00Z")";

fs::path writeCampaign(const fs::path& dir, const std::string& text) {
  const fs::path p = dir / "campaign.json";
  std::ofstream(p) << text;
  return p;
}

// The message of readCampaign's InputError on `text`, or "" when it reads.
std::string errorOf(const fs::path& dir, const std::string& text) {
  try {
    readCampaign(writeCampaign(dir, text).string());
  } catch (const auvmag::Error& e) {
    return e.what();
  }
  return "";
}

std::string dives(const std::string& second_dive) {
  return std::string(R"({"dives": [{"name": "D01", "logs": ["d1.csv"],
    "calibration": {"foms": [)") +
         kFom + "]}}, " + second_dive + "]}";
}

}  // namespace

TEST_CASE("campaign files: defaults under each dive's keys, sources and products") {
  const fs::path dir = auvmag::testing::freshOutputDir("campaign_json_read");
  fs::copy_file(fs::path(AUVMAG_TEST_DATA_DIR) / "project" / "params_identity.json",
                dir / "given.json");
  const auto c = readCampaign(writeCampaign(dir, std::string(R"({
    "survey": {"name": "Harbour 2031", "client": "Port"},
    "defaults": {"processing": {"lowpass_Hz": 0.5, "order": 4},
                 "calibration": {"foms": [)") + kFom +
                                                     R"(], "loss": "huber"},
                 "grid": {"cell_m": 2.0}},
    "dives": [
      {"name": "D01", "logs": ["logs/d1.csv"]},
      {"name": "D02", "logs": ["logs/d2a.csv", "logs/d2b.csv"],
       "processing": {"order": 2}, "calibration": {"from_dive": "D01"}},
      {"name": "D-3_x", "logs": ["logs/d3.csv"], "calibration": {"params": "given.json"},
       "grid": null}
    ],
    "levelling": {"model": "drift"},
    "grid": {"cell_m": 3.0},
    "outputs": {"dir": "products"}
  })")
                                  .string());
  REQUIRE(c.dives.size() == 3);
  REQUIRE(c.survey.name == "Harbour 2031");
  const auto& d1 = c.dives[0].project;
  REQUIRE(d1.logs == std::vector<std::string>{(dir / "logs/d1.csv").string()});
  REQUIRE(d1.processing.options.filter.lowpass_Hz == 0.5);
  REQUIRE(d1.processing.options.filter.order == 4);
  REQUIRE(d1.calibration.fit.loss == auvmag::calibration::RobustLoss::Huber);
  REQUIRE(d1.grid.options.cell_m == 2.0);
  REQUIRE(d1.survey.client == "Port");
  REQUIRE(d1.outputs.dir == (dir / "products/D01").string());
  REQUIRE(d1.outputs.processed == (dir / "products/D01/processed.csv").string());
  REQUIRE(c.dives[0].calibration_source == CalibrationSource::Own);

  // Key by key: the dive's order over the default's, the default's lowpass kept.
  const auto& d2 = c.dives[1];
  REQUIRE(d2.project.logs.size() == 2);
  REQUIRE(d2.project.processing.options.filter.order == 2);
  REQUIRE(d2.project.processing.options.filter.lowpass_Hz == 0.5);
  REQUIRE(d2.calibration_source == CalibrationSource::FromDive);
  REQUIRE(d2.calibration_dive == "D01");
  // Fitted with D01's settings, so its params.json is D01's.
  REQUIRE(d2.project.calibration.foms.size() == 1);
  REQUIRE(d2.project.calibration.fit.loss == auvmag::calibration::RobustLoss::Huber);

  const auto& d3 = c.dives[2];
  REQUIRE(d3.calibration_source == CalibrationSource::Params);
  REQUIRE(d3.calibration_params == (dir / "given.json").string());
  REQUIRE(d3.project.calibration.params == (dir / "given.json").string());
  // null removes the default (RFC 7386): the project's own default cell.
  REQUIRE(d3.project.grid.options.cell_m == 1.5);

  REQUIRE(c.levelling.enabled);
  REQUIRE(c.levelling.options.model == auvmag::levelling::LevelModel::Drift);
  REQUIRE(c.grid.options.cell_m == 3.0);
  REQUIRE(c.grid.field == "anomaly_lev");  // levelled and no field given
  REQUIRE(c.outputs.dir == (dir / "products").string());
  REQUIRE(c.outputs.processed == (dir / "products/campaign/processed.csv").string());
  REQUIRE(c.outputs.grid == (dir / "products/campaign/mosaic.tif").string());
  REQUIRE(c.outputs.params.empty());

  REQUIRE(c.diveIndex("D02") == 1);
  REQUIRE(auvmag::project::resolveDive(c, "3") == 2);
  REQUIRE(auvmag::project::resolveDive(c, "D01") == 0);
  REQUIRE_THROWS_WITH(auvmag::project::resolveDive(c, "4"), Catch::Contains("has dives 1 to 3"));
  REQUIRE_THROWS_WITH(auvmag::project::resolveDive(c, "0"), Catch::Contains("has dives 1 to 3"));
  REQUIRE_THROWS_WITH(auvmag::project::resolveDive(c, "D9"),
                      Catch::Contains("no dive named \"D9\" (the dives: D01, D02, D-3_x)"));
  REQUIRE(auvmag::project::isCampaignFile((dir / "campaign.json").string()));
  REQUIRE_FALSE(auvmag::project::isCampaignFile((dir / "given.json").string()));
}

TEST_CASE("campaign files: each error names the campaign file and the key path") {
  const fs::path dir = auvmag::testing::freshOutputDir("campaign_json_errors");
  const std::string file = (dir / "campaign.json").string();
  const auto has = [&](const std::string& text, const std::string& message) {
    const std::string e = errorOf(dir, text);
    INFO(e);
    REQUIRE(e.rfind(file + ":", 0) == 0);
    REQUIRE(e.find(message) != std::string::npos);
  };
  has(dives(R"({"name": "D02", "logs": ["d2.csv"], "calibration": {"from_dive": "D9"}})"),
      "key \"dives[1].calibration.from_dive\": no dive named \"D9\"");
  has(dives(R"({"name": "D03", "logs": ["d3.csv"], "calibration": {"from_dive": "D03"}})"),
      "key \"dives[1].calibration.from_dive\": dive \"D03\" takes its calibration from elsewhere");
  has(dives(R"({"name": "D01", "logs": ["d2.csv"]})"),
      "key \"dives[1].name\": \"D01\" is the name of an earlier dive");
  has(dives(R"({"name": "d01", "logs": ["d2.csv"]})"), "is the name of an earlier dive");
  has(dives(R"({"name": "D 2", "logs": ["d2.csv"]})"),
      "key \"dives[1].name\": expected a name of letters");
  has(dives(R"({"name": "7", "logs": ["d2.csv"]})"), "digits alone");
  has(dives(R"({"name": "campaign", "logs": ["d2.csv"]})"), "names the merge's folder");
  has(dives(R"({"name": "D02"})"), "key \"dives[1].logs\": a dive needs its dive logs");
  has(dives(R"({"name": "D02", "logs": ["d2.csv"], "gird": {}})"),
      "key \"dives[1].gird\": unknown key");
  has(dives(R"({"name": "D02", "logs": ["d2.csv"], "processing": {"order": 20}})"),
      "key \"dives[1].processing.order\": must be between 1 and 10");
  has(dives(R"({"name": "D02", "logs": ["d2.csv"], "calibration": {"params": "none.json"}})"),
      "key \"dives[1].calibration.params\": cannot read");
  has(dives(
          R"({"name": "D02", "logs": ["d2.csv"], "calibration": {"params": "p.json", "loss": "huber"}})"),
      "key \"dives[1].calibration.loss\": unknown key");
  has(R"({"defaults": {"grid": {"cell_m": -1}}, "dives": [{"name": "D01", "logs": ["a.csv"],
      "calibration": {"foms": "detect"}}]})",
      "key \"defaults.grid.cell_m\": must be between");
  has(R"({"defaults": {"logs": ["a.csv"]}, "dives": []})", "key \"defaults.logs\": unknown key");
  has(R"({"dives": []})", "key \"dives\": expected a list of dives");
  has(R"({"dives": [{"name": "D01", "logs": ["a.csv"]}], "grid": {"method": "magic"}})",
      "key \"grid.method\"");
  has(R"({"dives": [{"name": "D01", "logs": ["a.csv"]}], "outputs": {"dir": "o", "grid": "x"}})",
      "key \"outputs.grid\": unknown key");
  has(R"({"dives": [{"name": "D01", "logs": ["a.csv"]}], "outputs": {"dir": "."}, "defaults":
      {"targets": "campaign/crossovers.csv"}})",
      "the merge: outputs.crossovers");
  // The line of the offending key, not the composed project's.
  const std::string e = errorOf(dir, dives("\n\n{\"name\": \"D02\", \"logs\": [\"d2.csv\"],\n"
                                           "\"processing\": {\"order\": 0}}"));
  REQUIRE(e.rfind(file + ":5:", 0) == 0);
}
