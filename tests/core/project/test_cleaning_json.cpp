// project.json "cleaning": written and read back, its mistakes placed at file:line:column, and
// `auvmag run` replaying it through pipeline::process.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "common/time.hpp"
#include "io/dive_log.hpp"
#include "pipeline/process.hpp"
#include "processing/processed_csv.hpp"
#include "project/cleaning_json.hpp"
#include "project/project.hpp"
#include "project/run.hpp"
#include "project/staleness.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using namespace auvmag;
using namespace auvmag::cleaning;

namespace {

CleaningSettings everyKind() {
  CleaningSettings c;
  DespikeSettings d;
  d.threshold_nT = 2.5;
  d.width_samples = 3;
  d.action = FlagAction::Exclude;
  c.despike = {d, DespikeSettings{}};
  c.despike[1].channel = "mag_z";
  Mask time;
  time.reason = "descent";
  time.start_s = 1714554342.7;
  time.end_s = 1714554635.4;
  Mask poly;
  poly.kind = MaskKind::Polygon;
  poly.reason = "ship's wake";
  poly.polygon_deg = {{43.05, 5.95}, {43.051, 5.95}, {43.051, 5.952}};
  Mask range;
  range.kind = MaskKind::Range;
  range.reason = "too close to the seabed";
  range.channel = "altitude";
  range.max = 2.5;
  c.masks = {time, poly, range};
  c.lag.mode = LagMode::Fixed;
  c.lag.lag_s = 0.4;
  c.lag.search_s = 1.5;
  c.kept_spikes_s = {1714554700.1};
  c.added_spikes_s = {1714554800.2, 1714554800.3};
  c.added_spikes_action = FlagAction::Exclude;
  return c;
}

}  // namespace

TEST_CASE("cleaning key: what writeProject saves, readProject reads back") {
  const fs::path dir = testing::freshOutputDir("cleaning_json_round_trip");
  project::Project p;
  p.logs = {(dir / "log.csv").string()};
  p.calibration.detect_foms = true;
  p.processing.options.cleaning = everyKind();
  project::writeProject(p, (dir / "project.json").string());
  const std::string text = auvmag::testing::fileText(dir / "project.json");
  // Enums as strings, the unbounded end of the range as null.
  CHECK_THAT(text, Catch::Contains("\"mode\": \"fixed\"") && Catch::Contains("\"min\": null") &&
                       Catch::Contains("\"kind\": \"polygon\"") &&
                       Catch::Contains("\"action\": \"exclude\""));
  const CleaningSettings c =
      project::readProject((dir / "project.json").string()).processing.options.cleaning;
  const CleaningSettings e = everyKind();
  REQUIRE(c.despike.size() == 2);
  CHECK(c.despike[0].threshold_nT == 2.5);
  CHECK(c.despike[0].width_samples == 3);
  CHECK(c.despike[0].action == FlagAction::Exclude);
  CHECK(c.despike[1].channel == "mag_z");
  CHECK(c.despike[1].action == FlagAction::Interpolate);
  REQUIRE(c.masks.size() == 3);
  CHECK(c.masks[0].kind == MaskKind::Time);
  CHECK(c.masks[0].reason == "descent");
  CHECK(c.masks[0].start_s == e.masks[0].start_s);
  CHECK(c.masks[0].end_s == e.masks[0].end_s);
  CHECK(c.masks[1].polygon_deg == e.masks[1].polygon_deg);
  CHECK(c.masks[1].reason == "ship's wake");
  CHECK(c.masks[2].channel == "altitude");
  CHECK(c.masks[2].min == -std::numeric_limits<double>::infinity());
  CHECK(c.masks[2].max == 2.5);
  CHECK(c.lag.mode == LagMode::Fixed);
  CHECK(c.lag.lag_s == 0.4);
  CHECK(c.lag.search_s == 1.5);
  CHECK(c.kept_spikes_s == e.kept_spikes_s);
  CHECK(c.added_spikes_s == e.added_spikes_s);
  CHECK(c.added_spikes_action == FlagAction::Exclude);
  // Saved again, the same text.
  project::Project again = project::readProject((dir / "project.json").string());
  CHECK(project::projectJsonText(again, (dir / "project.json").string()) == text);

  // The processing step's stamp changes with the cleaning, and only then.
  const project::FileDigests known = {{fs::absolute(p.logs[0]).string(), "0"}};
  const auto stamp = [&](const project::Project& q) {
    return project::stampProject(q, known).of(project::Step::Processing).sha256;
  };
  project::Project changed = again;
  changed.processing.options.cleaning.masks[0].end_s += 1;
  CHECK(stamp(changed) != stamp(again));
  project::Project none = again;
  none.processing.options.cleaning = {};
  CHECK(projectJsonText(none, (dir / "project.json").string()).find("cleaning") ==
        std::string::npos);
}

