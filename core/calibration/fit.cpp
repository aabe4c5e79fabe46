#include "calibration/fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <sstream>

#include "calibration/olsen9_cost.hpp"
#include "common/error.hpp"
#include "common/statistics.hpp"
#include "common/units.hpp"

namespace auvmag::calibration {
namespace {

using Vector9 = Eigen::Matrix<double, 9, 1>;
using Matrix9 = Eigen::Matrix<double, 9, 9>;

// Samples per residual block without a robust loss: large blocks keep Ceres' per-block
// overhead negligible; the loss needs one block per sample because Ceres applies it to a
// block's squared norm.
constexpr std::size_t kChunk = 1024;

// Limits beyond which a parameter is absurd for a working magnetometer on a vehicle (the
// fit warns and holds it at the prior), and the wider box Ceres may search in (which also
// keeps the model defined: sin²u2 + sin²u3 < 1).
constexpr double kAbsurdS = 0.2, kAbsurdU_rad = degToRad(10.0), kAbsurdO_nT = 20000.0;
constexpr double kBoundS = 0.3, kBoundU_rad = degToRad(15.0), kBoundO_nT = 30000.0;

// A component of a held direction at least this large relative to its largest (the direction
// is a unit vector in the effect-scaled parameters) names its parameter in the warning.
constexpr double kDominantComponent = 0.5;

const char* describe(int k) {
  static const char* const names[9] = {
      "x sensitivity",          "y sensitivity",          "vertical (z) sensitivity",
      "x-y non-orthogonality",  "x-z non-orthogonality",  "y-z non-orthogonality",
      "x offset",               "y offset",               "vertical (z) offset"};
  return names[k];
}

std::string joinNames(const std::vector<int>& ks) {
  std::string s;
  for (std::size_t i = 0; i < ks.size(); ++i) {
    if (i > 0) s += (i + 1 == ks.size()) ? " and " : ", ";
    s += Olsen9::kNames[ks[i]];
  }
  return s;
}

std::string describeSet(const std::vector<int>& ks) {
  if (ks.size() == 2 && ks[0] < 3 && ks[1] == ks[0] + 6) {
    static const char* const axis[3] = {"x", "y", "vertical"};
    return std::string(axis[ks[0]]) + " sensitivity and offset";
  }
  std::string s;
  for (std::size_t i = 0; i < ks.size(); ++i) {
    if (i > 0) s += ", ";
    s += describe(ks[i]);
  }
  return s;
}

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

// The covariance treats a held combination as known to one effect-scale unit (2e-3 in S,
// 2e-3 rad in u, 100 nT in O: the prior's width), so its sigma shows how little the manoeuvre
// says about it. In the σ²-scaled normal matrix that prior has weight σ (kept off zero).
double priorWeight(double sigma_nT) { return std::max(sigma_nT, 1e-6); }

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

double rssAt(const FitSamples& s, const Vector9& theta) {
  double rss = 0;
  visitResiduals(s, theta, false, [&](const double* r, const double*, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) rss += r[i] * r[i];
  });
  return rss;
}

struct Hold {
  Vector9 a;  ///< combination in the original parameters
};

struct SolveOutcome {
  ceres::Solver::Summary summary;
  bool cancelled = false;
  bool covariance_ok = false;
  Matrix9 covariance = Matrix9::Zero();  ///< unscaled (JᵀJ)⁻¹
};

// (Σ wᵢ JᵢᵀJᵢ + Σ holds w² a aᵀ)⁻¹ at theta, wᵢ = ρ'(rᵢ²): for Huber 1 inside the scale and
// scale/|rᵢ| beyond it (Ceres' loss correction reduces to this where ρ'' = 0, and Huber's
// ρ'' is zero or negligible in the linear region). False if the matrix is not positive
// definite.
bool informationCovariance(const FitSamples& s, const FitOptions& options, const Matrix9& JtJ,
                           const std::vector<Hold>& holds, double prior_weight,
                           const Vector9& theta, Matrix9& covariance) {
  Matrix9 info = JtJ;
  if (options.loss == RobustLoss::Huber) {
    const double c = options.huber_scale_nT;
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

SolveOutcome solve(const FitSamples& s, const FitOptions& options, const std::vector<Hold>& holds,
                   double hold_weight, Vector9& theta, const Progress* progress) {
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  problem_options.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(problem_options);
  const std::size_t n = s.size();
  const std::size_t chunk = options.loss == RobustLoss::Huber ? 1 : kChunk;
  for (std::size_t i = 0; i < n; i += chunk) {
    const std::size_t count = std::min(chunk, n - i);
    ceres::LossFunction* loss = options.loss == RobustLoss::Huber
                                    ? new ceres::HuberLoss(options.huber_scale_nT)
                                    : nullptr;
    problem.AddResidualBlock(new Olsen9Cost(&s.h_mes_nT[i], &s.f_ref_nT[i], count), loss,
                             theta.data());
  }
  const Vector9 theta0 = options.prior.vector();
  double weight = hold_weight;
  for (const Hold& h : holds) {
    problem.AddResidualBlock(new PriorCost(h.a, theta0, &weight), nullptr, theta.data());
  }
  const double lower[3] = {1.0 - kBoundS, -kBoundU_rad, -kBoundO_nT};
  const double upper[3] = {1.0 + kBoundS, kBoundU_rad, kBoundO_nT};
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

struct Spectrum {
  Eigen::Matrix<double, 9, 1> singular;  ///< descending, absolute (scaled parameters)
  Matrix9 vectors;                       ///< columns, same order
  Matrix9 JtJ;                           ///< unscaled normal matrix of the data
};

Vector9 effectScale() {
  Vector9 d;
  for (int k = 0; k < 9; ++k) d[k] = Observability::kEffectScale[k];
  return d;
}

Spectrum spectrum(const FitSamples& s, const Vector9& theta) {
  Spectrum sp;
  sp.JtJ = normalMatrix(s, theta, [](double) { return 1.0; });
  const Matrix9 D = effectScale().asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Matrix9> eig(D * sp.JtJ * D);
  // Eigen sorts ascending; singular values are the square roots, listed descending.
  for (int k = 0; k < 9; ++k) {
    sp.singular[k] = std::sqrt(std::max(0.0, eig.eigenvalues()[8 - k]));
    sp.vectors.col(k) = eig.eigenvectors().col(8 - k);
  }
  return sp;
}

// 1.4826 × median absolute deviation of the residuals: the noise level seen by the
// observability rule, unmoved by spikes (which a robust loss is there to ignore). Taken on
// at most ~4096 evenly spread samples: ample for a scale estimate.
double robustSigma(const FitSamples& s, const Vector9& theta) {
  const std::size_t stride = std::max<std::size_t>(1, s.size() / 4096);
  std::vector<double> r;
  r.reserve(s.size() / stride + 1);
  std::size_t index = 0;
  visitResiduals(s, theta, false, [&](const double* chunk, const double*, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i, ++index) {
      if (index % stride == 0) r.push_back(chunk[i]);
    }
  });
  const double centre = upperMedian(r);
  for (double& v : r) v = std::abs(v - centre);
  return 1.4826 * upperMedian(std::move(r));
}


bool isAbsurd(const Vector9& theta, int k) {
  const double v = theta[k];
  if (k < 3) return std::abs(v - 1.0) > kAbsurdS;
  if (k < 6) return std::abs(v) > kAbsurdU_rad;
  return std::abs(v) > kAbsurdO_nT;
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
bool algebraicStart(const FitSamples& s, Vector9& theta) {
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
    if (!std::isfinite(theta[j]) || isAbsurd(theta, j)) return false;
  }
  return true;
}

}  // namespace

namespace {
// atan2 to about 1e-5 rad (a minimax polynomial on [0, 1] plus octant symmetry): enough to
// put a direction in a 15° sector, at a fraction of the cost of std::atan2.
double binningAtan2(double y, double x) {
  const double ax = std::abs(x), ay = std::abs(y);
  const double hi = std::max(ax, ay);
  if (!(hi > 0.0)) return 0.0;
  const double a = std::min(ax, ay) / hi, q = a * a;
  double r = ((-0.0464964749 * q + 0.15931422) * q - 0.327622764) * q * a + a;
  if (ay > ax) r = 0.5 * kPi - r;
  if (x < 0) r = kPi - r;
  return y < 0 ? -r : r;
}
}  // namespace

void FitSamples::append(const FitSamples& other) {
  const bool with_heading = heading_deg.size() == size() && other.heading_deg.size() == other.size();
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
    case FitTermination::Convergence: return "CONVERGENCE";
    case FitTermination::NoConvergence: return "NO_CONVERGENCE";
    case FitTermination::Failure: return "FAILURE";
    case FitTermination::Cancelled: return "CANCELLED";
  }
  return "FAILURE";
}

bool FitResult::isSolutionUsable() const {
  return termination == FitTermination::Convergence ||
         termination == FitTermination::NoConvergence;
}

std::string FitResult::briefReport() const {
  std::ostringstream s;
  s << "Olsen9 fit: " << samples << " samples";
  if (skipped_nan > 0) s << " (" << skipped_nan << " NaN skipped)";
  s << ", " << iterations << " iterations, residual std " << residual_std_nT << " nT, "
    << toString(termination);
  if (!message.empty()) s << " (" << message << ")";
  return s.str();
}

void directionCoverage(const std::vector<Eigen::Vector3d>& h_nT, double& coverage,
                       double& max_angle_from_mean_deg) {
  constexpr int bands = Observability::kSphereBands, sectors = Observability::kSphereSectors;
  std::vector<char> hit(bands * sectors, 0);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& h : h_nT) {
    const double norm = h.norm();
    if (!(norm > 0.0)) continue;
    const Eigen::Vector3d u = h / norm;
    mean += u;
    // Bands of equal height in z have equal area (Archimedes).
    const int band = std::clamp(static_cast<int>((u.z() + 1.0) * 0.5 * bands), 0, bands - 1);
    const double az = binningAtan2(u.y(), u.x()) + kPi;
    const int sector = std::clamp(static_cast<int>(az / (2 * kPi) * sectors), 0, sectors - 1);
    hit[band * sectors + sector] = 1;
  }
  coverage = double(std::count(hit.begin(), hit.end(), 1)) / hit.size();
  max_angle_from_mean_deg = 0;
  if (!(mean.norm() > 0.0)) {
    max_angle_from_mean_deg = 180.0;
    return;
  }
  mean.normalize();
  double min_dot = 1.0;
  for (const auto& h : h_nT) {
    const double norm = h.norm();
    if (norm > 0.0) min_dot = std::min(min_dot, mean.dot(h / norm));
  }
  max_angle_from_mean_deg = radToDeg(std::acos(std::clamp(min_dot, -1.0, 1.0)));
}

