#pragma once
// A magnetic target as the client's list holds it (targets.csv, docs/spec.md §17): where the
// object is, how deep, how big, how sure. Positions are in the survey's UTM zone (the grid's);
// depths positive down from the sea surface, as the log's depth.

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace auvmag::targets {

/// What the inversion made of a pick.
enum class TargetStatus {
  Fitted,      ///< the dipole converged, explains at least DetectionOptions::min_explained, has σ
  PoorFit,     ///< converged, but explains less, its position is off its samples or has no σ
  Unresolved,  ///< too few samples or no convergence: position from the pick, no depth or moment
  Linear,      ///< a linear feature (cable, pipe, chain): one row for the whole chain of picks
};

/// The analyst's verdict (workstation ▸ Targets), kept in the project.
enum class Review { Unreviewed, Accepted, Rejected };

/// "fitted", "poor_fit", "unresolved", "linear": the names of targets.csv's `status`.
const char* statusName(TargetStatus status);
TargetStatus parseStatus(const std::string& name);  ///< throws Error naming the statuses there are
/// "unreviewed", "accepted", "rejected": targets.csv's `review` and the project's reviews.
const char* reviewName(Review review);
Review parseReview(const std::string& name);  ///< throws Error naming the verdicts there are

/// The fitted point dipole and its background: the model of the total-field anomaly
/// ΔT(p) = B_dipole(p − position) · t̂ + background_nT + gradient · (p − position) horizontally,
/// t̂ the main field's unit vector. Frames: east, north (UTM m), depth (m, down); moment NED.
struct DipoleModel {
  double east_m = 0, north_m = 0, depth_m = 0;
  Eigen::Vector3d moment_ned_Am2 = Eigen::Vector3d::Zero();
  double background_nT = 0;
  double gradient_east_nT_per_m = 0, gradient_north_nT_per_m = 0;
  Eigen::Vector3d field_unit_ned = Eigen::Vector3d(0, 0, 1);  ///< t̂, from the IGRF
};

/// The modelled total-field anomaly (nT) at a sensor position.
double modelledAnomaly_nT(const DipoleModel& model, double east_m, double north_m, double depth_m);

struct Target {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  int id = 0;  ///< 1, 2, … by decreasing analytic-signal peak; stable for one run's inputs
  double lat_deg = kNaN, lon_deg = kNaN;
  double easting_m = kNaN, northing_m = kNaN;
  double depth_m = kNaN;   ///< magnetic centre below the sea surface
  double burial_m = kNaN;  ///< below the seabed (sensor depth + altitude); NaN without altitude
  double moment_Am2 = kNaN;
  double inclination_deg = kNaN, declination_deg = kNaN;  ///< of the moment (down, from north)
  double amplitude_nT = kNaN;  ///< peak-to-peak of the observed anomaly on its samples
  double fit_rms_nT = kNaN;
  double explained = kNaN;  ///< share of the samples' variance the model explains, 0–1
  double sigma_h_m = kNaN, sigma_depth_m = kNaN, sigma_moment_Am2 = kNaN;  ///< 1σ
  std::size_t n_samples = 0;
  TargetStatus status = TargetStatus::Unresolved;
  double peak_as_nT_per_m = kNaN;  ///< the analytic-signal maximum it was picked at
  double euler_depth_m = kNaN;     ///< Euler deconvolution (SI 3); NaN when off or failed
  DipoleModel model;               ///< meaningful for Fitted and PoorFit

  /// Linear: the chain's trace (east, north in m) through its picks, its length and azimuth.
  std::vector<std::array<double, 2>> trace_m;
  double length_m = kNaN, azimuth_deg = kNaN;
  std::size_t picks = 1;  ///< picks merged into this row (> 1 only for Linear)

  Review review = Review::Unreviewed;
  std::string comment;
  /// The known target (project `targets`, docs/spec.md §10) within the match radius, if any.
  std::string known_target;
  double known_distance_m = kNaN;
};

/// The analyst's verdict on one target, saved in the project by position (ids change when the
/// detection settings do).
struct TargetReview {
  double easting_m = 0, northing_m = 0;
  Review review = Review::Unreviewed;
  std::string comment;
};

/// Horizontal distance (m) from a point to a target: to its trace for a linear feature, else
/// to its position.
double distanceToTarget(const Target& target, double east_m, double north_m);

/// Gives each review to the target nearest its position within tolerance_m (a linear feature:
/// nearest its trace); reviews matching none are returned, so the caller can warn about them.
std::vector<TargetReview> applyReviews(std::vector<Target>& targets,
                                       const std::vector<TargetReview>& reviews,
                                       double tolerance_m);

/// How a targets.csv column is typed (the GeoPackage layer's field types follow it).
enum class ColumnKind { Real, Integer, Text };
struct TargetColumn {
  const char* name;
  ColumnKind kind;
};
/// targets.csv's columns in file order (docs/spec.md §17.1).
const std::vector<TargetColumn>& targetColumns();
/// One target's cells in that order as targets.csv holds them, unquoted ("" = none).
std::vector<std::string> targetCells(const Target& target);

/// targets.csv: the docs/spec.md §17 columns, id order, atomically. Throws Error naming the path.
void writeTargetList(const std::string& path, const std::vector<Target>& targets);
/// Reads targets.csv (columns by name). Throws InputError (file:line:column).
std::vector<Target> readTargetList(const std::string& path);

}  // namespace auvmag::targets
