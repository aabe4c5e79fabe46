#include "calibration/fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "calibration/fit_internal.hpp"
#include "calibration/sphere_fit.hpp"
#include "common/error.hpp"
#include "common/statistics.hpp"

namespace auvmag::calibration {
using namespace fit_detail;
namespace {

// Samples per residual block without a robust loss: large blocks keep Ceres' per-block
// overhead negligible; the loss needs one block per sample because Ceres applies it to a
// block's squared norm.
constexpr std::size_t kChunk = 1024;

// Holds the combination aᵀ(θ − θ0) at zero: residual w·aᵀ(θ − θ0). The weight is read through
// a pointer so that the covariance can be formed with the prior's width instead of the weight
// that pinned the combination during the solve.
class PriorCost final : public ceres::SizedCostFunction<1, 9> {
 public:
  PriorCost(const Vector9& a, const Vector9& theta0, const double* weight)
      : a_(a), theta0_(theta0), weight_(weight) {}
  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Vector9> theta(parameters[0]);
    residuals[0] = *weight_ * a_.dot(theta - theta0_);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      Eigen::Map<Vector9> jacobian(jacobians[0]);
      jacobian = *weight_ * a_;
    }
    return true;
  }

 private:
  Vector9 a_, theta0_;
  const double* weight_;
};

class CancelCallback final : public ceres::IterationCallback {
 public:
  CancelCallback(const Progress* progress, int max_iterations)
      : progress_(progress), max_iterations_(max_iterations) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    if (progress_ == nullptr) return ceres::SOLVER_CONTINUE;
    if (progress_->isCancelled()) {
      cancelled_ = true;
      return ceres::SOLVER_ABORT;
    }
    try {
      progress_->update(std::min(1.0, double(s.iteration) / max_iterations_), "fitting");
    } catch (const Cancelled&) {
      cancelled_ = true;
      return ceres::SOLVER_ABORT;
    }
    return ceres::SOLVER_CONTINUE;
  }
  bool cancelled() const { return cancelled_; }

 private:
  const Progress* progress_;
  int max_iterations_;
  bool cancelled_ = false;
};

}  // namespace

namespace fit_detail {

double rssAt(const FitSamples& s, const Vector9& theta) {
  double rss = 0;
  visitResiduals(s, theta, false, [&](const double* r, const double*, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) rss += r[i] * r[i];
  });
  return rss;
}

}  // namespace fit_detail

namespace {

SolveOutcome solve(const FitSamples& s, const FitOptions& options, const Plausibility& box,
                   const std::vector<Hold>& holds, double hold_weight, Vector9& theta,
                   const Progress* progress) {
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const std::size_t n = s.size();
  const std::size_t chunk = options.loss == RobustLoss::Huber ? 1 : kChunk;
  for (std::size_t i = 0; i < n; i += chunk) {
    const std::size_t count = std::min(chunk, n - i);
    ceres::LossFunction* loss =
        options.loss == RobustLoss::Huber ? new ceres::HuberLoss(options.huber_nT) : nullptr;
    problem.AddResidualBlock(new Olsen9Cost(&s.h_mes_nT[i], &s.f_ref_nT[i], count), loss,
                             theta.data());
  }
  const Vector9 theta0 = options.prior.vector();
  double weight = hold_weight;
  for (const Hold& h : holds) {
    problem.AddResidualBlock(new PriorCost(h.a, theta0, &weight), nullptr, theta.data());
  }
  const double lower[3] = {1.0 - box.s, -box.u_rad, -box.o_nT};
  const double upper[3] = {1.0 + box.s, box.u_rad, box.o_nT};
  for (int k = 0; k < 9; ++k) {
    problem.SetParameterLowerBound(theta.data(), k, lower[k / 3]);
    problem.SetParameterUpperBound(theta.data(), k, upper[k / 3]);
  }

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  so.max_num_iterations = options.max_iterations;
  // A relative cost change of 1e-10 is far below any noise; zero-residual (synthetic) fits
  // converge quadratically and stop on the parameter tolerance instead.
  so.function_tolerance = 1e-10;
  so.gradient_tolerance = 1e-14;
  so.parameter_tolerance = 1e-12;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  so.initial_trust_region_radius = 1e8;
  CancelCallback callback(progress, options.max_iterations);
  so.callbacks.push_back(&callback);

  SolveOutcome out;
  ceres::Solve(so, &problem, &out.summary);
  out.cancelled = callback.cancelled();
  if (out.cancelled || !out.summary.IsSolutionUsable() || !options.compute_covariance) return out;

  if (options.covariance_method != FitOptions::CovarianceMethod::Ceres) return out;
  const double dof = std::max<double>(1.0, double(s.size()) - 9.0);
  weight = priorWeight(std::sqrt(rssAt(s, theta) / dof));
  ceres::Covariance::Options co;
  // The holds make the problem full rank, so a sparse QR (fast on 30,000 × 9) suffices.
  co.algorithm_type = ceres::SPARSE_QR;
  co.apply_loss_function = true;
  ceres::Covariance covariance(co);
  std::vector<std::pair<const double*, const double*>> blocks = {{theta.data(), theta.data()}};
  if (covariance.Compute(blocks, &problem)) {
    out.covariance_ok =
        covariance.GetCovarianceBlock(theta.data(), theta.data(), out.covariance.data());
  }
  return out;
}

double headingEffect(const std::vector<double>& d, const std::vector<double>& heading_deg) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (heading_deg.size() != d.size()) return nan;
  std::array<double, 36> sum{};
  std::array<int, 36> count{};
  for (std::size_t i = 0; i < d.size(); ++i) {
    const double h = heading_deg[i];
    if (!std::isfinite(h)) continue;
    double w = std::fmod(h, 360.0);
    if (w < 0) w += 360.0;
    const int b = std::min(35, static_cast<int>(w / 10.0));
    sum[b] += d[i];
    ++count[b];
  }
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  int bins = 0;
  for (int b = 0; b < 36; ++b) {
    if (count[b] == 0) continue;
    const double m = sum[b] / count[b];
    lo = std::min(lo, m);
    hi = std::max(hi, m);
    ++bins;
  }
  return bins >= 2 ? hi - lo : nan;
}

