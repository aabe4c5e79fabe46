#include <catch2/catch.hpp>
#include <cmath>

#include "common/units.hpp"
#include "simulation/presets.hpp"
#include "simulation/track.hpp"

using namespace auvmag::simulation;
using auvmag::kPi;

namespace {

double angleDiff(double a, double b) { return std::remainder(a - b, 2 * kPi); }

double pathLength(const std::vector<Segment>& path) {
  double s = 0;
  for (const Segment& seg : path) s += seg.length_m;
  return s;
}

void requireContinuous(const std::vector<Segment>& path, const Pose2& from, const Pose2& to) {
  REQUIRE(!path.empty());
  Pose2 p = from;
  for (const Segment& s : path) {
    REQUIRE(std::hypot(s.start.north_m - p.north_m, s.start.east_m - p.east_m) < 1e-6);
    REQUIRE(std::abs(angleDiff(s.start.heading_rad, p.heading_rad)) < 1e-9);
    p = s.end();
  }
  REQUIRE(std::hypot(p.north_m - to.north_m, p.east_m - to.east_m) < 1e-6);
  REQUIRE(std::abs(angleDiff(p.heading_rad, to.heading_rad)) < 1e-9);
}

// Whether two planned profiles cross inside both (proper intersection).
bool crosses(const PlannedLine& a, const PlannedLine& b) {
  auto side = [](const PlannedLine& l, const Pose2& p) {
    return (l.end.north_m - l.start.north_m) * (p.east_m - l.start.east_m) -
           (l.end.east_m - l.start.east_m) * (p.north_m - l.start.north_m);
  };
  return side(a, b.start) * side(a, b.end) < 0 && side(b, a.start) * side(b, a.end) < 0;
}
}  // namespace

TEST_CASE("an arc turns the heading by length over radius and to starboard in a right turn") {
  const Segment s = arcSegment({0, 0, 0}, +1, 10, kPi / 2, Phase::Turn);
  REQUIRE(s.length_m == Approx(10 * kPi / 2));
  const Pose2 e = s.end();
  REQUIRE(e.north_m == Approx(10.0));
  REQUIRE(e.east_m == Approx(10.0));
  REQUIRE(e.heading_rad == Approx(kPi / 2));
  const Pose2 l = arcSegment({0, 0, 0}, -1, 10, kPi / 2, Phase::Turn).end();
  REQUIRE(l.east_m == Approx(-10.0));
}

TEST_CASE("Dubins paths join any two poses with continuous heading") {
  const std::vector<std::pair<Pose2, Pose2>> cases = {
      {{0, 0, 0}, {100, 50, 1.0}},
      {{0, 0, 0}, {0, 20, kPi}},  // lawnmower U-turn, spacing = 2 R: coincident circles
      {{0, 0, 0}, {5, 3, -2.0}},  // close: circles overlap, inner tangents fail
      {{10, -20, 3.0}, {-300, 400, 0.3}},
      {{0, 0, 1.0}, {50 * std::cos(1.0), 50 * std::sin(1.0), 1.0}},  // straight ahead
  };
  for (const auto& [from, to] : cases) {
    const auto path = dubinsPath(from, to, 10, Phase::Transit);
    requireContinuous(path, from, to);
    REQUIRE(pathLength(path) >=
            std::hypot(to.north_m - from.north_m, to.east_m - from.east_m) - 1e-9);
  }
  // The U-turn of two lines 2 R apart is one half circle; straight ahead is one straight.
  REQUIRE(pathLength(dubinsPath({0, 0, 0}, {0, 20, kPi}, 10, Phase::Turn)) == Approx(10 * kPi));
  const auto ahead =
      dubinsPath({0, 0, 1.0}, {50 * std::cos(1.0), 50 * std::sin(1.0), 1.0}, 10, Phase::Transit);
  REQUIRE(ahead.size() == 1);
  REQUIRE(ahead[0].length_m == Approx(50.0));
}

TEST_CASE("the planned track is continuous and its lines are parallel and evenly spaced") {
  for (const std::string& name : presetNames()) {
    const SimulationConfig c = preset(name);
    const DivePlan plan = planDive(c);
    Pose2 p = plan.segments.front().start;
    REQUIRE(p.north_m == 0.0);
    for (const Segment& s : plan.segments) {
      REQUIRE(std::hypot(s.start.north_m - p.north_m, s.start.east_m - p.east_m) < 1e-6);
      REQUIRE(std::abs(angleDiff(s.start.heading_rad, p.heading_rad)) < 1e-9);
      p = s.end();
    }
    REQUIRE(plan.lines.size() == static_cast<std::size_t>(c.survey.lines + c.survey.tie_lines));
    for (int k = 0; k + 1 < c.survey.lines; ++k) {
      const PlannedLine& a = plan.lines[k];
      const PlannedLine& b = plan.lines[k + 1];
      // Opposite directions, one spacing apart.
      REQUIRE(std::abs(angleDiff(a.start.heading_rad, b.start.heading_rad + kPi)) < 1e-9);
      const double dn = b.start.north_m - a.end.north_m, de = b.start.east_m - a.end.east_m;
      REQUIRE(std::hypot(dn, de) == Approx(c.survey.line_spacing_m).epsilon(1e-9));
    }
  }
}

TEST_CASE("every tie line crosses every survey line") {
  SimulationConfig c = preset("nemosens");
  for (int ties : {2, 3, 5}) {
    c.survey.tie_lines = ties;
    const DivePlan plan = planDive(c);
    int crossings = 0;
    for (const PlannedLine& line : plan.lines) {
      if (line.tie) continue;
      for (const PlannedLine& tie : plan.lines) {
        if (!tie.tie) continue;
        crossings += crosses(line, tie);
      }
    }
    REQUIRE(crossings == c.survey.lines * ties);
  }
}

TEST_CASE("sampling walks the plan at a constant spacing") {
  const DivePlan plan = planDive(preset("sentry"));
  const TrackSamples t = sampleTrack(plan, 0.1);
  double total = 0;
  for (const Segment& s : plan.segments) total += s.length_m;
  REQUIRE(t.size() == static_cast<std::size_t>(std::floor(total / 0.1)) + 1);
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double step = std::hypot(t.north_m[i] - t.north_m[i - 1], t.east_m[i] - t.east_m[i - 1]);
    REQUIRE(step <= 0.1 + 1e-9);
    REQUIRE(step > 0.099);  // chords of the tightest (10 m) turn are barely shorter
  }
}
