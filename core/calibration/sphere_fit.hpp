#pragma once
// Offset-only models of a 3-axis magnetometer: the measured vectors lie on a sphere about the
// hard-iron offset. Closed-form linear least squares, used to start the Olsen9 fit, to correct
// field directions before judging a manoeuvre's coverage, and as the baseline a 9-parameter
// calibration must beat (issue 11, docs/spec.md §3 "quality").

#include <Eigen/Core>
#include <vector>

namespace auvmag::calibration {

struct SphereFit {
  Eigen::Vector3d offset_nT = Eigen::Vector3d::Zero();
  /// Radius of the sphere (fitSphere), or the RMS of the reference field (fitOffsetOnly).
  double radius_nT = 0;
  /// fitSphere: RMS of |h − o| − r over n − 4 degrees of freedom; fitOffsetOnly: RMS of
  /// F_ref − |h − o|, sqrt(RSS / (n − 3)).
  double residual_rms_nT = 0;
};

/// Sphere of free radius through the vectors: |h − o|² = r² is linear in (o, r² − |o|²).
/// Throws Error when the vectors do not determine a centre (fewer than 4, or all on a plane:
/// a rotation about one axis only).
SphereFit fitSphere(const std::vector<Eigen::Vector3d>& h_nT);

/// Offset-only calibration against a reference: minimises Σ (F_ref,i − |h_i − o|)². Starts
/// from the linear form |h|² − F_ref² = 2 hᵀo − |o|² (|o|² taken as a fourth unknown) and
/// refines o by Gauss–Newton. Throws Error like fitSphere, or when the sizes differ.
SphereFit fitOffsetOnly(const std::vector<Eigen::Vector3d>& h_nT,
                        const std::vector<double>& f_ref_nT);

}  // namespace auvmag::calibration
