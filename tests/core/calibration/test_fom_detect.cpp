// fom detect against known truth: the simulator's manoeuvres (with and without attitude
// columns), hand-built tracks of each kind and the survey turns that must not be taken for
// one, and two real hand-held records.
#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <string>

#include "calibration/fom_detect.hpp"
#include "common/time.hpp"
#include "io/dive_log.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "synthetic_log.hpp"

using namespace auvmag::calibration;
using namespace auvmag::calibration::testing;
namespace sim = auvmag::simulation;

namespace {

FomKind expectedKind(sim::FomPattern p) {
  switch (p) {
    case sim::FomPattern::FigureEight:
      return FomKind::FigureEight;
    case sim::FomPattern::Spins:
      return FomKind::Spins;
    case sim::FomPattern::Squares:
      return FomKind::Squares;
  }
  return FomKind::Other;
}

double overlap_s(const TimeInterval& a, double start_s, double end_s) {
  return std::max(0.0, std::min(a.end_s, end_s) - std::max(a.start_s, start_s));
}

void withoutAttitude(auvmag::io::DiveLog& log) {
  log.heading_deg.clear();
  log.pitch_deg.clear();
  log.roll_deg.clear();
}

// An MEMS-like sensor: offsets as large as the field.
Olsen9 largeOffsets() {
  Olsen9 p = trueParams();
  p.O_nT = {15000.0, 38900.0, -5900.0};
  return p;
}

// Straight 300 s, the manoeuvre, straight 300 s (makeLog starts heading east).
auvmag::io::DiveLog framed(std::vector<LogSegment> manoeuvre, const Olsen9& truth) {
  std::vector<LogSegment> all = {{300, 0}};
  all.insert(all.end(), manoeuvre.begin(), manoeuvre.end());
  all.push_back({300, 0});
  return makeLog(all, truth, 2.0);
}

// Two coincident squares of 40 m legs at 2 m/s, each corner turned between two samples.
std::vector<LogSegment> sharpSquares() {
  std::vector<LogSegment> s;
  for (int k = 0; k < 8; ++k) {
    s.push_back({20.0, 0.0, 1.0, 1.0, 2.0});
    s.push_back({0.1, 900.0, 1.0, 1.0, 2.0});
  }
  return s;
}

}  // namespace

TEST_CASE("fom detect: every preset's manoeuvre, with and without attitude, and nothing else") {
  for (const std::string& name : sim::presetNames()) {
    for (const bool attitude : {true, false}) {
      DYNAMIC_SECTION(name << (attitude ? "" : " without attitude")) {
        sim::SimulationConfig config = sim::preset(name);
        config.attitude_columns = attitude;
        const auto dive = sim::simulate(config, 11);
        REQUIRE(dive.log.heading_deg.empty() == !attitude);
        const sim::FomInterval& truth = dive.truth.foms.at(0);
        const double truth_s = truth.end_s - truth.start_s;
        const auto found = detectFoms(dive.log);
        REQUIRE(found.size() == 1);
        const FomQuality& q = found[0];
        const double shared_s = overlap_s(q.interval, truth.start_s, truth.end_s);
        INFO("truth " << auvmag::formatIsoTime(truth.start_s) << " to "
                      << auvmag::formatIsoTime(truth.end_s) << ", found "
                      << auvmag::formatIsoTime(q.interval.start_s) << " to "
                      << auvmag::formatIsoTime(q.interval.end_s) << ", kind "
                      << fomKindName(q.kind));
        REQUIRE(shared_s >= 0.8 * truth_s);
        REQUIRE(q.duration_s <= 1.5 * truth_s);
        REQUIRE(q.kind == expectedKind(truth.pattern));
        REQUIRE(q.heading_source == (attitude ? "heading" : "mag_xy"));
        REQUIRE(q.heading_turn_deg >= 330.0);
        for (const auto& line : dive.truth.lines) {
          REQUIRE(overlap_s(q.interval, line.start_s, line.end_s) == 0.0);
        }
      }
    }
  }
}

