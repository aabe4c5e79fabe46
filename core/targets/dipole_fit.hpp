#pragma once
// The point-dipole inversion of one target (Ceres): on the along-track samples near a pick,
// the model of target.hpp's DipoleModel (3D position, NED moment, background level and
// horizontal gradient: 9 unknowns) fitted by least squares to the calibrated anomaly. The
// moment and the background enter linearly, so for a given position they are solved exactly
// (variable projection) and the start positions only need to cover depth; Ceres then refines
// all nine together and its covariance at the solution, scaled by the residual variance, gives
// the σ.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "processing/butterworth.hpp"
#include "targets/target.hpp"

namespace auvmag::targets {

/// The samples of one target: sensor positions (UTM east, north; depth down, m) and the
/// total-field anomaly there (nT), in survey (along-track) order, which the σ's allowance for
/// correlated noise relies on.
///
/// When the anomaly went through the processing's zero-phase low-pass (tmi_filt, docs/spec.md
/// §4), `lowpass` names it and the model goes through it too: evaluated on every sample, split
/// into runs as processing::lowPassSegments splits a log (processing::contiguousRuns, at the
/// samples' median rate), each run filtered with the same design, and compared with the
/// anomaly on the fitted samples only. A shallow source's anomaly is as short as the filter's
/// wavelength (0.3 Hz at 1.5 m/s: 5 m); fitted unfiltered it comes out deeper and stronger.
/// The run-in a fit's samples need beyond the fitted ones for the low-passed model, in periods
/// of the cutoff (1.5 / lowpass_Hz s either side: 7.5 m at 0.3 Hz and 1.5 m/s): the filter's
/// edge is then far enough that a source 4 m below, fitted within 12 m, comes back within
/// 1e-5 m of it (3e-4 m with no run-in at all; test_dipole_lowpass).
constexpr double kLowPassRunIn_periods = 1.5;

struct DipoleSamples {
  std::vector<double> east_m, north_m, depth_m, anomaly_nT;
  /// Sample times (s, not decreasing); needed only with a low-pass.
  std::vector<double> time_s;
  /// 0: the sample is only there for the filter's run-in (outside the fit radius); its anomaly
  /// is not used and may be NaN. Empty = every sample is fitted.
  std::vector<std::uint8_t> fitted;
  /// The low-pass the anomaly went through; lowpass_Hz 0 = none (the model is not filtered).
  processing::FilterOptions lowpass = [] {
    processing::FilterOptions none;
    none.lowpass_Hz = 0;
    return none;
  }();
  std::size_t size() const { return anomaly_nT.size(); }
};

struct DipoleFit {
  DipoleModel model;
  /// Covariance of (east, north, depth, m_n, m_e, m_d, background, gradient east, north),
  /// scaled by the residual variance and the residuals' autocorrelation time along track
  /// (m², A²m⁴, nT²…).
  Eigen::Matrix<double, 9, 9> covariance = Eigen::Matrix<double, 9, 9>::Zero();
  double rms_nT = 0;          ///< of the residual on the fitted samples
  double explained = 0;       ///< 1 − Σ residual² / Σ (anomaly − mean)², fitted samples
  std::size_t n_samples = 0;  ///< the fitted samples
  /// The model at the fitted samples, in their order, through the low-pass when there is one:
  /// what the anomaly was compared with (modelledAnomaly_nT is the unfiltered dipole).
  std::vector<double> modelled_nT;
  bool converged = false;
  /// σ of the horizontal position (the larger semi-axis of the 1σ ellipse), the depth and
  /// the moment's magnitude.
  double sigma_h_m = 0, sigma_depth_m = 0, sigma_moment_Am2 = 0;
};

/// Fits the dipole below the start position (east, north of the pick; the source is searched
/// between 0.3 m and max_depth_below_m below the deepest sensor). field_unit_ned: the main
/// field's direction t̂ in the samples' frame, north being grid north (the IGRF's declination
/// less the meridian convergence); the fitted moment is in that frame too. Throws Error for
/// fewer than 10 fitted samples, non-finite values (a fitted sample's anomaly, any sample's
/// position, or its time with a low-pass), decreasing times, a low-pass at or above the
/// samples' Nyquist frequency, or max_depth_below_m ≤ 0.3 m.
DipoleFit fitDipole(const DipoleSamples& samples, const Eigen::Vector3d& field_unit_ned,
                    double start_east_m, double start_north_m, double max_depth_below_m = 20);

}  // namespace auvmag::targets