// Closed-form start for the iterations (an algebraic ellipsoid fit). The measured vectors lie
// on the ellipsoid |M⁻¹(h − o)| = F, i.e. on the quadric hᵀA h − 2bᵀh + c = 0 (with
// A ∝ M⁻ᵀM⁻¹, b = A o): the quadric is the design matrix's least singular vector, and F sets
// its scale. Returns false where the manoeuvre does not determine the quadric (a second
// small singular value, or not an ellipsoid); the iterations then start from the prior.
bool algebraicStart(const FitSamples& s, const Plausibility& absurd, Vector9& theta) {
  using Vector10 = Eigen::Matrix<double, 10, 1>;
  using Matrix10 = Eigen::Matrix<double, 10, 10>;
  // Centre and scale for conditioning: h' = (h − m)/k.
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  double f2 = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    m += s.h_mes_nT[i];
    f2 += s.f_ref_nT[i] * s.f_ref_nT[i];
  }
  m /= double(s.size());
  f2 /= double(s.size());
  double k = 0;
  for (const auto& h : s.h_mes_nT) k += (h - m).squaredNorm();
  k = std::sqrt(k / s.size());
  if (!(k > 0.0)) return false;
  // DᵀD of the design matrix, accumulated in blocks of rows (a matrix product per block).
  Matrix10 N = Matrix10::Zero();
  Eigen::Matrix<double, Eigen::Dynamic, 10> block(kVisitRows, 10);
  for (std::size_t first = 0; first < s.size(); first += kVisitRows) {
    const std::size_t count = std::min(kVisitRows, s.size() - first);
    for (std::size_t i = 0; i < count; ++i) {
      const Eigen::Vector3d h = (s.h_mes_nT[first + i] - m) / k;
      block.row(i) << h.x() * h.x(), h.y() * h.y(), h.z() * h.z(), 2 * h.x() * h.y(),
          2 * h.x() * h.z(), 2 * h.y() * h.z(), -2 * h.x(), -2 * h.y(), -2 * h.z(), 1.0;
    }
    const auto rows = block.topRows(static_cast<Eigen::Index>(count));
    N.noalias() += rows.transpose() * rows;
  }
  const Eigen::SelfAdjointEigenSolver<Matrix10> eig(N);
  if (eig.info() != Eigen::Success || !(eig.eigenvalues()[1] > 1e-9 * eig.eigenvalues()[9])) {
    return false;
  }
  const Vector10 q = eig.eigenvectors().col(0);
  Eigen::Matrix3d A;
  A << q[0], q[3], q[4], q[3], q[1], q[5], q[4], q[5], q[2];
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (!lu.isInvertible()) return false;
  // (h' − o')ᵀA(h' − o') = κ with o' = A⁻¹b, κ = o'ᵀA o' − c.
  const Eigen::Vector3d o_scaled = lu.solve(q.segment<3>(6));
  const double kappa = o_scaled.dot(A * o_scaled) - q[9];
  if (!(std::abs(kappa) > 0.0)) return false;
  const Eigen::Matrix3d A_nT = A * (f2 / (kappa * k * k));
  const Eigen::LLT<Eigen::Matrix3d> llt(A_nT);
  if (llt.info() != Eigen::Success) return false;
  // A = RᵀR (R upper triangular) = M⁻ᵀM⁻¹: M = R⁻¹ up to a rotation, which |H| ignores.
  const Eigen::Matrix3d R = llt.matrixU();
  const Eigen::Vector3d o = m + k * o_scaled;
  try {
    theta = Olsen9::fromAffine(R.inverse(), o).vector();
  } catch (const Error&) {
    return false;
  }
  for (int j = 0; j < 9; ++j) {
    if (!std::isfinite(theta[j]) || isAbsurd(theta, j, absurd)) return false;
  }
  return true;
}