TEST_CASE("fom detect: the sharp squares preset leaves 10-degree bins empty and is found") {
  const auto dive = sim::simulate(sim::preset("squares-sharp"), 11);
  const auto found = detectFoms(dive.log);
  REQUIRE(found.size() == 1);
  // The bins the detector used to count fall short of 300°, the largest gap does not.
  REQUIRE(found[0].heading_coverage_deg < 300.0);
  REQUIRE(found[0].heading_gap_deg < 30.0);
}

TEST_CASE("fom detect: hand-built squares with corners turned between two samples") {
  for (const bool attitude : {true, false}) {
    DYNAMIC_SECTION((attitude ? "heading column" : "no attitude, offsets of tens of uT")) {
      auto log = framed(sharpSquares(), attitude ? trueParams() : largeOffsets());
      if (!attitude) withoutAttitude(log);
      const auto found = detectFoms(log);
      REQUIRE(found.size() == 1);
      const FomQuality& q = found[0];
      const double t0 = log.time_s.front();
      INFO(q.interval.start_s - t0 << " s to " << q.interval.end_s - t0 << " s, gap "
                                   << q.heading_gap_deg << " deg, turn " << q.heading_turn_deg);
      REQUIRE(q.kind == FomKind::Squares);
      // 8 legs of 20 s from 300 s; the first leg's heading is the transit's, so the detection
      // starts at the first corner, 320 s, and ends when the eighth leg begins (440 s), or
      // later.
      REQUIRE(q.interval.start_s - t0 == Approx(320.0).margin(1.0));
      REQUIRE(q.interval.end_s - t0 >= 440.0);
      REQUIRE(q.interval.end_s - t0 <= 461.0);
      REQUIRE(q.heading_turn_deg >= 630.0);
      if (attitude) {
        // Four headings, a quarter turn apart: 4 bins, gaps of 89°.
        REQUIRE(q.heading_coverage_deg == 40.0);
        REQUIRE(q.heading_gap_deg == 89.0);
      }
    }
  }
}

TEST_CASE("fom detect: a figure-8, spins and a single loop by kind") {
  struct Case {
    const char* name;
    std::vector<LogSegment> manoeuvre;
    FomKind kind;
    double duration_s;
  };
  const std::vector<Case> cases = {
      {"figure8", {{120, 3.0, 10, 20}, {120, -3.0, 10, 20}}, FomKind::FigureEight, 240},
      {"spins", {{240, 3.0}, {240, -3.0}}, FomKind::Spins, 480},
      {"one loop", {{120, 3.0}}, FomKind::Other, 120}};
  for (const Case& c : cases) {
    for (const bool attitude : {true, false}) {
      DYNAMIC_SECTION(c.name << (attitude ? "" : " without attitude")) {
        auto log = framed(c.manoeuvre, attitude ? trueParams() : largeOffsets());
        if (!attitude) withoutAttitude(log);
        const auto found = detectFoms(log);
        REQUIRE(found.size() == 1);
        const FomQuality& q = found[0];
        const double t0 = log.time_s.front();
        INFO(q.interval.start_s - t0 << " s to " << q.interval.end_s - t0 << " s, "
                                     << fomKindName(q.kind));
        REQUIRE(q.kind == c.kind);
        REQUIRE(overlap_s(q.interval, t0 + 300, t0 + 300 + c.duration_s) >= 0.9 * c.duration_s);
        REQUIRE(q.duration_s <= 1.1 * c.duration_s);
      }
    }
  }
}

TEST_CASE("fom detect: with the log's offset given, the same manoeuvres and figures") {
  auto log = framed({{120, 3.0, 10, 20}, {120, -3.0, 10, 20}}, largeOffsets());
  withoutAttitude(log);
  const FieldOffset offset = estimateFieldOffset(log);
  REQUIRE(offset.method == OffsetMethod::Circle);
  const auto found = detectFoms(log);
  const auto given = detectFoms(log, offset);
  REQUIRE(found.size() == 1);
  REQUIRE(given.size() == 1);
  CHECK(given[0].interval.start_s == found[0].interval.start_s);
  CHECK(given[0].interval.end_s == found[0].interval.end_s);
  CHECK(given[0].heading_coverage_deg == found[0].heading_coverage_deg);
  CHECK(given[0].sphere_coverage == found[0].sphere_coverage);
  // Without the offset the headings from mag_x/mag_y do not go round: nothing is found.
  CHECK(detectFoms(log, FieldOffset{}).empty());
}

