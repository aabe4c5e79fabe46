#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <tuple>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/time.hpp"
#include "crossovers/crossovers.hpp"
#include "io/dive_log.hpp"
#include "processing/processed_csv.hpp"
#include "project/campaign.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using auvmag::testing::fileText;
namespace project = auvmag::project;

namespace {

// Four short dives of one plan on four days: each dive's tie lines cross the others' lines.
std::string simulateDives(const fs::path& dir) {
  std::string foms;
  for (int k = 0; k < 4; ++k) {
    auto config = auvmag::simulation::preset("nemosens");
    config.survey.lines = 4;
    config.survey.line_length_m = 200;
    config.survey.tie_lines = 2;
    config.start_s += 86400.0 * k;
    const auto dive = auvmag::simulation::simulate(config, 20 + k);
    auvmag::simulation::writeSimulation(dive, (dir / ("d" + std::to_string(k + 1))).string());
    const auto& fom = dive.truth.foms.at(0);
    foms += (k ? ", \"" : "\"") + auvmag::formatIsoTime(fom.start_s, 3) + "/" +
            auvmag::formatIsoTime(fom.end_s, 3) + "\"";
  }
  return foms;
}

const char* kGiven = R"({"model": "olsen9", "S": [1.01, 0.99, 1], "u_deg": [0, 0, 0],
 "O_nT": [100, -50, 25], "sigma": {"S": [0, 0, 0], "u_deg": [0, 0, 0], "O_nT": [0, 0, 0]},
 "reference": "IGRF-14", "foms": [], "warnings": []})";

project::Campaign writeCampaign(const fs::path& dir, const std::string& foms) {
  std::ofstream(dir / "given.json") << kGiven;
  std::ofstream(dir / "campaign.json") << R"({
    "survey": {"name": "Four dives"},
    "defaults": {"grid": {"cell_m": 2.0}, "crossovers": {"fields": ["tmi_cal", "anomaly"]}},
    "dives": [
      {"name": "D01", "logs": ["d1/log.csv"], "calibration": {"foms": [)" +
                                              foms.substr(0, foms.find(',')) + R"(]}},
      {"name": "D02", "logs": ["d2/log.csv"], "calibration": {"foms": ["FOM2"]}},
      {"name": "D03", "logs": ["d3/log.csv"], "calibration": {"from_dive": "D01"}},
      {"name": "D04", "logs": ["d4/log.csv"], "calibration": {"params": "given.json"}}
    ],
    "crossovers": {"fields": ["tmi_cal", "anomaly"]},
    "levelling": {"model": "constant"},
    "grid": {"cell_m": 2.0},
    "outputs": {"dir": "out"}
  })";
  // D02's own FoM, the second of the list.
  std::string text = fileText(dir / "campaign.json");
  const std::size_t second = foms.find(", ") + 3;
  text.replace(text.find("FOM2"), 4, foms.substr(second, foms.find('"', second) - second));
  std::ofstream(dir / "campaign.json") << text;
  return project::readCampaign((dir / "campaign.json").string());
}

// run.json without its times: the one part of a product allowed to differ between runs.
std::string withoutTimes(const std::string& text) {
  return std::regex_replace(text, std::regex("\"(started|finished)_utc\": \"[^\"]*\""), "");
}

std::vector<fs::path> productFiles(const fs::path& root) {
  std::vector<fs::path> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out.push_back(fs::relative(e.path(), root));
  std::sort(out.begin(), out.end());
  return out;
}

// The field along one profile of a dive's processed.csv at time t (linear between samples).
double valueAt(const auvmag::processing::ProcessedSurvey& s, const std::string& line,
               const std::string& field, double t) {
  const auto name = std::find(s.line_names.begin(), s.line_names.end(), line);
  REQUIRE(name != s.line_names.end());
  const auto index = static_cast<std::int32_t>(name - s.line_names.begin());
  const auto& v = s.field(field);
  for (std::size_t i = 0; i + 1 < s.size(); ++i) {
    if (s.line[i] != index || s.line[i + 1] != index) continue;
    if (s.time_s[i] <= t && t <= s.time_s[i + 1]) {
      const double f = (t - s.time_s[i]) / (s.time_s[i + 1] - s.time_s[i]);
      return v[i] + f * (v[i + 1] - v[i]);
    }
  }
  FAIL("no segment of " << line << " at " << t);
  return NAN;
}