// Where the ellipsoid is not determined (a rotation that leaves one axis's scale free), the
// offsets of the offset-only fit still start the iterations near a large hard-iron offset.
bool sphereStart(const FitSamples& s, const Plausibility& absurd, Vector9& theta) {
  try {
    theta.tail<3>() = fitOffsetOnly(s.h_mes_nT, s.f_ref_nT).offset_nT;
  } catch (const Error&) {
    return false;
  }
  for (int j = 6; j < 9; ++j) {
    if (!std::isfinite(theta[j]) || isAbsurd(theta, j, absurd)) return false;
  }
  return true;
}

// Refuses options and a prior that no fit can honour, before any work.
void validateInputs(const FitSamples& samples, const FitOptions& options) {
  if (options.loss == RobustLoss::Huber && !(options.huber_nT > 0.0)) {
    throw Error("the Huber scale must be a positive number of nT");
  }
  if (!(options.observability_limit > 0.0) || !(options.sigma_floor_nT > 0.0)) {
    throw Error("the observability limit and the sigma floor must be positive");
  }
  if (samples.f_ref_nT.size() != samples.h_mes_nT.size()) {
    throw Error("calibration samples: the reference and the vector have different lengths");
  }
  if (!(options.offset_limit_factor > 0.0)) {
    throw Error("the offset limit factor must be a positive number");
  }
  if (!(options.poor_noise_factor > 0.0)) {
    throw Error("the poor-noise factor of the quality verdict must be a positive number");
  }
}

// The finite samples (the NaN of gaps are counted, never silently lost): `samples` itself,
// or a copy in `filtered` only when something must go.
const FitSamples& finiteSamples(const FitSamples& samples, FitSamples& filtered) {
  bool all_finite = true;
  for (std::size_t i = 0; i < samples.size() && all_finite; ++i) {
    all_finite = samples.h_mes_nT[i].allFinite() && std::isfinite(samples.f_ref_nT[i]);
  }
  if (all_finite) return samples;
  filtered.skipped_nan = samples.skipped_nan;
  const bool with_heading = samples.heading_deg.size() == samples.size();
  filtered.h_mes_nT.reserve(samples.size());
  filtered.f_ref_nT.reserve(samples.size());
  if (with_heading) filtered.heading_deg.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (!samples.h_mes_nT[i].allFinite() || !std::isfinite(samples.f_ref_nT[i])) {
      ++filtered.skipped_nan;
      continue;
    }
    filtered.h_mes_nT.push_back(samples.h_mes_nT[i]);
    filtered.f_ref_nT.push_back(samples.f_ref_nT[i]);
    if (with_heading) filtered.heading_deg.push_back(samples.heading_deg[i]);
  }
  return filtered;
}

// The plausibility limits follow the reference field, so the prior is judged once the
// samples are known good.
void validateUsableSamples(const FitSamples& s, const FitOptions& options) {
  for (double f : s.f_ref_nT) {
    if (!(f > 0.0)) {
      throw Error("a reference total field is not positive (" + std::to_string(f) + " nT)");
    }
  }
  if (s.size() < std::max<std::size_t>(options.min_samples, 10)) {
    throw Error("only " + std::to_string(s.size()) + " usable samples in the manoeuvre (" +
                std::to_string(s.skipped_nan) + " with NaN skipped): at least " +
                std::to_string(options.min_samples) + " are needed");
  }
  const Vector9 theta0 = options.prior.vector();
  const Plausibility absurd = plausibility(s, options);
  for (int k = 0; k < 9; ++k) {
    if (!std::isfinite(theta0[k]) || isAbsurd(theta0, k, absurd)) {
      throw Error(std::string("the prior value of ") + Olsen9::kNames[k] + " is not plausible");
    }
  }
}

