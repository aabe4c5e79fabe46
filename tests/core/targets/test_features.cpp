// Linear features (docs/spec.md §17.5) from synthetic picks: a straight cable with scatter, a
// gently curving one, a broken one, too short a chain and a cluster that is no line.
#include <catch2/catch.hpp>
#include <cmath>

#include "targets/features.hpp"

using namespace auvmag::targets;

namespace {

Candidate candidate(double east_m, double north_m, double as_nT_per_m) {
  Candidate c;
  c.pick.east_m = east_m;
  c.pick.north_m = north_m;
  c.pick.as_nT_per_m = as_nT_per_m;
  c.target.easting_m = east_m;
  c.target.northing_m = north_m;
  c.target.peak_as_nT_per_m = as_nT_per_m;
  c.samples = {static_cast<std::size_t>(east_m * 10), static_cast<std::size_t>(east_m * 10) + 1};
  return c;
}

std::size_t countLinear(const std::vector<Candidate>& out) {
  std::size_t n = 0;
  for (const auto& c : out) n += c.target.status == TargetStatus::Linear;
  return n;
}

}  // namespace

TEST_CASE("a straight cable's scattered picks are one linear feature, the others stay points") {
  std::vector<Candidate> in;
  // Ten picks 12 m apart along azimuth 60°, ±1.5 m across it.
  const double az = 60 * M_PI / 180;
  for (int k = 0; k < 10; ++k) {
    const double along = 12.0 * k, across = (k % 2 ? 1.5 : -1.5);
    in.push_back(candidate(1000 + along * std::sin(az) + across * std::cos(az),
                           5000 + along * std::cos(az) - across * std::sin(az), 2.0 + 0.1 * k));
  }
  in.push_back(candidate(1000, 5100, 9.0));  // a strong object away from the cable
  in.push_back(candidate(1050, 5010, 1.0));  // 15 m off the cable's middle
  const std::vector<Candidate> out = chainFeatures(in, DetectionOptions{});
  REQUIRE(out.size() == 3);
  CHECK(countLinear(out) == 1);
  // Ids by decreasing peak: the object (9), the cable (its best pick, 2.9), the weak one.
  CHECK(out[0].target.id == 1);
  CHECK(out[0].pick.as_nT_per_m == 9.0);
  const Target& cable = out[1].target;
  CHECK(cable.id == 2);
  CHECK(cable.status == TargetStatus::Linear);
  CHECK(cable.picks == 10);
  CHECK(cable.peak_as_nT_per_m == Approx(2.9));
  CHECK(cable.length_m == Approx(108).margin(0.5));
  CHECK(cable.azimuth_deg == Approx(60).margin(1.0));
  CHECK(cable.trace_m.size() == 10);
  CHECK(out[1].samples.size() == 20);
  // Its position is the trace's middle, on the cable's axis.
  CHECK(cable.easting_m == Approx(1000 + 54 * std::sin(az)).margin(6.5));
  CHECK(std::abs((cable.easting_m - 1000) * std::cos(az) -
                 (cable.northing_m - 5000) * std::sin(az)) < 0.5);
  CHECK(out[2].target.id == 3);
  CHECK(out[2].target.status == TargetStatus::Unresolved);
}

TEST_CASE("a gently curving cable is one feature; a broken one two; a short chain none") {
  SECTION("an arc of 400 m radius") {
    std::vector<Candidate> in;
    for (int k = 0; k < 12; ++k) {
      const double a = 10.0 * k / 400;
      in.push_back(candidate(400 * std::sin(a), 400 * (1 - std::cos(a)), 1 + k));
    }
    // 110 m of arc departs 3.8 m from its chord: a straight trace misses the ends by 4 m.
    const auto out = chainFeatures(in, DetectionOptions{});
    REQUIRE(out.size() == 1);
    CHECK(out[0].target.picks == 12);
    CHECK(out[0].target.length_m == Approx(110).margin(1));
  }
  SECTION("two collinear pieces 60 m apart") {
    std::vector<Candidate> in;
    for (int k = 0; k < 5; ++k) in.push_back(candidate(10.0 * k, 0, 1));
    for (int k = 0; k < 5; ++k) in.push_back(candidate(100 + 10.0 * k, 0.5, 1));
    const auto out = chainFeatures(in, DetectionOptions{});
    CHECK(out.size() == 2);
    CHECK(countLinear(out) == 2);
  }
  SECTION("three picks in a row") {
    std::vector<Candidate> in;
    for (int k = 0; k < 3; ++k) in.push_back(candidate(10.0 * k, 0, 1));
    CHECK(countLinear(chainFeatures(in, DetectionOptions{})) == 0);
  }
  SECTION("a ring of picks about one object") {
    std::vector<Candidate> in;
    for (int k = 0; k < 8; ++k)
      in.push_back(candidate(8 * std::cos(k * M_PI / 4), 8 * std::sin(k * M_PI / 4), 1));
    const auto out = chainFeatures(in, DetectionOptions{});
    CHECK(out.size() == 8);
    CHECK(countLinear(out) == 0);
  }
}