// One crossing of two dives: each side's value is its dive's processed.csv along the profile.
void checkInterDiveCrossing(const project::Campaign& c,
                            const auvmag::crossovers::CrossoverResult& result,
                            const std::vector<std::string>& dive_of_line) {
  const auto inter = std::find_if(result.crossings.begin(), result.crossings.end(), [&](auto& x) {
    return dive_of_line[std::size_t(x.line_a)] != dive_of_line[std::size_t(x.line_b)];
  });
  REQUIRE(inter != result.crossings.end());
  for (const auto& [line, t, value] :
       {std::tuple{inter->line_a, inter->time_a_s, inter->value_a},
        std::tuple{inter->line_b, inter->time_b_s, inter->value_b}}) {
    const std::string& name = result.line_names[std::size_t(line)];
    const std::string dive = name.substr(0, name.find('/'));
    INFO(name);
    REQUIRE(dive == dive_of_line[std::size_t(line)]);
    const auto own =
        auvmag::processing::readProcessedCsv(c.dives[c.diveIndex(dive)].project.outputs.processed);
    REQUIRE(valueAt(own, name.substr(dive.size() + 1), "tmi_cal", t) == Approx(value).margin(1e-6));
  }
}

// D04 applied given.json: tmi_cal = |diag(1/S) (h − O)| (u = 0, so P = I) on its samples.
void checkGivenParams(const project::Campaign& c) {
  const auto log = auvmag::io::readDiveLog(c.dives[3].project.logs, c.dives[3].project.read);
  const auto own = auvmag::processing::readProcessedCsv(c.dives[3].project.outputs.processed);
  REQUIRE(own.size() == log.size());
  const auto& tmi_cal = own.field("tmi_cal");
  for (std::size_t i : {std::size_t{10}, log.size() / 2, log.size() - 3}) {
    const double x = (log.mag_x_nT[i] - 100) / 1.01, y = (log.mag_y_nT[i] + 50) / 0.99,
                 z = log.mag_z_nT[i] - 25;
    REQUIRE(tmi_cal[i] == Approx(std::sqrt(x * x + y * y + z * z)).margin(1e-3));
  }
}

}  // namespace

namespace {

// D03 is calibrated on D01's logs: its run.json lists them among its inputs, hashed as D01's
// own run.json hashes them, beside its own log.
void checkFittedOn(const fs::path& dir) {
  const auto inputs = [&](const char* dive) {
    return nlohmann::json::parse(fileText(dir / "out" / dive / "run.json"))["inputs"];
  };
  const auto find = [](const nlohmann::json& list, const std::string& role) {
    for (const auto& f : list)
      if (f["role"] == role) return f;
    FAIL("no input " << role << " in " << list.dump());
    return nlohmann::json();
  };
  const nlohmann::json d01 = inputs("D01"), d03 = inputs("D03");
  const nlohmann::json source = find(d03, "calibration.from_dive D01 logs[0]");
  CHECK(source["path"] == "d1/log.csv");
  CHECK(source["sha256"] == find(d01, "logs[0]")["sha256"]);
  CHECK(source["size_bytes"] == fs::file_size(dir / "d1/log.csv"));
  CHECK(find(d03, "logs[0]")["path"] == "d3/log.csv");
  for (const auto& f : d01) CHECK(f["role"].get<std::string>().rfind("calibration.", 0) != 0);
}

}  // namespace

