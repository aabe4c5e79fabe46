#pragma once
// The horizontal track of a synthetic dive: straight and circular segments joined with
// continuous heading (Dubins CSC paths between the planned legs), sampled at a constant speed.
// Coordinates are local north/east metres about the origin; headings are radians clockwise
// from north.

#include <cstddef>
#include <string>
#include <vector>

#include "simulation/config.hpp"

namespace auvmag::simulation {

enum class Phase { Transit, Fom, Line, Tie, Turn };

struct Pose2 {
  double north_m = 0;
  double east_m = 0;
  double heading_rad = 0;
};

struct Segment {
  Pose2 start;
  double length_m = 0;
  int turn = 0;         ///< +1 right (clockwise seen from above), −1 left, 0 straight
  double radius_m = 0;  ///< of an arc
  Phase phase = Phase::Transit;
  int group = -1;  ///< line index (Line, Tie) or manoeuvre index (Fom); −1 otherwise

  /// Pose after s metres along the segment (0 ≤ s ≤ length_m).
  Pose2 at(double s_m) const;
  Pose2 end() const { return at(length_m); }
};

Segment straightSegment(const Pose2& from, double length_m, Phase phase, int group = -1);
Segment arcSegment(const Pose2& from, int turn, double radius_m, double sweep_rad, Phase phase,
                   int group = -1);

/// Shortest of the four circle–straight–circle paths (RSR, LSL, RSL, LSR) with turn radius
/// radius_m from one pose to another; zero-length pieces are dropped.
std::vector<Segment> dubinsPath(const Pose2& from, const Pose2& to, double radius_m, Phase phase);

/// A planned profile: survey line or tie line, from its first to its last labelled point.
struct PlannedLine {
  std::string name;  ///< "L1".., "T1"..
  bool tie = false;
  Pose2 start;
  Pose2 end;
};

/// The whole horizontal plan of a dive, before sampling.
struct DivePlan {
  std::vector<Segment> segments;
  std::vector<PlannedLine> lines;
  Pose2 fom_centre;  ///< entry point of the manoeuvre
  double survey_centre_north_m = 0, survey_centre_east_m = 0;
  double along_north = 0, along_east = 0;    ///< unit vector along the first line
  double across_north = 0, across_east = 0;  ///< unit vector across the lines (to starboard)
  /// Survey-box point for fractions along (0..1 over a line's length) and across (0..1 over
  /// the lines' span), as local north/east metres.
  void surveyPoint(double along_fraction, double across_fraction, double& north_m,
                   double& east_m) const;
  /// Across offset (metres from the survey centre) of line k.
  double lineOffset(int k) const;
  double line_length_m = 0;
  double survey_width_m = 0;
  int line_count = 0;
};

/// Lays out start → manoeuvre → transit → survey lines → tie lines for a configuration.
DivePlan planDive(const SimulationConfig& config);

/// The plan sampled every spacing_m metres of track (speed / rate).
struct TrackSamples {
  std::vector<double> north_m, east_m, heading_rad;
  std::vector<int> segment;  ///< index into DivePlan::segments
  std::vector<double> s_in_segment_m;
  std::size_t size() const { return north_m.size(); }
};

TrackSamples sampleTrack(const DivePlan& plan, double spacing_m);

}  // namespace auvmag::simulation