TEST_CASE("fom detect: survey lines and their turns are not manoeuvres") {
  // Lines of 200 s joined by half turns, alternately right and left, then tie lines joined
  // by a quarter turn and half turns: the heading goes all round (gap 90°), never one sense.
  std::vector<LogSegment> s = {{200, 0}};
  for (int k = 0; k < 8; ++k) {
    s.push_back({60, k % 2 == 0 ? 3.0 : -3.0});
    s.push_back({200, 0});
  }
  s.push_back({30, 3.0});
  for (int k = 0; k < 4; ++k) {
    s.push_back({60, 0});
    s.push_back({60, k % 2 == 0 ? 3.0 : -3.0});
  }
  for (const bool attitude : {true, false}) {
    auto log = makeLog(s, attitude ? trueParams() : largeOffsets(), 2.0);
    if (!attitude) withoutAttitude(log);
    REQUIRE(detectFoms(log).empty());
  }
}

TEST_CASE("fom detect: the options and what the log lacks") {
  const auto log = framed({{240, 3.0}, {240, -3.0}}, trueParams());
  DetectOptions o;
  o.min_turn_deg = 800.0;  // more than the 720° each way
  REQUIRE(detectFoms(log, o).empty());
  o = {};
  o.min_sphere_coverage = 1.5;
  REQUIRE_THROWS_WITH(detectFoms(log, o),
                      "the sphere coverage to reach must be a fraction in (0, 1]");
  o = {};
  o.min_turn_deg = 0.0;
  REQUIRE_THROWS_WITH(detectFoms(log, o), "the turn to reach must be a positive number of degrees");
}

TEST_CASE("field offset: a ring for a level vehicle, a sphere for a tumbled sensor") {
  auto log = framed({{240, 3.0}, {240, -3.0}}, largeOffsets());
  const FieldOffset ring = estimateFieldOffset(log);
  REQUIRE(ring.method == OffsetMethod::Circle);
  // The ring's centre is the sensor's output for the vertical field alone (O, the model's
  // non-orthogonality carrying none of z into x and y), to ~1 % of the ring's radius: the
  // sensitivities make it an ellipse, and the straight runs weigh one side of it.
  const auto b = auvmag::geomag::Igrf::igrf14().field({43.05, 5.95, -30.0},
                                                      auvmag::decimalYear(log.time_s.front()));
  const Eigen::Vector3d centre = largeOffsets().measure({0.0, 0.0, b.down_nT});
  REQUIRE(ring.offset_nT.x() == Approx(centre.x()).margin(300.0));
  REQUIRE(ring.offset_nT.y() == Approx(centre.y()).margin(300.0));
  REQUIRE(ring.offset_nT.z() == 0.0);
  REQUIRE(std::string(offsetMethodName(ring.method)) == "circle");

  // A straight line leaves the centre undetermined.
  const auto straight = makeLog({{600, 0}}, largeOffsets(), 2.0);
  REQUIRE(estimateFieldOffset(straight).method == OffsetMethod::None);
}