// Solves, then holds at the prior every combination whose sigma the observability rule finds
// too large and solves again from the prior, up to four rounds; obs.held_directions are the
// held ones of the last analysis.
HeldSolution solveWithHolds(const FitSamples& s, const FitOptions& options,
                            const Progress* progress, Observability& obs) {
  const Vector9 theta0 = options.prior.vector();
  HeldSolution h;
  h.absurd = plausibility(s, options);
  const Plausibility box = searchBox(h.absurd);
  h.theta = theta0;
  if (!algebraicStart(s, h.absurd, h.theta)) {
    h.theta = theta0;
    if (!sphereStart(s, h.absurd, h.theta)) h.theta = theta0;
  }
  h.start_offset_nT = h.theta.tail<3>();
  h.outcome = solve(s, options, box, h.holds, 0.0, h.theta, progress);
  h.iterations = static_cast<int>(h.outcome.summary.iterations.size());
  h.initial_cost = h.outcome.summary.initial_cost;
  h.sigma_eff = options.sigma_floor_nT;
  for (int round = 0; round < 4 && !h.outcome.cancelled && h.outcome.summary.IsSolutionUsable();
       ++round) {
    h.sp = spectrum(s, h.theta);
    const double smax = h.sp.singular[0];
    h.sigma_eff = std::max(options.sigma_floor_nT, robustSigma(s, h.theta));
    h.sp_current = true;
    h.ran_away = h.ran_away || sensitivitiesRanAway(h.theta, h.absurd);
    std::vector<Hold> next;
    obs.held_directions.clear();
    for (int k = 0; k < 9; ++k) {
      if (!(h.sp.singular[k] * options.observability_limit > h.sigma_eff)) {
        obs.held_directions.push_back(h.sp.vectors.col(k));
        next.push_back({h.sp.vectors.col(k).cwiseQuotient(effectScale())});
      }
    }
    // A parameter off in an undetermined direction is cured by holding that direction: judge
    // plausibility only once the undetermined combinations are held.
    bool new_absurd = false;
    if (round > 0 || next.empty()) {
      for (int k = 0; k < 9; ++k) {
        if (isAbsurd(h.theta, k, h.absurd) && h.absurd_held.insert(k).second) new_absurd = true;
      }
    }
    for (int k : h.absurd_held) {
      Vector9 e = Vector9::Zero();
      e[k] = 1.0 / Observability::kEffectScale[k];
      next.push_back({e});
    }
    if (next.empty() || (round > 0 && !new_absurd)) break;
    // Strong enough to pin the held combinations, while the determined ones are untouched:
    // each hold is orthogonal (in the scaled parameters) to them.
    h.holds = next;
    h.theta = theta0;
    h.outcome = solve(s, options, box, h.holds, smax, h.theta, progress);
    h.sp_current = false;
    h.iterations += static_cast<int>(h.outcome.summary.iterations.size());
  }
  return h;
}

void setTermination(const ceres::Solver::Summary& summary, FitResult& result) {
  result.final_cost = summary.final_cost;
  result.message = summary.message;
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
      result.termination = FitTermination::Convergence;
      break;
    case ceres::NO_CONVERGENCE:
      result.termination = FitTermination::NoConvergence;
      break;
    case ceres::USER_FAILURE:
    case ceres::USER_SUCCESS:
    case ceres::FAILURE:
      result.termination = FitTermination::Failure;
      break;
  }
  if (!summary.IsSolutionUsable()) result.termination = FitTermination::Failure;
}

}  // namespace

void FitSamples::append(const FitSamples& other) {
  const bool with_heading =
      heading_deg.size() == size() && other.heading_deg.size() == other.size();
  const bool with_time = time_s.size() == size() && other.time_s.size() == other.size();
  h_mes_nT.insert(h_mes_nT.end(), other.h_mes_nT.begin(), other.h_mes_nT.end());
  f_ref_nT.insert(f_ref_nT.end(), other.f_ref_nT.begin(), other.f_ref_nT.end());
  if (with_heading) {
    heading_deg.insert(heading_deg.end(), other.heading_deg.begin(), other.heading_deg.end());
  } else {
    heading_deg.clear();
  }
  if (with_time) {
    time_s.insert(time_s.end(), other.time_s.begin(), other.time_s.end());
  } else {
    time_s.clear();
  }
  skipped_nan += other.skipped_nan;
}

