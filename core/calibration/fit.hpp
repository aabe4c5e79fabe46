#pragma once
// Least-squares fit of the Olsen9 model (docs/spec.md §3) to total-field references, after Olsen et
// al. 2003 and Munsch et al. 2007 as used by Oehler et al. 2024:
//   minimise Σ ρ(r_i²),  r_i = F_ref,i − |P⁻¹ S⁻¹ (H_mes,i − O)|
// with Ceres (Levenberg–Marquardt, analytic Jacobian), followed by the covariance at the
// solution and an observability analysis that names and holds the parameter combinations the
// manoeuvre does not determine.
//
// The result follows ceres::Solver::Summary: termination, message, iterations,
// isSolutionUsable(), briefReport().

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "calibration/fit_quality.hpp"
#include "calibration/olsen9.hpp"
#include "common/progress.hpp"

namespace auvmag::calibration {

/// Samples of one or several manoeuvres: the measured vector (sensor frame) and the reference
/// total field at the same instant. Optional channels (heading, time) serve the summaries.
struct FitSamples {
  std::vector<Eigen::Vector3d> h_mes_nT;
  std::vector<double> f_ref_nT;
  std::vector<double> heading_deg;  ///< empty or one per sample (NaN = unknown)
  std::vector<double> time_s;       ///< empty or one per sample (Unix seconds)
  /// Samples of the interval left out because a channel was NaN (reported, never silent).
  std::size_t skipped_nan = 0;

  std::size_t size() const { return h_mes_nT.size(); }
  /// Appends `other` (the joint fit over several manoeuvres).
  void append(const FitSamples& other);
};

enum class RobustLoss { None, Huber };

struct FitOptions {
  RobustLoss loss = RobustLoss::None;
  /// Huber scale (nT): residuals larger than this count linearly.
  double huber_nT = 5.0;
  /// Start of the iterations and value the undetermined combinations are held at.
  Olsen9 prior{};
  /// Observability rule: in parameters scaled by kEffectScale (changes that each alter a
  /// component by about 100 nT), a combination whose one-sigma uncertainty
  /// max(σ_robust, sigma_floor_nT) / singular value exceeds observability_limit is undetermined
  /// and held at the prior (σ_robust = 1.4826 × MAD of the residuals). The floor keeps
  /// noise-free data from claiming to determine everything.
  double observability_limit = 1.0;
  double sigma_floor_nT = 0.5;
  /// Plausibility of the offsets, relative to the field: |O_k| up to this many times the
  /// largest reference total field of the samples is plausible (hard-iron offsets of a MEMS
  /// sensor near a battery or motor can exceed the Earth's field); beyond it an offset is held
  /// at the prior, and Ceres searches up to 1.5 times as far. The sensitivities (|S − 1| ≤ 0.2)
  /// and angles (|u| ≤ 10°) have fixed relative limits.
  double offset_limit_factor = 3.0;
  /// Verdict (fit_quality.hpp): a calibrated residual RMS above this many times the noise
  /// estimated from the residual's sample-to-sample differences is at best poor.
  double poor_noise_factor = 5.0;
  int max_iterations = 100;
  std::size_t min_samples = 50;
  bool compute_covariance = true;
  /// How the covariance is formed. Information: (Σ wᵢ JᵢᵀJᵢ + holds)⁻¹ from the 9 × 9
  /// information matrix (wᵢ = ρ'(rᵢ²), the robust weight), the same quantity as
  /// ceres::Covariance for this one-block problem at a fraction of the cost on long
  /// manoeuvres. Ceres: ceres::Covariance (sparse QR) on the solved problem; the tests check
  /// that both agree.
  enum class CovarianceMethod { Information, Ceres };
  CovarianceMethod covariance_method = CovarianceMethod::Information;
};

/// How well the manoeuvre determines the 9 parameters.
struct Observability {
  /// Singular values of the Jacobian at the solution with the parameters scaled by
  /// kEffectScale, descending, divided by the largest (so the first is 1).
  std::vector<double> relative_singular_values;
  /// One-sigma uncertainty of each of those combinations (same order, scaled units; above
  /// FitOptions::observability_limit = undetermined).
  std::vector<double> combination_sigma;
  /// Unit right singular vectors (scaled parameters) of the held combinations.
  std::vector<Eigen::Matrix<double, 9, 1>> held_directions;
  /// Scales of S1..O3: 2e-3, 2e-3 rad, 100 nT (each moves a component by ~100 nT in a
  /// 50,000 nT field).
  static constexpr std::array<double, 9> kEffectScale = {2e-3, 2e-3,  2e-3,  2e-3, 2e-3,
                                                         2e-3, 100.0, 100.0, 100.0};
  /// Per parameter: true if it takes a main part in a held combination (|component| ≥ half
  /// the largest) or was held for being implausible.
  std::array<bool, 9> held{};
  /// Fraction of the unit sphere's equal-area cells (kSphereCells of them) hit by the measured
  /// field direction in the sensor frame, once the offsets of the fit's start (the algebraic
  /// ellipsoid fit, else the prior) are removed.
  double sphere_coverage = 0;
  /// Largest angle between a measured field direction and their mean direction (degrees), of the
  /// same offset-corrected directions.
  double max_angle_from_mean_deg = 0;
  static constexpr int kSphereBands = 12;    ///< bands of equal height in z (equal area)
  static constexpr int kSphereSectors = 24;  ///< sectors of 15° in azimuth
  static constexpr int kSphereCells = kSphereBands * kSphereSectors;
};

enum class FitTermination { Convergence, NoConvergence, Failure, Cancelled };

struct FitResult {
  Olsen9 params;
  /// One-sigma uncertainties (S dimensionless, u in radians, O in nT); the covariance is
  /// σ²(JᵀJ)⁻¹ with σ² = RSS/(n − 9).
  Olsen9 sigma;
  Eigen::Matrix<double, 9, 9> correlation = Eigen::Matrix<double, 9, 9>::Identity();
  bool has_covariance = false;
  Observability observability;