ResidualStats residualStats(const FitSamples& samples, const Olsen9& params) {
  ResidualStats st;
  st.samples = samples.size();
  std::vector<double> raw(samples.size()), cal(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    raw[i] = samples.h_mes_nT[i].norm() - samples.f_ref_nT[i];
    cal[i] = params.calibratedTotal(samples.h_mes_nT[i]) - samples.f_ref_nT[i];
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
  if (options.loss == RobustLoss::Huber && !(options.huber_scale_nT > 0.0)) {
    throw Error("the Huber scale must be a positive number of nT");
  }
  if (!(options.observability_limit > 0.0) || !(options.sigma_floor_nT > 0.0)) {
    throw Error("the observability limit and the sigma floor must be positive");
  }
  if (samples.f_ref_nT.size() != samples.h_mes_nT.size()) {
    throw Error("calibration samples: the reference and the vector have different lengths");
  }
  const Vector9 theta0 = options.prior.vector();
  for (int k = 0; k < 9; ++k) {
    if (!std::isfinite(theta0[k]) || isAbsurd(theta0, k)) {
      throw Error(std::string("the prior value of ") + Olsen9::kNames[k] + " is not plausible");
    }
  }

  // Keep only finite samples (the NaN of gaps are counted, never silently lost); copy only
  // when something must go.
  bool all_finite = true;
  for (std::size_t i = 0; i < samples.size() && all_finite; ++i) {
    all_finite = samples.h_mes_nT[i].allFinite() && std::isfinite(samples.f_ref_nT[i]);
  }
  FitSamples filtered;
  if (!all_finite) {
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
  }
  const FitSamples& s = all_finite ? samples : filtered;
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

  FitResult result;
  result.samples = s.size();
  result.skipped_nan = s.skipped_nan;
  if (s.skipped_nan > 0) {
    result.warnings.push_back(std::to_string(s.skipped_nan) +
                              " samples with NaN (gaps in a channel) were skipped");
  }
  const auto t_start = std::chrono::steady_clock::now();

  Vector9 theta = theta0;
  if (!algebraicStart(s, theta)) theta = theta0;
  std::vector<Hold> holds;
  SolveOutcome outcome = solve(s, options, holds, 0.0, theta, progress);
  int iterations = static_cast<int>(outcome.summary.iterations.size());
  double initial_cost = outcome.summary.initial_cost;
  Spectrum sp;
  // sp and sigma_eff describe the current theta until the next solve.
  bool sp_current = false;
  double sigma_eff = options.sigma_floor_nT;
  double hold_weight = 0;

  std::set<int> absurd_held;
  for (int round = 0; round < 4 && !outcome.cancelled && outcome.summary.IsSolutionUsable();
       ++round) {
    sp = spectrum(s, theta);
    const double smax = sp.singular[0];
    sigma_eff = std::max(options.sigma_floor_nT, robustSigma(s, theta));
    sp_current = true;
    std::vector<Hold> next;
    result.observability.held_directions.clear();
    for (int k = 0; k < 9; ++k) {
      if (!(sp.singular[k] * options.observability_limit > sigma_eff)) {
        result.observability.held_directions.push_back(sp.vectors.col(k));
        next.push_back({sp.vectors.col(k).cwiseQuotient(effectScale())});
      }
    }
    // A parameter off in an undetermined direction is cured by holding that direction: judge
    // plausibility only once the undetermined combinations are held.
    bool new_absurd = false;
    if (round > 0 || next.empty()) {
      for (int k = 0; k < 9; ++k) {
        if (isAbsurd(theta, k) && absurd_held.insert(k).second) new_absurd = true;
      }
    }
    for (int k : absurd_held) {
      Vector9 e = Vector9::Zero();
      e[k] = 1.0 / Observability::kEffectScale[k];
      next.push_back({e});
    }
    if (next.empty() || (round > 0 && !new_absurd)) break;
    // Strong enough to pin the held combinations, while the determined ones are untouched:
    // each hold is orthogonal (in the scaled parameters) to them.
    holds = next;
    theta = theta0;
    hold_weight = smax;
    outcome = solve(s, options, holds, hold_weight, theta, progress);
    sp_current = false;
    iterations += static_cast<int>(outcome.summary.iterations.size());
  }
  if (outcome.cancelled) throw Cancelled();

  const auto& summary = outcome.summary;
  result.iterations = iterations;
  result.initial_cost = initial_cost;
  result.final_cost = summary.final_cost;
  result.message = summary.message;
  switch (summary.termination_type) {
    case ceres::CONVERGENCE: result.termination = FitTermination::Convergence; break;
    case ceres::NO_CONVERGENCE: result.termination = FitTermination::NoConvergence; break;
    case ceres::USER_FAILURE:
    case ceres::USER_SUCCESS:
    case ceres::FAILURE: result.termination = FitTermination::Failure; break;
  }
  if (!summary.IsSolutionUsable()) result.termination = FitTermination::Failure;
  result.params = Olsen9::fromVector(theta);

  // Residual variance of the data (the holds are constraints, not data).
  const double dof = std::max<double>(1.0, double(s.size()) - 9.0);
  const double sigma2 = rssAt(s, theta) / dof;
  result.residual_std_nT = std::sqrt(sigma2);
  // Observability at the solution, from the data alone.
  if (result.isSolutionUsable() && !sp_current) {
    sp = spectrum(s, theta);
    sigma_eff = std::max(options.sigma_floor_nT, robustSigma(s, theta));
    sp_current = true;
  }
  if (options.compute_covariance && sp_current &&
      options.covariance_method == FitOptions::CovarianceMethod::Information) {
    outcome.covariance_ok = informationCovariance(s, options, sp.JtJ, holds,
                                                  priorWeight(std::sqrt(sigma2)), theta,
                                                  outcome.covariance);
  }
  if (outcome.covariance_ok) {
    const Matrix9 C = sigma2 * outcome.covariance;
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

  Observability& obs = result.observability;
  obs.relative_singular_values.clear();
  obs.combination_sigma.clear();
  for (int k = 0; k < 9; ++k) {
    obs.relative_singular_values.push_back(sp.singular[0] > 0 ? sp.singular[k] / sp.singular[0]
                                                              : 0.0);
    obs.combination_sigma.push_back(sp.singular[k] > 0
                                        ? sigma_eff / sp.singular[k]
                                        : std::numeric_limits<double>::infinity());
  }
  directionCoverage(s.h_mes_nT, obs.sphere_coverage, obs.max_angle_from_mean_deg);

  std::ostringstream cover;
  cover.precision(0);
  cover << std::fixed << "(field directions cover " << 100.0 * obs.sphere_coverage
        << "% of the sphere, within " << obs.max_angle_from_mean_deg << " deg of their mean)";
  std::set<int> all_held;
  std::vector<std::vector<int>> per_direction;
  for (const auto& v : obs.held_directions) {
    const double vmax = v.cwiseAbs().maxCoeff();
    std::vector<int> ks;
    for (int k = 0; k < 9; ++k) {
      if (std::abs(v[k]) >= kDominantComponent * vmax) {
        ks.push_back(k);
        all_held.insert(k);
      }
    }
    per_direction.push_back(ks);
  }
  if (obs.held_directions.size() > 4) {
    const std::vector<int> ks(all_held.begin(), all_held.end());
    result.warnings.push_back(
        "this manoeuvre determines only " + std::to_string(9 - obs.held_directions.size()) +
        " of the 9 parameter combinations " + cover.str() + ": " + joinNames(ks) +
        " are not determined by it: held at their prior (only the combinations the data see "
        "are fitted)");
  } else {
    for (const auto& ks : per_direction) {
      result.warnings.push_back(joinNames(ks) + " (" + describeSet(ks) +
                                ") " + (ks.size() == 1 ? "is" : "are") +
                                " not determined by this manoeuvre: held at " +
                                (ks.size() == 1 ? "its" : "their") + " prior " + cover.str());
    }
  }
  for (int k : absurd_held) {
    result.warnings.push_back(std::string(Olsen9::kNames[k]) + " (" + describe(k) +
                              ") came out implausible (beyond |S-1| 0.2, |u| 10 deg, |O| "
                              "20000 nT): held at its prior");
  }
  for (int k = 0; k < 9; ++k) {
    obs.held[k] = all_held.count(k) > 0 || absurd_held.count(k) > 0;
    if (isAbsurd(theta, k)) {
      result.termination = FitTermination::Failure;
      result.message = std::string("implausible ") + Olsen9::kNames[k] + " even when held";
    }
  }
  if (!result.isSolutionUsable()) {
    result.warnings.push_back("the fit failed: " + result.message);
  }
  result.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return result;
}

}  // namespace auvmag::calibration