std::string toString(FitTermination t) {
  switch (t) {
    case FitTermination::Convergence:
      return "CONVERGENCE";
    case FitTermination::NoConvergence:
      return "NO_CONVERGENCE";
    case FitTermination::Failure:
      return "FAILURE";
    case FitTermination::Cancelled:
      return "CANCELLED";
  }
  return "FAILURE";
}

bool FitResult::isSolutionUsable() const {
  return termination == FitTermination::Convergence || termination == FitTermination::NoConvergence;
}

// Plain words for the user: the solver's status names stay in params.json's "termination".
std::string FitResult::briefReport() const {
  std::ostringstream s;
  s << "Olsen9 fit on " << samples << " samples";
  if (skipped_nan > 0) s << " (" << skipped_nan << " NaN skipped)";
  const std::string after =
      " after " + std::to_string(iterations) + (iterations == 1 ? " iteration" : " iterations");
  switch (termination) {
    case FitTermination::Convergence:
      s << ": converged" << after;
      break;
    case FitTermination::NoConvergence:
      s << ": stopped" << after << " without converging";
      break;
    case FitTermination::Failure:
      s << ": failed" << after;
      break;
    case FitTermination::Cancelled:
      s << ": cancelled" << after;
      break;
  }
  s << "; residual RMS " << residual_std_nT << " nT (sqrt(RSS / (n - 9)))";
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

ResidualStats residualStats(const FitSamples& samples, const Olsen9& params) {
  ResidualStats st;
  st.samples = samples.size();
  std::vector<double> raw(samples.size());
  std::vector<double> cal = params.calibratedTotals(samples.h_mes_nT);
  for (std::size_t i = 0; i < samples.size(); ++i) {
    raw[i] = samples.h_mes_nT[i].norm() - samples.f_ref_nT[i];
    cal[i] -= samples.f_ref_nT[i];
  }
  st.std_raw_nT = sampleStd(raw);
  st.std_cal_nT = sampleStd(cal);
  st.p2p_raw_nT = peakToPeak(raw);
  st.p2p_cal_nT = peakToPeak(cal);
  st.heading_effect_raw_nT = headingEffect(raw, samples.heading_deg);
  st.heading_effect_cal_nT = headingEffect(cal, samples.heading_deg);
  st.heading_effect_removed_pct =
      100.0 * (1.0 - st.heading_effect_cal_nT / st.heading_effect_raw_nT);
  return st;
}

FitResult fitOlsen9(const FitSamples& samples, const FitOptions& options,
                    const Progress* progress) {
  validateInputs(samples, options);
  FitSamples filtered;
  const FitSamples& s = finiteSamples(samples, filtered);
  validateUsableSamples(s, options);

  FitResult result;
  result.samples = s.size();
  result.skipped_nan = s.skipped_nan;
  if (s.skipped_nan > 0) {
    result.warnings.push_back(std::to_string(s.skipped_nan) +
                              " samples with NaN (gaps in a channel) were skipped");
  }

  HeldSolution h = solveWithHolds(s, options, progress, result.observability);
  if (h.outcome.cancelled) throw Cancelled();
  result.iterations = h.iterations;
  result.initial_cost = h.initial_cost;
  setTermination(h.outcome.summary, result);
  result.params = Olsen9::fromVector(h.theta);

  // Residual variance of the data (the holds are constraints, not data).
  const double dof = std::max<double>(1.0, double(s.size()) - 9.0);
  const double sigma2 = rssAt(s, h.theta) / dof;
  result.residual_std_nT = std::sqrt(sigma2);
  // Observability at the solution, from the data alone.
  if (result.isSolutionUsable() && !h.sp_current) {
    h.sp = spectrum(s, h.theta);
    h.sigma_eff = std::max(options.sigma_floor_nT, robustSigma(s, h.theta));
    h.sp_current = true;
  }
  addCovariance(s, options, h, sigma2, result);
  summariseObservability(s, h.sp, h.sigma_eff, h.start_offset_nT, result.observability);
  warnAboutHolds(h.absurd_held, h.absurd, result.observability, result.warnings);
  if (h.ran_away) result.warnings.push_back(runAwayWarning());
  for (int k = 0; k < 9; ++k) {
    if (isAbsurd(h.theta, k, h.absurd)) {
      result.termination = FitTermination::Failure;
      result.message = std::string("implausible ") + Olsen9::kNames[k] + " even when held";
    }
  }
  if (!result.isSolutionUsable()) {
    result.warnings.push_back("the fit failed: " + result.message);
  }
  result.quality = judgeFit(s, result, options);
  return result;
}

}  // namespace auvmag::calibration
