// targets.csv (docs/spec.md §17.1): the column order, the round trip, the reader's located
// errors; the review matching by position; the status and review names.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "targets/target.hpp"
#include "test_output.hpp"

using namespace auvmag;
using namespace auvmag::targets;

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

std::vector<Target> sampleTargets() {
  Target a;
  a.id = 1;
  a.lat_deg = 43.05123456;
  a.lon_deg = 5.95987654;
  a.easting_m = 740123.456;
  a.northing_m = 4771234.5;
  a.depth_m = 63.214;
  a.burial_m = 1.5;
  a.moment_Am2 = 312.5;
  a.inclination_deg = 58.04;
  a.declination_deg = -12.5;
  a.amplitude_nT = 1012.3;
  a.fit_rms_nT = 1.21;
  a.explained = 0.9987;
  a.sigma_h_m = 0.05;
  a.sigma_depth_m = 0.07;
  a.sigma_moment_Am2 = 3.2;
  a.n_samples = 412;
  a.status = TargetStatus::Fitted;
  a.peak_as_nT_per_m = 250.125;
  a.euler_depth_m = 62.9;
  a.review = Review::Accepted;
  a.comment = "wreck, \"bow\" to the north\nsecond line";
  a.known_target = "wreck";
  a.known_distance_m = 0.42;
  Target b;
  b.id = 2;
  b.lat_deg = 43.06;
  b.lon_deg = 5.96;
  b.easting_m = 740200;
  b.northing_m = 4771300;
  b.status = TargetStatus::Linear;
  b.picks = 17;
  b.length_m = 83.4;
  b.azimuth_deg = 121.0;
  b.n_samples = 2000;
  return {b, a};  // written in id order whatever the vector's
}

}  // namespace

TEST_CASE("targets.csv has the spec's columns in order and fixed decimals") {
  const auto dir = testing::freshOutputDir("targets/list_columns");
  const std::string path = (dir / "targets.csv").string();
  writeTargetList(path, sampleTargets());
  std::istringstream text(auvmag::testing::fileText(path));
  std::string header, row1, row2;
  std::getline(text, header);
  std::getline(text, row1);
  std::getline(text, row2);
  CHECK(header ==
        "id,lat,lon,easting_m,northing_m,depth_m,burial_m,moment_Am2,inclination_deg,"
        "declination_deg,amplitude_nT,fit_rms_nT,sigma_h_m,sigma_depth_m,n_samples,status,"
        "explained,sigma_moment_Am2,peak_as_nT_per_m,euler_depth_m,picks,length_m,azimuth_deg,"
        "review,comment,known_target,known_distance_m");
  CHECK(row1 ==
        "1,43.05123456,5.95987654,740123.46,4771234.50,63.21,1.50,312.500,58.0,-12.5,1012.30,"
        "1.21,0.05,0.07,412,fitted,0.999,3.200,250.125,62.90,1,,,accepted,"
        "\"wreck, \"\"bow\"\" to the north second line\",wreck,0.42");
  CHECK(row2.rfind("2,43.06000000,5.96000000,740200.00,4771300.00,,,,,,,,,,2000,linear,", 0) == 0);
}

