#pragma once
// What the parts of fitOlsen9 share: fit.cpp (inputs, the solves and the holds),
// fit_observability.cpp (the spectrum the holds come from, the warnings about them) and
// fit_covariance.cpp (sigma and the correlations). Not part of the calibration interface.

#include <ceres/solver.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <set>
#include <string>
#include <vector>

#include "calibration/fit.hpp"
#include "calibration/olsen9_cost.hpp"
#include "common/error.hpp"
#include "common/units.hpp"

namespace auvmag::calibration::fit_detail {

using Vector9 = Eigen::Matrix<double, 9, 1>;
using Matrix9 = Eigen::Matrix<double, 9, 9>;

// Calls visit(residuals, jacobian_or_null, count) over runs of at most kVisitRows samples,
// so that long manoeuvres never need an n × 9 matrix in memory (allocating and faulting in
// megabytes costs more than the arithmetic).
constexpr std::size_t kVisitRows = 256;
template <typename Visit>
void visitResiduals(const FitSamples& s, const Vector9& theta, bool with_jacobian, Visit visit) {
  std::array<double, kVisitRows> r;
  std::array<double, kVisitRows * 9> J;
  const double* params[1] = {theta.data()};
  double* jac[1] = {J.data()};
  for (std::size_t i = 0; i < s.size(); i += kVisitRows) {
    const std::size_t count = std::min(kVisitRows, s.size() - i);
    const Olsen9Cost cost(&s.h_mes_nT[i], &s.f_ref_nT[i], count);
    if (!cost.Evaluate(params, r.data(), with_jacobian ? jac : nullptr)) {
      throw Error("the calibration model is undefined at the solution");
    }
    visit(r.data(), with_jacobian ? J.data() : nullptr, count);
  }
}

using RowJacobian = Eigen::Matrix<double, Eigen::Dynamic, 9, Eigen::RowMajor>;

// JᵀJ of the data at theta; with weight(r) > 0 each row counts weight(r) times.
template <typename Weight>
Matrix9 normalMatrix(const FitSamples& s, const Vector9& theta, Weight weight) {
  Matrix9 JtJ = Matrix9::Zero();
  visitResiduals(s, theta, true, [&](const double* r, const double* J, std::size_t count) {
    Eigen::Map<const RowJacobian> Jm(J, static_cast<Eigen::Index>(count), 9);
    Eigen::Matrix<double, Eigen::Dynamic, 1> w(count);
    for (std::size_t i = 0; i < count; ++i) w[i] = weight(r[i]);
    JtJ.noalias() += Jm.transpose() * w.asDiagonal() * Jm;
  });
  return JtJ;
}

double rssAt(const FitSamples& s, const Vector9& theta);

/// Limits of a plausible parameter (fit_bounds.cpp): |S − 1| ≤ s, |u| ≤ u_rad, |O| ≤ o_nT.
struct Plausibility {
  double s = 0, u_rad = 0, o_nT = 0;
};
/// What a working magnetometer on a vehicle can have: |S − 1| 0.2, |u| 10°, and offsets up to
/// FitOptions::offset_limit_factor times the largest reference field of the samples.
Plausibility plausibility(const FitSamples& s, const FitOptions& options);
/// The wider box Ceres searches in.
Plausibility searchBox(const Plausibility& absurd);
bool isAbsurd(const Vector9& theta, int k, const Plausibility& p);
/// "|S-1| 0.2, |u| 10 deg, |O| 92721 nT", for the warnings.
std::string describeLimits(const Plausibility& p);
/// The signature of the minimum at infinity that a constant reference allows (|H_cal| =
/// |S⁻¹(H − O)| → |S⁻¹O| as S and O grow together, a constant that fits every sample): the
/// sensitivities leave the band together, all on the same side of 1.
bool sensitivitiesRanAway(const Vector9& theta, const Plausibility& p);
/// Tells the user the fit ran towards that minimum and was kept within the band.
std::string runAwayWarning();

struct Hold {
  Vector9 a;  ///< combination in the original parameters
};

struct Spectrum {
  Eigen::Matrix<double, 9, 1> singular;  ///< descending, absolute (scaled parameters)
  Matrix9 vectors;                       ///< columns, same order
  Matrix9 JtJ;                           ///< unscaled normal matrix of the data
};

Vector9 effectScale();
Spectrum spectrum(const FitSamples& s, const Vector9& theta);
double robustSigma(const FitSamples& s, const Vector9& theta);

struct SolveOutcome {
  ceres::Solver::Summary summary;
  bool cancelled = false;
  bool covariance_ok = false;
  Matrix9 covariance = Matrix9::Zero();  ///< unscaled (JᵀJ)⁻¹
};

/// The last solve, with the combinations the manoeuvre does not determine held at the prior
/// and the parameters that came out implausible held too.
struct HeldSolution {
  Vector9 theta;
  SolveOutcome outcome;
  std::vector<Hold> holds;
  std::set<int> absurd_held;
  Plausibility absurd;    ///< the limits the fit judged plausibility by
  bool ran_away = false;  ///< a solve showed sensitivitiesRanAway
  Eigen::Vector3d start_offset_nT = Eigen::Vector3d::Zero();  ///< of the first solve's start
  int iterations = 0;                                         ///< of every solve
  double initial_cost = 0;                                    ///< of the first solve
  /// The observability analysis; sp_current says whether it is of theta (no solve since).
  Spectrum sp;
  bool sp_current = false;
  double sigma_eff = 0;
};

/// Singular values, combination sigmas and direction coverage of obs at the solution.
/// The coverage is of the field directions once start_offset_nT is removed: a hard-iron
/// offset as large as the field pins the raw directions to a small cap however the sensor
/// turned.
void summariseObservability(const FitSamples& s, const Spectrum& sp, double sigma_eff,
                            const Eigen::Vector3d& start_offset_nT, Observability& obs);

/// One warning per held direction (or one for all when most are held) and per implausible
/// parameter; sets obs.held.
void warnAboutHolds(const std::set<int>& absurd_held, const Plausibility& absurd,
                    Observability& obs, std::vector<std::string>& warnings);

// The covariance treats a held combination as known to one effect-scale unit (2e-3 in S,
// 2e-3 rad in u, 100 nT in O: the prior's width), so its sigma shows how little the manoeuvre
// says about it. In the σ²-scaled normal matrix that prior has weight σ (kept off zero).
inline double priorWeight(double sigma_nT) { return std::max(sigma_nT, 1e-6); }

/// result.sigma and result.correlation from σ² times the unscaled covariance, formed here for
/// the Information method or taken from the Ceres solve; a warning where there is none.
void addCovariance(const FitSamples& s, const FitOptions& options, const HeldSolution& h,
                   double sigma2, FitResult& result);

}  // namespace auvmag::calibration::fit_detail
