// project.json "target_detection" (docs/spec.md §7): parsed by name, checked with the key's
// line and column, written back to the same settings.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "common/error.hpp"
#include "project/project.hpp"
#include "test_output.hpp"

namespace fs = std::filesystem;
using auvmag::project::parseProject;
using auvmag::project::projectJsonText;
using auvmag::targets::Review;

namespace {

const char* kHead = R"({"logs": ["log.csv"],
  "calibration": {"foms": ["2024-05-01T09:00:00.000Z/2024-05-01T09:03:00.000Z"]},
)";

std::string projectWith(const std::string& detection) {
  return std::string(kHead) + "  \"target_detection\": " + detection + "\n}\n";
}

std::string message(const std::string& text) {
  try {
    parseProject(text, "/tmp/p/project.json");
  } catch (const auvmag::InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("target_detection key: absent is off, present is on, every member by its name") {
  const auto none = parseProject(std::string(kHead) + "\"strict\": false}", "/tmp/p/project.json");
  CHECK_FALSE(none.target_detection.enabled);
  CHECK(none.outputs.targets == "/tmp/p/out/targets.csv");
  CHECK(nlohmann::json::parse(projectJsonText(none, "/tmp/p/project.json"))
            .count("target_detection") == 0);

  const auto empty = parseProject(projectWith("{}"), "/tmp/p/project.json");
  CHECK(empty.target_detection.enabled);
  CHECK(empty.target_detection.options.noise_factor == 6);
  CHECK(empty.target_detection.review_tolerance_m == 1.5);

  const auto p = parseProject(projectWith(R"({"field": "anomaly", "threshold_nT_per_m": 0.5,
    "noise_factor": 8, "min_separation_m": 3, "sample_radius_m": 10, "min_samples": 30,
    "min_explained": 0.7, "euler": false, "euler_window_m": 5, "min_chain": 5,
    "chain_link_m": 9, "chain_max_offset_m": 1.5, "match_radius_m": 4, "review_tolerance_m": 2,
    "reviews": [{"easting_m": 730001.5, "northing_m": 4770002.25, "review": "accepted",
                 "comment": "wreck, seen by the diver"},
                {"easting_m": 730050, "northing_m": 4770010, "review": "rejected"}]})"),
                              "/tmp/p/project.json");
  const auto& d = p.target_detection;
  CHECK(d.enabled);
  CHECK(d.options.field == "anomaly");
  CHECK(d.options.threshold_nT_per_m == 0.5);
  CHECK(d.options.noise_factor == 8);
  CHECK(d.options.min_separation_m == 3);
  CHECK(d.options.sample_radius_m == 10);
  CHECK(d.options.min_samples == 30);
  CHECK(d.options.min_explained == 0.7);
  CHECK_FALSE(d.options.euler);
  CHECK(d.options.euler_window_m == 5);
  CHECK(d.options.min_chain == 5);
  CHECK(d.options.chain_link_m == 9);
  CHECK(d.options.chain_max_offset_m == 1.5);
  CHECK(d.options.match_radius_m == 4);
  CHECK(d.review_tolerance_m == 2);
  REQUIRE(d.reviews.size() == 2);
  CHECK(d.reviews[0].easting_m == 730001.5);
  CHECK(d.reviews[0].northing_m == 4770002.25);
  CHECK(d.reviews[0].review == Review::Accepted);
  CHECK(d.reviews[0].comment == "wreck, seen by the diver");
  CHECK(d.reviews[1].review == Review::Rejected);
  CHECK(d.reviews[1].comment.empty());

  // Round trip: the text written reads back to the same settings and the same text.
  const std::string text = projectJsonText(p, "/tmp/p/project.json");
  const auto back = parseProject(text, "/tmp/p/project.json");
  CHECK(projectJsonText(back, "/tmp/p/project.json") == text);
  CHECK(back.target_detection.options.min_chain == 5);
  REQUIRE(back.target_detection.reviews.size() == 2);
  CHECK(back.target_detection.reviews[0].comment == "wreck, seen by the diver");
  CHECK(back.target_detection.reviews[1].northing_m == 4770010);
}

TEST_CASE("target_detection key: turned off, its settings and reviews are kept") {
  auto p =
      parseProject(projectWith(R"({"enabled": false, "noise_factor": 9})"), "/tmp/p/project.json");
  CHECK_FALSE(p.target_detection.enabled);
  CHECK(p.target_detection.options.noise_factor == 9);
  const auto back = parseProject(projectJsonText(p, "/tmp/p/project.json"), "/tmp/p/project.json");
  CHECK_FALSE(back.target_detection.enabled);
  CHECK(back.target_detection.options.noise_factor == 9);
  // Off with defaults only: nothing to keep, no key.
  p.target_detection = {};
  CHECK(
      nlohmann::json::parse(projectJsonText(p, "/tmp/p/project.json")).count("target_detection") ==
      0);
}

TEST_CASE("target_detection key: mistakes are named with their key, line and column") {
  CHECK_THAT(
      message(projectWith("{\"noise_factr\": 3}")),
      Catch::Contains("project.json:3:24: key \"target_detection.noise_factr\": unknown key"));
  CHECK_THAT(message(projectWith("{\"noise_factor\": -3}")),
             Catch::Contains("project.json:3:24: key \"target_detection.noise_factor\": must be "
                             "between 0.1 and 1000"));
  CHECK_THAT(message(projectWith("{\"min_samples\": 5}")),
             Catch::Contains("key \"target_detection.min_samples\": must be between 10"));
  CHECK_THAT(message(projectWith("{\"min_chain\": 4.5}")),
             Catch::Contains("key \"target_detection.min_chain\": expected a whole number"));
  CHECK_THAT(message(projectWith("{\"min_explained\": 1.5}")),
             Catch::Contains("key \"target_detection.min_explained\": must be between 0 and 1"));
  CHECK_THAT(message(projectWith("{\"euler\": \"yes\"}")),
             Catch::Contains("key \"target_detection.euler\": expected true or false"));
  CHECK_THAT(message(projectWith("[1]")),
             Catch::Contains("key \"target_detection\": expected an object"));
  CHECK_THAT(message(projectWith("{\"reviews\": {}}")),
             Catch::Contains("key \"target_detection.reviews\": expected a list"));
  // The second review's verdict: line 5, where its "review" is.
  CHECK_THAT(
      message(projectWith(R"({"reviews": [
      {"easting_m": 1, "northing_m": 2, "review": "accepted"},
      {"easting_m": 1, "northing_m": 2, "review": "maybe"}]})")),
      Catch::Contains("project.json:5:41: key \"target_detection.reviews[1].review\": "
                      "unknown review \"maybe\" (expected unreviewed, accepted or rejected)"));
  CHECK_THAT(message(projectWith(R"({"reviews": [{"easting_m": 1, "review": "accepted"}]})")),
             Catch::Contains("key \"target_detection.reviews[0]\": a review needs northing_m"));
  CHECK_THAT(message(projectWith(R"({"reviews": [{"easting_m": 1, "northing_m": 2,
      "review": "accepted", "note": "x"}]})")),
             Catch::Contains("key \"target_detection.reviews[0].note\": unknown key"));
}