TEST_CASE("targets.csv reads back what it wrote") {
  const auto dir = testing::freshOutputDir("targets/list_round_trip");
  const std::string path = (dir / "targets.csv").string();
  writeTargetList(path, sampleTargets());
  const std::vector<Target> back = readTargetList(path);
  REQUIRE(back.size() == 2);
  const Target& a = back[0];
  CHECK(a.id == 1);
  CHECK(a.easting_m == Approx(740123.46).margin(1e-9));
  CHECK(a.depth_m == Approx(63.21));
  CHECK(a.moment_Am2 == Approx(312.5));
  CHECK(a.explained == Approx(0.999));
  CHECK(a.n_samples == 412);
  CHECK(a.status == TargetStatus::Fitted);
  CHECK(a.review == Review::Accepted);
  CHECK(a.comment == "wreck, \"bow\" to the north second line");
  CHECK(a.known_target == "wreck");
  CHECK(a.known_distance_m == Approx(0.42));
  const Target& b = back[1];
  CHECK(b.status == TargetStatus::Linear);
  CHECK(b.picks == 17);
  CHECK(b.length_m == Approx(83.4));
  CHECK(std::isnan(b.depth_m));
  CHECK(std::isnan(b.known_distance_m));
  CHECK(b.review == Review::Unreviewed);
  // A second write of what was read gives the same bytes.
  const std::string again = (dir / "again.csv").string();
  writeTargetList(again, back);
  CHECK(auvmag::testing::fileText(again) == auvmag::testing::fileText(path));
}

TEST_CASE("targets.csv reader names the file, line and column of bad input") {
  const auto dir = testing::freshOutputDir("targets/list_errors");
  const std::string path = (dir / "bad.csv").string();
  writeTargetList(path, sampleTargets());
  std::string text = auvmag::testing::fileText(path);
  const std::string good = text;
  text.replace(text.find("312.500"), 7, "lots");
  write(path, text);
  try {
    readTargetList(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.file() == path);
    CHECK(e.line() == 2);
    CHECK(e.column() == 8);
    CHECK(e.reason().find("moment_Am2") != std::string::npos);
  }
  text = good;
  text.replace(text.find("fitted"), 6, "found");
  write(path, text);
  try {
    readTargetList(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 2);
    CHECK(e.column() == 16);
    CHECK(e.reason().find("poor_fit") != std::string::npos);
  }
  write(path, "id,lat,lon\n1,43,5\n");
  try {
    readTargetList(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 1);
    CHECK(e.reason().find("easting_m") != std::string::npos);
  }
  CHECK_THROWS_AS(readTargetList((dir / "none.csv").string()), InputError);
}

TEST_CASE("status and review names round trip, unknown names are refused") {
  for (TargetStatus s : {TargetStatus::Fitted, TargetStatus::PoorFit, TargetStatus::Unresolved,
                         TargetStatus::Linear})
    CHECK(parseStatus(statusName(s)) == s);
  for (Review r : {Review::Unreviewed, Review::Accepted, Review::Rejected})
    CHECK(parseReview(reviewName(r)) == r);
  CHECK(std::string(statusName(TargetStatus::PoorFit)) == "poor_fit");
  CHECK_THROWS_AS(parseStatus("Fitted"), Error);
  CHECK_THROWS_AS(parseReview("maybe"), Error);
}

TEST_CASE("reviews go to the nearest target within the tolerance, a cable by its trace") {
  std::vector<Target> targets(3);
  targets[0].easting_m = 0, targets[0].northing_m = 0;
  targets[1].easting_m = 3, targets[1].northing_m = 0;
  targets[2].status = TargetStatus::Linear;
  targets[2].easting_m = 50, targets[2].northing_m = 0;
  targets[2].trace_m = {{{0, 20}}, {{100, 20}}};
  const std::vector<TargetReview> reviews = {
      {2.0, 0.4, Review::Rejected, "noise"},    // 1.04 m from #1, 2.04 m from #0
      {80.0, 21.0, Review::Accepted, "cable"},  // 1 m from the trace, 30 m from its middle
      {10.0, 10.0, Review::Accepted, "lost"}};
  const auto unmatched = applyReviews(targets, reviews, 1.5);
  CHECK(targets[0].review == Review::Unreviewed);
  CHECK(targets[1].review == Review::Rejected);
  CHECK(targets[1].comment == "noise");
  CHECK(targets[2].review == Review::Accepted);
  REQUIRE(unmatched.size() == 1);
  CHECK(unmatched[0].comment == "lost");
  CHECK(distanceToTarget(targets[2], 80, 21) == Approx(1.0));
}
