// The parameters' sigma and correlations at the solution of fitOlsen9.

#include <Eigen/Cholesky>
#include <cmath>

#include "calibration/fit_internal.hpp"

namespace auvmag::calibration::fit_detail {
namespace {

// (Σ wᵢ JᵢᵀJᵢ + Σ holds w² a aᵀ)⁻¹ at theta, wᵢ = ρ'(rᵢ²): for Huber 1 inside the scale and
// scale/|rᵢ| beyond it (Ceres' loss correction reduces to this where ρ'' = 0, and Huber's
// ρ'' is zero or negligible in the linear region). False if the matrix is not positive
// definite.
bool informationCovariance(const FitSamples& s, const FitOptions& options, const Matrix9& JtJ,
                           const std::vector<Hold>& holds, double prior_weight,
                           const Vector9& theta, Matrix9& covariance) {
  Matrix9 info = JtJ;
  if (options.loss == RobustLoss::Huber) {
    const double c = options.huber_nT;
    info = normalMatrix(s, theta, [c](double r) {
      const double a = std::abs(r);
      return a > c ? c / a : 1.0;
    });
  }
  for (const Hold& h : holds) info += prior_weight * prior_weight * h.a * h.a.transpose();
  const Eigen::LDLT<Matrix9> ldlt(info);
  if (ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0.0)) return false;
  covariance = ldlt.solve(Matrix9::Identity());
  return covariance.allFinite();
}

}  // namespace

void addCovariance(const FitSamples& s, const FitOptions& options, const HeldSolution& h,
                   double sigma2, FitResult& result) {
  bool covariance_ok = h.outcome.covariance_ok;
  Matrix9 covariance = h.outcome.covariance;
  if (options.compute_covariance && h.sp_current &&
      options.covariance_method == FitOptions::CovarianceMethod::Information) {
    covariance_ok = informationCovariance(s, options, h.sp.JtJ, h.holds,
                                          priorWeight(std::sqrt(sigma2)), h.theta, covariance);
  }
  if (covariance_ok) {
    const Matrix9 C = sigma2 * covariance;
    Vector9 sd;
    for (int k = 0; k < 9; ++k) sd[k] = std::sqrt(std::max(0.0, C(k, k)));
    result.sigma = Olsen9::fromVector(sd);
    for (int a = 0; a < 9; ++a) {
      for (int b = 0; b < 9; ++b) {
        const double d = sd[a] * sd[b];
        result.correlation(a, b) = d > 0.0 ? C(a, b) / d : (a == b ? 1.0 : 0.0);
      }
    }
    result.has_covariance = true;
  } else if (options.compute_covariance && result.isSolutionUsable()) {
    result.warnings.push_back("the covariance could not be computed: sigma is not available");
  }
}

}  // namespace auvmag::calibration::fit_detail