TEST_CASE("cleaning key: mistakes are named with their key, line and column") {
  const fs::path dir = testing::freshOutputDir("cleaning_json_bad");
  auto message = [&](const std::string& cleaning) {
    const std::string text = "{\"logs\": [\"a.csv\"],\n \"cleaning\": " + cleaning + "}";
    std::ofstream(dir / "project.json") << text;
    try {
      project::readProject((dir / "project.json").string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message("{\"despike\": [{\"threshold_nT\": 0}]}"),
             Catch::Contains("project.json:2:28: key \"cleaning.despike[0].threshold_nT\": must "
                             "be between"));
  CHECK_THAT(message("{\"despike\": [{\"width_samples\": 2.5}]}"),
             Catch::Contains("key \"cleaning.despike[0].width_samples\": expected a whole"));
  CHECK_THAT(message("{\"masks\": [{\"kind\": \"time\", \"start_s\": 1, \"end_s\": 2},\n"
                     "  {\"kind\": \"time\", \"start_s\": 5, \"end_s\": 3}]}"),
             Catch::Contains("project.json:3:34: key \"cleaning.masks[1].end_s\": is before"));
  CHECK_THAT(message("{\"masks\": [{\"kind\": \"lasso\"}]}"),
             Catch::Contains("key \"cleaning.masks[0].kind\": expected \"time\" | \"polygon\" | "
                             "\"range\", not \"lasso\""));
  CHECK_THAT(message("{\"masks\": [{\"kind\": \"polygon\", \"polygon_deg\": [[1, 2], [3, 4]]}]}"),
             Catch::Contains("at least 3 vertices"));
  CHECK_THAT(message("{\"masks\": [{\"kind\": \"range\", \"reason\": \"x\"}]}"),
             Catch::Contains("key \"cleaning.masks[0]\": a range mask needs a channel"));
  CHECK_THAT(message("{\"lag\": {\"mode\": \"guess\"}}"),
             Catch::Contains("project.json:2:23: key \"cleaning.lag.mode\": expected \"none\" | "
                             "\"fixed\" | \"estimate\""));
  CHECK_THAT(message("{\"lags\": {}}"),
             Catch::Contains("project.json:2:15: key \"cleaning.lags\": unknown key"));
  CHECK_THAT(message("{\"lag\": {\"mode\": \"fixed\", \"mode\": \"none\"}}"),
             Catch::Contains("project.json:2:") && Catch::Contains("\"mode\" is given twice"));
  // The same object in a file of its own (auvmag process --cleaning).
  std::ofstream(dir / "cleaning.json") << "{\n  \"added_spikes_action\": \"drop\"\n}";
  CHECK_THROWS_WITH(project::readCleaningFile((dir / "cleaning.json").string()),
                    Catch::Contains("cleaning.json:2:3: key \"added_spikes_action\": expected"));
}

TEST_CASE("cleaning key: auvmag run replays it through pipeline::process") {
  const fs::path dir = testing::freshOutputDir("cleaning_json_run");
  const auto dive = simulation::simulate(simulation::preset("nemosens"), 4);
  simulation::writeSimulation(dive, (dir / "dive").string());
  const auto& fom = dive.truth.foms.at(0);
  const double descent_start = fom.end_s, descent_end = dive.truth.lines.at(0).start_s;
  const std::string cleaning =
      R"({"despike": [{"channel": "tmi_cal", "threshold_nT": 8, "width_samples": 3}],
          "masks": [{"kind": "time", "reason": "descent", "start_s": )" +
      std::to_string(descent_start) + R"(, "end_s": )" + std::to_string(descent_end) + R"(},
                    {"kind": "range", "reason": "spiky", "channel": "tmi_cal", "min": 47000}],
          "lag": {"mode": "fixed", "lag_s": 0.3}})";
  std::ofstream(dir / "project.json")
      << R"({"logs": ["dive/log.csv"], "calibration": {"foms": [")" +
             formatIsoTime(fom.start_s, 3) + "/" + formatIsoTime(fom.end_s, 3) +
             R"("]}, "cleaning": )" + cleaning + R"(, "outputs": {"dir": "out"}})";
  const project::Project p = project::readProject((dir / "project.json").string());
  const project::RunReport run = project::runProject(p);
  const auto written = processing::readProcessedCsv(p.outputs.processed);

  pipeline::ProcessSettings settings;
  std::ofstream(dir / "cleaning.json") << cleaning;
  settings.options.cleaning = project::readCleaningFile((dir / "cleaning.json").string());
  const auto direct =
      pipeline::process(io::readDiveLog(p.logs, p.read), run.calibration.params, settings);
  REQUIRE(written.flag.size() == dive.log.size());
  CHECK(written.flag == direct.processed.survey.flag);
  std::size_t masked = 0, in_descent = 0;
  for (std::size_t i = 0; i < written.size(); ++i) {
    masked += (written.flag[i] & kFlagMasked) != 0;
    in_descent += dive.log.time_s[i] >= descent_start && dive.log.time_s[i] <= descent_end;
    if (written.flag[i] & kFlagMasked) REQUIRE(std::isnan(written.field("tmi_filt")[i]));
  }
  CHECK(masked >= in_descent);
  CHECK(in_descent > 1000);
  CHECK(run.processing.processed.report.cleaning.lag_s == 0.3);
  // run.json holds the counts.
  const auto manifest =
      nlohmann::json::parse(auvmag::testing::fileText(fs::path(p.outputs.dir) / "run.json"));
  const auto& counts = manifest.at("cleaning");
  CHECK(counts["spikes"][0]["channel"] == "tmi_cal");
  CHECK(counts["spikes"][0]["found"] == run.processing.processed.report.cleaning.spikes_found[0]);
  CHECK(counts["masks"][0]["reason"] == "descent");
  CHECK(counts["masks"][0]["kind"] == "time");
  CHECK(counts["masks"][0]["samples"] == in_descent);
  CHECK(counts["flagged"]["masked"] == masked);
  CHECK(counts["flagged"]["lag_edge"] == 3);  // 0.3 s at 10 Hz
  CHECK(counts["lag_s"] == 0.3);
  // The raw anomaly is left out where the anomaly is.
  for (std::size_t i = 0; i < written.size(); ++i) {
    if (written.flag[i] & kFlagMasked) REQUIRE(std::isnan(run.processing.anomaly_raw_nT[i]));
  }
}
