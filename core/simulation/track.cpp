#include "simulation/track.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/error.hpp"
#include "common/units.hpp"

namespace auvmag::simulation {
namespace {

double wrapTwoPi(double a) {
  double w = std::fmod(a, 2 * kPi);
  if (w < 0) w += 2 * kPi;
  // A sweep that is a rounding error short of a full turn is no turn at all (otherwise a
  // straight-ahead join would become a loop).
  if (w > 2 * kPi - 1e-9) w = 0;
  return w;
}

struct Vec2 {
  double n, e;
};

Vec2 unit(double heading_rad) { return {std::cos(heading_rad), std::sin(heading_rad)}; }

// Centre of the turning circle of a pose turning `turn` (+1 right, −1 left).
Vec2 turnCentre(const Pose2& p, int turn, double radius_m) {
  const Vec2 side = unit(p.heading_rad + turn * kPi / 2);
  return {p.north_m + radius_m * side.n, p.east_m + radius_m * side.e};
}

struct Candidate {
  double total_m = std::numeric_limits<double>::infinity();
  double sweep1 = 0, straight = 0, sweep2 = 0;
  int turn1 = 0, turn2 = 0;
};

Candidate csc(const Pose2& from, const Pose2& to, double r, int turn1, int turn2) {
  Candidate c;
  const Vec2 c1 = turnCentre(from, turn1, r);
  const Vec2 c2 = turnCentre(to, turn2, r);
  const double dn = c2.n - c1.n, de = c2.e - c1.e;
  const double d = std::hypot(dn, de);
  double heading_t = 0, straight = 0;
  if (turn1 == turn2) {
    straight = d;
    // Coincident circles: the join is one arc, the straight direction is the start heading.
    heading_t = d < 1e-9 ? from.heading_rad : std::atan2(de, dn);
  } else {
    if (d < 2 * r) return c;  // inner tangent does not exist
    straight = std::sqrt(d * d - 4 * r * r);
    heading_t = std::atan2(de, dn) + turn1 * std::atan2(2 * r, straight);
  }
  c.sweep1 = wrapTwoPi(turn1 * (heading_t - from.heading_rad));
  c.sweep2 = wrapTwoPi(turn2 * (to.heading_rad - heading_t));
  c.straight = straight;
  c.turn1 = turn1;
  c.turn2 = turn2;
  c.total_m = r * (c.sweep1 + c.sweep2) + straight;
  return c;
}

void append(std::vector<Segment>& out, const std::vector<Segment>& more) {
  out.insert(out.end(), more.begin(), more.end());
}

}  // namespace

Pose2 Segment::at(double s_m) const {
  if (turn == 0) {
    const Vec2 u = unit(start.heading_rad);
    return {start.north_m + s_m * u.n, start.east_m + s_m * u.e, start.heading_rad};
  }
  const Vec2 c = turnCentre(start, turn, radius_m);
  const double heading = start.heading_rad + turn * s_m / radius_m;
  const Vec2 side = unit(heading + turn * kPi / 2);
  return {c.n - radius_m * side.n, c.e - radius_m * side.e, heading};
}

Segment straightSegment(const Pose2& from, double length_m, Phase phase, int group) {
  Segment s;
  s.start = from;
  s.length_m = length_m;
  s.phase = phase;
  s.group = group;
  return s;
}

Segment arcSegment(const Pose2& from, int turn, double radius_m, double sweep_rad, Phase phase,
                   int group) {
  Segment s;
  s.start = from;
  s.length_m = radius_m * sweep_rad;
  s.turn = turn;
  s.radius_m = radius_m;
  s.phase = phase;
  s.group = group;
  return s;
}

std::vector<Segment> dubinsPath(const Pose2& from, const Pose2& to, double radius_m, Phase phase) {
  Candidate best;
  for (int t1 : {1, -1})
    for (int t2 : {1, -1}) {
      const Candidate c = csc(from, to, radius_m, t1, t2);
      if (c.total_m < best.total_m) best = c;
    }
  std::vector<Segment> path;
  Pose2 p = from;
  constexpr double kMinLength_m = 1e-6;
  if (best.sweep1 * radius_m > kMinLength_m) {
    path.push_back(arcSegment(p, best.turn1, radius_m, best.sweep1, phase));
    p = path.back().end();
  }
  if (best.straight > kMinLength_m) {
    path.push_back(straightSegment(p, best.straight, phase));
    p = path.back().end();
  }
  if (best.sweep2 * radius_m > kMinLength_m)
    path.push_back(arcSegment(p, best.turn2, radius_m, best.sweep2, phase));
  return path;
}

void DivePlan::surveyPoint(double along_fraction, double across_fraction, double& north_m,
                           double& east_m) const {
  const double a = (along_fraction - 0.5) * line_length_m;
  const double c = (across_fraction - 0.5) * survey_width_m;
  north_m = survey_centre_north_m + a * along_north + c * across_north;
  east_m = survey_centre_east_m + a * along_east + c * across_east;
}

double DivePlan::lineOffset(int k) const {
  return line_count > 1 ? (k - 0.5 * (line_count - 1)) * (survey_width_m / (line_count - 1)) : 0.0;
}

namespace {

void checkPlan(const SurveyPlan& sv, const FomPlan& fom) {
  if (sv.lines < 1) throw Error("the survey needs at least one line");
  if (sv.tie_lines < 0) throw Error("the number of tie lines cannot be negative");
  if (!(sv.line_length_m > 0) || !(sv.line_spacing_m > 0) || !(sv.turn_radius_m > 0) ||
      !(sv.run_in_m >= 0))
    throw Error("line length, line spacing and turn radius must be positive");
  if (!(fom.radius_m > 0) || fom.repeats < 1 ||
      (fom.pattern == FomPattern::Squares && !(fom.side_m > 2 * fom.radius_m)))
    throw Error(
        "the calibration manoeuvre needs a positive radius, at least one repeat and "
        "(squares) a side longer than two corner radii");
}

// The manoeuvre is flown south of the start, the survey lies north-east of it beyond the
// standoff, so the calibration sees no anomaly of the survey area.
void placeSurvey(const SurveyPlan& sv, const FomPlan& fom, DivePlan& plan) {
  plan.line_count = sv.lines;
  plan.line_length_m = sv.line_length_m;
  plan.survey_width_m = (sv.lines - 1) * sv.line_spacing_m;
  plan.fom_centre = {-150.0, 0.0, 0.0};
  const double fom_extent_m =
      fom.pattern == FomPattern::Squares ? std::sqrt(2.0) * fom.side_m : 2 * fom.radius_m;
  const double ties_run_m = plan.survey_width_m + sv.line_spacing_m + 2 * sv.run_in_m;
  const double half_diagonal_m =
      0.5 * std::hypot(sv.line_length_m + 2 * sv.run_in_m, std::max(ties_run_m, 1.0));
  const double reach_m = fom_extent_m + fom.standoff_m + half_diagonal_m;
  const Vec2 ne = unit(degToRad(45));
  plan.survey_centre_north_m = plan.fom_centre.north_m + reach_m * ne.n;
  plan.survey_centre_east_m = plan.fom_centre.east_m + reach_m * ne.e;
  const double az = degToRad(sv.azimuth_deg);
  plan.along_north = std::cos(az);
  plan.along_east = std::sin(az);
  plan.across_north = std::cos(az + kPi / 2);
  plan.across_east = std::sin(az + kPi / 2);
}

// Appends segments to the plan, keeping the pose where the track so far ends.
struct TrackBuilder {
  DivePlan& plan;
  const SurveyPlan& sv;
  Pose2 p;

