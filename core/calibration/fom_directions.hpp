#pragma once
// Field directions for judging manoeuvres before any fit (docs/spec.md §2 `fom detect`). A
// hard-iron offset as large as the Earth's field (a MEMS sensor) pins the raw vectors to a small
// cap, so their directions say little about how the sensor turned; the offset is therefore
// estimated once over the whole log and removed before directions, and headings derived from them,
// are judged.

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "io/dive_log.hpp"

namespace auvmag::calibration {

/// How the log-wide offset was found.
enum class OffsetMethod {
  None,    ///< not determined: the raw vectors are used
  Circle,  ///< centre of the circle the x–y components trace (a vehicle turning level)
  Sphere,  ///< centre of the sphere the vectors lie on (a sensor turned about several axes)
};

struct FieldOffset {
  Eigen::Vector3d offset_nT = Eigen::Vector3d::Zero();
  OffsetMethod method = OffsetMethod::None;
};

/// "none", "circle", "sphere".
const char* offsetMethodName(OffsetMethod method);

/// The offset of the log's magnetometer, from all its finite mag vectors: a sphere (fitSphere)
/// when the vectors spread in three dimensions (smallest principal standard deviation at least
/// a fifth of the largest), else a circle fitted to mag_x/mag_y with no z offset (a vehicle
/// flying level turns the field about z, which leaves the sphere's centre along z undetermined).
/// None when the log has no vectors, the fit is undetermined or implausible: a residual over a
/// fifth of the radius, an offset beyond 3 radii (FitOptions::offset_limit_factor), or, for the
/// circle, points that do not go round its centre (an angular gap of 180° or more).
FieldOffset estimateFieldOffset(const io::DiveLog& log);

/// Heading of sample i for coverage purposes (degrees in [0, 360), NaN if unknown): the heading
/// column, else the direction of the offset-corrected horizontal field in the sensor frame
/// (mag_x, mag_y less the offset), which turns with the heading, mirrored and rotated.
double coverageHeading(const io::DiveLog& log, std::size_t i, const FieldOffset& offset);

/// a − b brought into (−180, 180]: the step between two headings, to unwrap them.
double headingStep_deg(double a_deg, double b_deg);

/// Width of the play through which headings are followed to measure a turn (FomQuality::
/// heading_turn_deg): wider than the sway of a heading proxy on a straight run (a degree or
/// two as the vehicle rolls), so neither that nor noise adds to the turn.
inline constexpr double kHeadingPlay_deg = 10.0;

/// The next output of a play (backlash) of kHeadingPlay_deg on unwrapped headings: `held_deg`
/// is the previous output; it moves only when `unwrapped_deg` is more than half the play away.
double followWithPlay_deg(double held_deg, double unwrapped_deg);

/// Largest run of empty 1° bins, circularly (360 when all are empty): the widest arc of
/// headings no sample visited. Bin k holds the samples in [k, k + 1)°.
int largestGap_deg(const std::array<int, 360>& count);

}  // namespace auvmag::calibration
