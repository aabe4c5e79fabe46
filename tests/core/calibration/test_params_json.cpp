#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "calibration/params_json.hpp"
#include "common/error.hpp"
#include "common/units.hpp"
#include "synthetic_fom.hpp"
#include "test_output.hpp"

using namespace auvmag::calibration;
using namespace auvmag::calibration::testing;

namespace {
MultiFomResult twoFoms(std::vector<TimeInterval>& intervals) {
  std::vector<FitSamples> foms = {makeSamples(Geometry::Figure8, 2000, trueParams(), 1.0, 51),
                                  makeSamples(Geometry::LevelSpin, 2000, trueParams(), 1.0, 52)};
  intervals = {{1.7e9, 1.7e9 + 100.0}, {1.7e9 + 200.0, 1.7e9 + 300.0}};
  return calibrateFoms(foms, {}, Strategy::Joint);
}
// A folder per file: the test cases run as separate, possibly parallel, ctest tests.
std::string path(const std::string& name) {
  return (auvmag::testing::freshOutputDir("calibration_params_json/" + name) / name).string();
}
}  // namespace

TEST_CASE("params.json holds the docs/spec.md §3 keys and round-trips through the reader") {
  std::vector<TimeInterval> intervals;
  const MultiFomResult r = twoFoms(intervals);
  const std::string file = path("calibration_params.json");
  writeParamsJson(file, r, intervals, Reference::Igrf, {"log.csv"});

  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in);
  for (const char* key : {"model", "S", "u_deg", "O_nT", "sigma", "reference", "foms", "warnings",
                          "correlation", "observability", "solver", "software", "per_fom",
                          "cross_validation", "selected", "strategy"}) {
    INFO(key);
    REQUIRE(j.contains(key));
  }
  REQUIRE(j["model"] == "olsen9");
  REQUIRE(j["reference"] == "IGRF-14");
  REQUIRE(j["foms"].size() == 2);
  REQUIRE(j["foms"][0]["start"] == "2023-11-14T22:13:20.000Z");
  for (const char* key : {"samples", "std_raw_nT", "std_cal_nT", "p2p_raw_nT", "p2p_cal_nT",
                          "heading_effect_removed_pct"}) {
    REQUIRE(j["foms"][1].contains(key));
  }
  REQUIRE(j["per_fom"].size() == 2);
  REQUIRE(j["cross_validation"]["std_nT"].size() == 2);
  REQUIRE(j["correlation"]["matrix"].size() == 9);
  REQUIRE(j["u_deg"][0].get<double>() ==
          Approx(auvmag::radToDeg(r.final_fit.params.u_rad[0])).epsilon(1e-12));

  const CalibrationParams back = readParamsJson(file);
  REQUIRE((back.params.vector() - r.final_fit.params.vector()).cwiseAbs().maxCoeff() < 1e-12);
  REQUIRE((back.sigma.vector() - r.final_fit.sigma.vector()).cwiseAbs().maxCoeff() < 1e-15);
  REQUIRE(back.reference == "IGRF-14");
  REQUIRE(back.foms.size() == 2);
  REQUIRE(back.foms[1].interval.start_s == Approx(1.7e9 + 200.0));
  REQUIRE(back.foms[0].std_cal_nT == Approx(r.final_stats[0].std_cal_nT));
  REQUIRE(back.warnings == j["warnings"].get<std::vector<std::string>>());
}

TEST_CASE("the same calibration twice writes the same params.json, byte for byte") {
  // No wall-clock time in it: a campaign's dive on a cluster and on one machine, or a dive
  // calibrated with another dive's FoMs, must give the very same file.
  std::vector<TimeInterval> intervals;
  const std::string first = path("first_params.json");
  const std::string second = path("second_params.json");
  writeParamsJson(first, twoFoms(intervals), intervals, Reference::Igrf, {"log.csv"});
  writeParamsJson(second, twoFoms(intervals), intervals, Reference::Igrf, {"log.csv"});
  REQUIRE(auvmag::testing::fileText(first) == auvmag::testing::fileText(second));
  std::ifstream in(first);
  REQUIRE_FALSE(nlohmann::json::parse(in)["solver"].contains("solve_time_s"));
}

TEST_CASE("the params.json reader names the file and the key") {
  const std::string good =
      R"({"model":"olsen9","S":[1,1,1],"u_deg":[0,0,0],"O_nT":[0,0,0],)"
      R"("sigma":{"S":[0,0,0],"u_deg":[0,0,0],"O_nT":[0,0,0]},"reference":"column",)"
      R"("foms":[{"start":"2024-01-01T00:00:00Z","end":"2024-01-01T00:05:00Z","samples":10}],"warnings":[]})";
  REQUIRE(parseParamsJson(good, "p.json").reference == "column");
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  REQUIRE_THROWS_WITH(
      parseParamsJson(replace(R"("model":"olsen9")", R"("model":"tl18")"), "p.json"),
      "p.json: key \"model\": expected \"olsen9\"");
  REQUIRE_THROWS_WITH(parseParamsJson(replace(R"("S":[1,1,1])", R"("S":[1,1])"), "p.json"),
                      "p.json: key \"S\": expected an array of 3 numbers");
  REQUIRE_THROWS_WITH(parseParamsJson(replace(R"("S":[0,0,0],"u)", R"("u)"), "p.json"),
                      "p.json: key \"sigma.S\": missing");
  REQUIRE_THROWS_WITH(
      parseParamsJson(replace(R"("reference":"column")", R"("reference":"wmm")"), "p.json"),
      Catch::Contains("key \"reference\""));
  REQUIRE_THROWS_WITH(parseParamsJson(replace("2024-01-01T00:05:00Z", "soon"), "p.json"),
                      "p.json: key \"foms[0].end\": expected an ISO 8601 time");
  REQUIRE_THROWS_WITH(parseParamsJson(replace(R"("S":[1,1,1])", R"("S":[1,-1,1])"), "p.json"),
                      Catch::Contains("positive"));
  // u2 = 95° passes sin²u2 + sin²u3 < 1 yet turns tmi_cal into hundreds of thousands of nT.
  REQUIRE_THROWS_WITH(
      parseParamsJson(replace(R"("u_deg":[0,0,0],"O)", R"("u_deg":[0,95,0],"O)"), "p.json"),
      Catch::Contains("key \"u_deg\": non-orthogonality angles must lie within ±90° (u2 is "
                      "95.000000°)"));
  REQUIRE_THROWS_WITH(
      parseParamsJson(replace(R"("model":"olsen9")", R"("model":"olsen9","model":"olsen9")"),
                      "p.json"),
      Catch::Contains("p.json:1:19: key \"model\" is given twice in one object"));
  try {
    parseParamsJson("{\n  \"model\": \"olsen9\",\n  \"S\": [1, 1,, 1]\n}", "p.json");
    FAIL("no exception");
  } catch (const auvmag::InputError& e) {
    REQUIRE(e.file() == "p.json");
    REQUIRE(e.line() == 3);
    REQUIRE(e.column() == 14);
  }
  REQUIRE_THROWS_AS(readParamsJson(path("does_not_exist.json")), auvmag::Error);
}