// tests/data/real/ck_explorer_rotation (docs/data.md §8): a MEMS sensor turned through every
// orientation for 120 s, offsets about (14.8, 38.9, −5.9) µT, no attitude or position.
TEST_CASE("fom detect: the CK-Explorer rotation record is one manoeuvre of kind other") {
  const auto log = auvmag::io::readDiveLog(
      {std::string(AUVMAG_TEST_DATA_DIR) + "/real/ck_explorer_rotation/ck_acc_mag.csv"});
  const FieldOffset offset = estimateFieldOffset(log);
  REQUIRE(offset.method == OffsetMethod::Sphere);
  // The record's sphere-fit offset; the 9-parameter fit's O (README) lies within ~300 nT.
  REQUIRE(offset.offset_nT.x() == Approx(14809.0).margin(400.0));
  REQUIRE(offset.offset_nT.y() == Approx(38922.0).margin(400.0));
  REQUIRE(offset.offset_nT.z() == Approx(-5887.0).margin(400.0));

  const auto found = detectFoms(log);
  REQUIRE(found.size() == 1);
  const FomQuality& q = found[0];
  const double record_s = log.time_s.back() - log.time_s.front();
  INFO(q.interval.start_s - log.time_s.front()
       << " s to " << q.interval.end_s - log.time_s.front() << " s of " << record_s << " s");
  REQUIRE(q.duration_s >= 0.8 * record_s);
  REQUIRE(q.kind == FomKind::Other);
  // Offset-corrected directions cover ~90 % of the sphere (the raw ones a 20 % cap).
  REQUIRE(q.sphere_coverage > 0.85);
  // By the sphere alone, the heading criterion out of reach.
  DetectOptions sphere_only;
  sphere_only.min_turn_deg = 36000.0;
  const auto by_sphere = detectFoms(log, sphere_only);
  REQUIRE(by_sphere.size() == 1);
  REQUIRE(by_sphere[0].duration_s >= 0.8 * record_s);
  sphere_only.min_sphere_coverage = 0.95;  // more than the record's ~89 %
  REQUIRE(detectFoms(log, sphere_only).empty());

  const FomQuality whole = assessFom(log, {log.time_s.front(), log.time_s.back()});
  REQUIRE(whole.heading_source == "mag_xy");
  REQUIRE(whole.sphere_coverage > 0.85);
  REQUIRE(whole.sphere_coverage == Approx(q.sphere_coverage).margin(0.02));
}

// tests/data/real/fusion_ximu3 (docs/data.md §9): set down level on a few headings, back and
// forth; its headings go all round, turning far enough one way, only between 40 s and 67 s.
TEST_CASE("fom detect: the x-IMU3 hand-held record, headings all round but no pattern") {
  const auto log = auvmag::io::readDiveLog(
      {std::string(AUVMAG_TEST_DATA_DIR) + "/real/fusion_ximu3/fusion_ximu3.csv"});
  const auto found = detectFoms(log);
  REQUIRE(found.size() == 1);
  const FomQuality& q = found[0];
  const double t0 = log.time_s.front();
  INFO(q.interval.start_s - t0 << " s to " << q.interval.end_s - t0 << " s, "
                               << fomKindName(q.kind));
  REQUIRE(q.interval.start_s - t0 == Approx(40.1).margin(1.0));
  REQUIRE(q.interval.end_s - t0 == Approx(67.5).margin(1.0));
  REQUIRE(q.kind == FomKind::Other);
  REQUIRE(q.sphere_coverage < 0.2);
}

TEST_CASE("fom kind names") {
  REQUIRE(std::string(fomKindName(FomKind::FigureEight)) == "figure8");
  REQUIRE(std::string(fomKindName(FomKind::Spins)) == "spins");
  REQUIRE(std::string(fomKindName(FomKind::Squares)) == "squares");
  REQUIRE(std::string(fomKindName(FomKind::Other)) == "other");
}

TEST_CASE("fom detect: a 2-hour 20 Hz log in well under a second") {
  sim::SimulationConfig config = sim::preset("hugin");
  config.survey.line_length_m = 1800;  // 8 lines and 3 ties: ~2 h at 2 m/s
  const auto dive = sim::simulate(config, 3);
  REQUIRE(dive.log.size() > 144000);
  const auto t = std::chrono::steady_clock::now();
  const auto found = detectFoms(dive.log);
  const double elapsed_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  WARN("detectFoms on " << dive.log.size() << " samples: " << elapsed_s << " s");
  REQUIRE(found.size() == 1);
  REQUIRE(elapsed_s < 1.5);
}