  FitTermination termination = FitTermination::Failure;
  std::string message;
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;  ///< Ceres cost: ½ Σ ρ(r²)
  std::size_t samples = 0;                  ///< samples used
  std::size_t skipped_nan = 0;              ///< samples left out (NaN)
  double residual_std_nT = 0;               ///< sqrt(RSS/(n − 9)) at the solution
  /// Things the user must know: undetermined or absurd parameters, NaN samples, poor fit.
  std::vector<std::string> warnings;
  /// Whether to apply it (judgeFit on the fitted samples).
  FitQuality quality;

  bool isSolutionUsable() const;
  std::string briefReport() const;
};

std::string toString(FitTermination t);

/// Fits Olsen9 to the samples. Throws Error for unusable input (fewer than min_samples finite
/// samples, non-finite values, non-positive reference) before any Ceres call; NaN samples are
/// dropped and counted. Honours progress cancellation (throws Cancelled).
FitResult fitOlsen9(const FitSamples& samples, const FitOptions& options = {},
                    const Progress* progress = nullptr);

/// F − F_ref statistics of a set of samples under a calibration (the summaries of docs/spec.md §3).
struct ResidualStats {
  std::size_t samples = 0;
  double std_raw_nT = 0, std_cal_nT = 0;  ///< standard deviation of F − F_ref
  double p2p_raw_nT = 0, p2p_cal_nT = 0;  ///< peak-to-peak of F − F_ref
  /// Peak-to-peak of the heading-binned (36 × 10°) mean of F − F_ref; NaN without heading.
  double heading_effect_raw_nT = 0, heading_effect_cal_nT = 0;
  /// 100·(1 − cal/raw) of the heading effect; NaN without heading.
  double heading_effect_removed_pct = 0;
};

/// raw: F = |H_mes|; cal: F = |H_cal| under `params`.
ResidualStats residualStats(const FitSamples& samples, const Olsen9& params);

/// The equal-area cell (0 … Observability::kSphereCells − 1) of the direction of h, or −1 for
/// a zero or non-finite vector.
int sphereCell(const Eigen::Vector3d& h);

/// Equal-area sphere coverage and the largest angle from the mean direction, of the field
/// directions in the sensor frame (see Observability).
void directionCoverage(const std::vector<Eigen::Vector3d>& h_nT, double& coverage,
                       double& max_angle_from_mean_deg);

}  // namespace auvmag::calibration