TEST_CASE("campaigns: dives in parallel give the bytes of dives one by one, split crossings") {
  const fs::path dir = auvmag::testing::freshOutputDir("campaign_run");
  const project::Campaign c = writeCampaign(dir, simulateDives(dir));
  REQUIRE(c.dives.size() == 4);

  // The merge before the dives: which dive is missing and how to make it.
  REQUIRE_THROWS_WITH(project::mergeCampaign(c), Catch::Contains("dive D01 (1) has no products") &&
                                                     Catch::Contains("--dive 1` first"));

  const project::CampaignReport parallel = project::runCampaign(c, 2);
  fs::rename(dir / "out", dir / "out_parallel");
  for (std::size_t i = 0; i < c.dives.size(); ++i) project::runDive(c, i);
  const project::MergeReport m = project::mergeCampaign(c);
  const auto files = productFiles(dir / "out");
  REQUIRE(files == productFiles(dir / "out_parallel"));
  REQUIRE(files.size() == 4 * 7 + 7);
  for (const fs::path& f : files) {
    INFO(f);
    const std::string a = fileText(dir / "out" / f), b = fileText(dir / "out_parallel" / f);
    REQUIRE(!a.empty());
    if (f.filename() == "run.json") {
      REQUIRE(withoutTimes(a) == withoutTimes(b));
    } else {
      REQUIRE(a == b);
    }
  }
  REQUIRE(parallel.merge.crossovers.tables.size() == m.crossovers.tables.size());

  // FromDive: D01's params.json to the byte; Params: the given file as it is.
  REQUIRE(fileText(dir / "out/D03/params.json") == fileText(dir / "out/D01/params.json"));
  REQUIRE(fileText(dir / "out/D04/params.json") == kGiven);
  REQUIRE(fileText(dir / "out/D02/params.json") != fileText(dir / "out/D01/params.json"));
  checkFittedOn(dir);

  // Profiles renamed <dive>/<line>, in dive order; anomaly_lev levelled across the dives.
  REQUIRE(m.survey.line_names.front().rfind("D01/", 0) == 0);
  REQUIRE(m.survey.line_names.back().rfind("D04/", 0) == 0);
  REQUIRE(m.dive_samples.size() == 4);
  std::size_t samples = 0;
  for (std::size_t n : m.dive_samples) samples += n;
  REQUIRE(m.survey.size() == samples);
  REQUIRE(m.levelling.has_value());
  REQUIRE(m.levelling->result.corrections.size() == m.survey.line_names.size());
  REQUIRE(m.split.size() == 3);  // tmi_cal, anomaly, anomaly_lev
  REQUIRE(m.split.back().field == "anomaly_lev");
  REQUIRE(fs::exists(dir / "out/campaign/mosaic.tif"));

  for (const project::CampaignCrossoverTable& t : m.split) {
    INFO(t.field);
    REQUIRE(t.intra_dive.count + t.inter_dive.count == t.all.count);
    REQUIRE(t.inter_dive.count > 0);
  }
  // Intra-dive crossings of each dive: those of its own processed.csv.
  const auto& tmi_cal = m.crossovers.tables.at(0).result;
  REQUIRE(tmi_cal.field == "tmi_cal");
  std::size_t intra = 0;
  for (const project::Dive& d : c.dives) {
    const auto own = auvmag::crossovers::findCrossovers(
        auvmag::processing::readProcessedCsv(d.project.outputs.processed), "tmi_cal");
    std::size_t in_merge = 0;
    for (const auto& x : tmi_cal.crossings)
      in_merge += m.dive_of_line[std::size_t(x.line_a)] == d.name &&
                  m.dive_of_line[std::size_t(x.line_b)] == d.name;
    INFO(d.name);
    REQUIRE(own.crossings.size() > 0);
    REQUIRE(in_merge == own.crossings.size());
    intra += in_merge;
  }
  REQUIRE(intra == m.split.at(0).intra_dive.count);

  checkInterDiveCrossing(c, tmi_cal, m.dive_of_line);
  checkGivenParams(c);

  // A dive's processed.csv spoilt after its run: the merge names the file and the line.
  const std::string processed = c.dives[1].project.outputs.processed;
  std::string text = fileText(processed);
  std::size_t line5 = 0;
  for (int k = 0; k < 4; ++k) line5 = text.find('\n', line5) + 1;
  text.replace(text.find(',', line5) + 1, 0, "x");
  std::ofstream(processed, std::ios::binary) << text;
  REQUIRE_THROWS_WITH(project::mergeCampaign(c), Catch::StartsWith(processed + ":5:"));
}

TEST_CASE("campaigns: a failing dive is named, Cancel stops every dive") {
  const fs::path dir = auvmag::testing::freshOutputDir("campaign_run_stop");
  auto config = auvmag::simulation::preset("nemosens");
  config.survey.lines = 2;
  config.survey.line_length_m = 100;
  config.survey.tie_lines = 1;
  const auto dive = auvmag::simulation::simulate(config, 3);
  auvmag::simulation::writeSimulation(dive, (dir / "d1").string());
  const auto& fom = dive.truth.foms.at(0);
  const std::string foms = "[\"" + auvmag::formatIsoTime(fom.start_s, 3) + "/" +
                           auvmag::formatIsoTime(fom.end_s, 3) + "\"]";
  const auto campaign = [&](const char* file, const char* second_log) {
    std::ofstream(dir / file) << R"({"dives": [
      {"name": "D01", "logs": ["d1/log.csv"], "calibration": {"foms": )" +
                                     foms + R"(}},
      {"name": "D02", "logs": [")" + second_log +
                                     R"("], "calibration": {"foms": )" + foms + R"(}}]})";
    return project::readCampaign((dir / file).string());
  };

  auvmag::Progress cancelled;
  cancelled.cancel();
  REQUIRE_THROWS_AS(project::runCampaign(campaign("twice.json", "d1/log.csv"), 2, &cancelled),
                    auvmag::Cancelled);
  // Each dive cancelled at its first report, or never started once a dive was cancelled.
  REQUIRE(fileText(dir / "out/D01/run.json").find("\"status\": \"cancelled\"") !=
          std::string::npos);
  const std::string second = fileText(dir / "out/D02/run.json");
  REQUIRE((second.empty() || second.find("\"status\": \"cancelled\"") != std::string::npos));

  const project::Campaign c = campaign("campaign.json", "d2/log.csv");
  REQUIRE_THROWS_WITH(project::runCampaign(c, 1),
                      Catch::StartsWith((dir / "campaign.json").string() + ": dive D02: ") &&
                          Catch::Contains("d2/log.csv"));
}