  void add(const Segment& s) {
    plan.segments.push_back(s);
    p = s.end();
  }

  // A labelled straight with its unlabelled run-in and run-out, joined to the track so far.
  void profile(const std::string& name, bool tie, double n0, double e0, double heading,
               double length_m, Phase join_phase, int group) {
    const Vec2 u = unit(heading);
    const Pose2 run_in{n0 - sv.run_in_m * u.n, e0 - sv.run_in_m * u.e, heading};
    append(plan.segments, dubinsPath(p, run_in, sv.turn_radius_m, join_phase));
    p = run_in;
    const Phase phase = tie ? Phase::Tie : Phase::Line;
    if (sv.run_in_m > 0) add(straightSegment(p, sv.run_in_m, join_phase));
    const Pose2 first = p;
    add(straightSegment(p, length_m, phase, group));
    plan.lines.push_back({name, tie, first, p});
    if (sv.run_in_m > 0) add(straightSegment(p, sv.run_in_m, Phase::Turn));
  }
};

void addManoeuvre(const FomPlan& fom, TrackBuilder& b) {
  switch (fom.pattern) {
    case FomPattern::FigureEight:
      for (int i = 0; i < fom.repeats; ++i) {
        b.add(arcSegment(b.p, +1, fom.radius_m, 2 * kPi, Phase::Fom, 0));
        b.add(arcSegment(b.p, -1, fom.radius_m, 2 * kPi, Phase::Fom, 0));
      }
      break;
    case FomPattern::Spins:
      b.add(arcSegment(b.p, +1, fom.radius_m, 2 * kPi * fom.repeats, Phase::Fom, 0));
      b.add(arcSegment(b.p, -1, fom.radius_m, 2 * kPi * fom.repeats, Phase::Fom, 0));
      break;
    case FomPattern::Squares:
      for (int i = 0; i < 4 * fom.repeats; ++i) {
        b.add(straightSegment(b.p, fom.side_m - 2 * fom.radius_m, Phase::Fom, 0));
        b.add(arcSegment(b.p, +1, fom.radius_m, kPi / 2, Phase::Fom, 0));
      }
      break;
  }
}

void addSurveyLines(TrackBuilder& b, double az) {
  const SurveyPlan& sv = b.sv;
  const DivePlan& plan = b.plan;
  for (int k = 0; k < sv.lines; ++k) {
    const bool reversed = k % 2 == 1;
    const double heading = az + (reversed ? kPi : 0.0);
    const double along0 = reversed ? 0.5 * sv.line_length_m : -0.5 * sv.line_length_m;
    const double off = plan.lineOffset(k);
    const double n0 =
        plan.survey_centre_north_m + along0 * plan.along_north + off * plan.across_north;
    const double e0 = plan.survey_centre_east_m + along0 * plan.along_east + off * plan.across_east;
    b.profile("L" + std::to_string(k + 1), false, n0, e0, heading, sv.line_length_m,
              k == 0 ? Phase::Transit : Phase::Turn, k);
  }
}

// Tie lines cross every line with half a spacing to spare at each end; they are flown from
// the end where the last line finished, alternating direction.
void addTieLines(TrackBuilder& b, double az) {
  const SurveyPlan& sv = b.sv;
  const DivePlan& plan = b.plan;
  const bool last_forward = (sv.lines - 1) % 2 == 0;
  const double half_tie_m = 0.5 * (plan.survey_width_m + sv.line_spacing_m);
  for (int j = 0; j < sv.tie_lines; ++j) {
    const int slot = last_forward ? sv.tie_lines - 1 - j : j;
    const double along =
        -0.5 * sv.line_length_m + sv.line_length_m * (slot + 1) / (sv.tie_lines + 1);
    const bool toward_port = j % 2 == 0;  // the last line lies at the starboard edge
    const double heading = az + (toward_port ? -kPi / 2 : kPi / 2);
    const double across0 = toward_port ? half_tie_m : -half_tie_m;
    const double n0 =
        plan.survey_centre_north_m + along * plan.along_north + across0 * plan.across_north;
    const double e0 =
        plan.survey_centre_east_m + along * plan.along_east + across0 * plan.across_east;
    b.profile("T" + std::to_string(j + 1), true, n0, e0, heading, 2 * half_tie_m, Phase::Turn,
              sv.lines + j);
  }
}

}  // namespace

DivePlan planDive(const SimulationConfig& config) {
  const SurveyPlan& sv = config.survey;
  const FomPlan& fom = config.fom;
  checkPlan(sv, fom);

  DivePlan plan;
  placeSurvey(sv, fom, plan);

  // Straight, steady runs into and out of the manoeuvre, long enough that the vehicle's
  // attitude response to the transit's turns has died away inside it.
  const double steady_m = 2 * config.smoothing_s * config.vehicle.speed_mps;
  const Pose2 start{0.0, 0.0, kPi};
  const Pose2 lead_in{plan.fom_centre.north_m - steady_m, plan.fom_centre.east_m,
                      plan.fom_centre.heading_rad};
  append(plan.segments, dubinsPath(start, lead_in, sv.turn_radius_m, Phase::Transit));
  plan.segments.push_back(straightSegment(lead_in, steady_m, Phase::Transit));

  TrackBuilder b{plan, sv, plan.fom_centre};
  addManoeuvre(fom, b);
  b.add(straightSegment(b.p, steady_m, Phase::Transit));
  const double az = degToRad(sv.azimuth_deg);
  addSurveyLines(b, az);
  addTieLines(b, az);
  return plan;
}

TrackSamples sampleTrack(const DivePlan& plan, double spacing_m) {
  if (!(spacing_m > 0)) throw Error("the sample spacing along the track must be positive");
  double total_m = 0;
  for (const Segment& s : plan.segments) total_m += s.length_m;
  const auto n = static_cast<std::size_t>(std::floor(total_m / spacing_m)) + 1;
  TrackSamples t;
  t.north_m.resize(n);
  t.east_m.resize(n);
  t.heading_rad.resize(n);
  t.segment.resize(n);
  t.s_in_segment_m.resize(n);
  std::size_t seg = 0;
  double seg_start_m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) * spacing_m;
    while (seg + 1 < plan.segments.size() && s >= seg_start_m + plan.segments[seg].length_m) {
      seg_start_m += plan.segments[seg].length_m;
      ++seg;
    }
    const double local = std::min(s - seg_start_m, plan.segments[seg].length_m);
    const Pose2 pose = plan.segments[seg].at(local);
    t.north_m[i] = pose.north_m;
    t.east_m[i] = pose.east_m;
    t.heading_rad[i] = pose.heading_rad;
    t.segment[i] = static_cast<int>(seg);
    t.s_in_segment_m[i] = local;
  }
  return t;
}

}  // namespace auvmag::simulation
