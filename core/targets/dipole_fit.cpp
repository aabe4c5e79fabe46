// fitDipole: a variable-projection scan for the start (the moment and the background are
// linear in the data once the position is fixed), then Ceres on all nine unknowns, then the
// covariance (JᵀJ)⁻¹ s² at the solution.

#include "targets/dipole_fit.hpp"

#include <ceres/autodiff_cost_function.h>
#include <ceres/numeric_diff_cost_function.h>
#include <ceres/problem.h>
#include <ceres/solver.h>

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "processing/butterworth.hpp"
#include "targets/dipole_field.hpp"
#include "targets/dipole_fit_internal.hpp"

namespace auvmag::targets {

namespace {

constexpr std::size_t kMinSamples = 10;
/// The source is kept at least this far below the deepest sensor: the field is singular at
/// the sensor, and a source closer than this would be seen as a spike, not a dipole.
constexpr double kMinBelow_m = 0.3;
/// The start scan: depths below the deepest sensor (geometric from kMinBelow_m to the
/// maximum) times horizontal offsets about the pick. Ceres converges from within about half a
/// step, so a pick 3 m off its source still finds it.
constexpr int kScanDepths = 6;
constexpr std::array<double, 3> kScanOffsets_m = {-3.0, 0.0, 3.0};
/// A strong dipole has basins beside the true one (a shallower source between two lines):
/// Ceres runs from the best starts of this many depths, and the lowest cost wins.
constexpr std::size_t kRefinedStarts = 3;
/// Each start gets this many iterations, which tell the basins apart; the best then runs on.
constexpr int kTrialIterations = 8;
constexpr int kMaxIterations = 100;
/// σ² is inflated for the residuals' correlation by at most this: beyond, the residual is
/// signal the model misses rather than noise, and no σ is honest anyway.
constexpr double kMaxInflation = 100;

/// The samples about the start position (east, north relative to it), so that UTM's 10⁶ m do
/// not eat the Jacobian's digits. The model is evaluated on every sample here (the fit radius'
/// and, with a low-pass, the filter's run-in) and compared on the fitted ones; without a
/// low-pass only the fitted samples are kept, fitted[k] = k.
struct LocalSamples {
  Eigen::VectorXd east_m, north_m, depth_m;  ///< of the modelled samples
  Eigen::VectorXd anomaly_nT;                ///< of the fitted samples
  std::vector<Eigen::Index> fitted;          ///< each fitted sample's modelled index
  Eigen::Vector3d field_unit_ned;
  /// The low-pass the model goes through (empty: none) and the runs it filters one by one.
  std::vector<processing::Biquad> sections;
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  Eigen::Index size() const { return anomaly_nT.size(); }
  Eigen::Index modelled() const { return east_m.size(); }
};

/// The nine unknowns in the covariance's order, in three Ceres blocks: position (east, north,
/// depth; local), moment (n, e, d) and background (level, gradient east, north).
struct Parameters {
  std::array<double, 3> position{}, moment{}, background{};
};

struct Start {
  Parameters p;
  double rss = std::numeric_limits<double>::infinity();
};

/// Model − anomaly per sample, templated for Ceres' automatic and numeric derivatives.
struct DipoleResiduals {
  const LocalSamples* s;
  template <typename T>
  bool operator()(const T* position, const T* moment, const T* background, T* residual) const {
    const Eigen::Matrix<T, 3, 1> m(moment[0], moment[1], moment[2]);
    for (Eigen::Index i = 0; i < s->size(); ++i) {
      const Eigen::Matrix<T, 3, 1> r(T(s->north_m[i]) - position[1], T(s->east_m[i]) - position[0],
                                     T(s->depth_m[i]) - position[2]);
      residual[i] = m.dot(detail::dipoleKernel_nT(r, s->field_unit_ned)) + background[0] +
                    background[1] * r.y() + background[2] * r.x() - T(s->anomaly_nT[i]);
    }
    return true;
  }
};

/// Per fitted sample: the model (column 0) and its derivatives by the nine parameters in the
/// covariance's order (columns 1-9), the columns `wanted` put through the low-pass when there
/// is one. The filter is linear, so the filtered model's derivatives are the filtered
/// derivatives. Row-major: a row is one sample, and the low-pass runs down the wanted columns
/// side by side.
using ModelColumns = Eigen::Matrix<double, Eigen::Dynamic, 10, Eigen::RowMajor>;

/// The model alone (residuals), the moment's and background's columns (the variable
/// projection's basis; the model is zero), or all ten (the Jacobian).
enum class Wanted { Model, Linear, All };

ModelColumns modelColumns(const LocalSamples& s, const Parameters& p, Wanted wanted) {
  const Eigen::Vector3d m(p.moment[0], p.moment[1], p.moment[2]);
  const std::array<double, 3>& b = p.background;
  ModelColumns all = ModelColumns::Zero(s.modelled(), 10);
  Eigen::Vector3d gradient;
  for (Eigen::Index i = 0; i < s.modelled(); ++i) {
    const Eigen::Vector3d r(s.north_m[i] - p.position[1], s.east_m[i] - p.position[0],
                            s.depth_m[i] - p.position[2]);
    const Eigen::Vector3d kernel = detail::dipoleKernel_nT(r, s.field_unit_ned);
    all(i, 0) = m.dot(kernel) + b[0] + b[1] * r.y() + b[2] * r.x();
    if (wanted == Wanted::All) {  // r = sample − position: d/dposition = −d/dr
      detail::dipoleAnomalyWithGradient_nT(m, r, s.field_unit_ned, gradient);
      all(i, 1) = -(gradient.y() + b[1]);
      all(i, 2) = -(gradient.x() + b[2]);
      all(i, 3) = -gradient.z();
    }
    all.block<1, 3>(i, 4) = kernel.transpose();
    all(i, 7) = 1.0;
    all(i, 8) = r.y();
    all(i, 9) = r.x();
  }
  if (s.sections.empty()) return all;
  const std::size_t first = wanted == Wanted::Linear ? 4 : 0;
  const std::size_t columns = wanted == Wanted::All ? 10 : wanted == Wanted::Linear ? 6 : 1;
  for (const auto& [begin, end] : s.runs) {
    // A run too short for the padding stays unfiltered, as lowPassSegments leaves it.
    processing::filtfiltColumns(s.sections,
                                all.row(static_cast<Eigen::Index>(begin)).data() + first,
                                end - begin, columns, 10);
  }
  ModelColumns fitted(s.size(), 10);
  for (Eigen::Index k = 0; k < s.size(); ++k) fitted.row(k) = all.row(s.fitted[k]);
  return fitted;
}

/// The same residuals with the Jacobian in closed form (dipole_field.hpp), through the
/// low-pass when the samples have one: what the fit runs, 1.7 times faster than the automatic
/// derivatives (bench_dipole_fit), which check it.
class AnalyticResiduals final : public ceres::CostFunction {
 public:
  explicit AnalyticResiduals(const LocalSamples& s) : s_(s) {
    set_num_residuals(static_cast<int>(s.size()));
    *mutable_parameter_block_sizes() = {3, 3, 3};
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Parameters p;
    for (int k = 0; k < 3; ++k) {
      p.position[k] = parameters[0][k];
      p.moment[k] = parameters[1][k];
      p.background[k] = parameters[2][k];
    }
    const ModelColumns c = modelColumns(s_, p, jacobians ? Wanted::All : Wanted::Model);
    for (Eigen::Index i = 0; i < s_.size(); ++i) {
      residuals[i] = c(i, 0) - s_.anomaly_nT[i];
      if (jacobians == nullptr) continue;
      for (int block = 0; block < 3; ++block) {
        if (double* j = jacobians[block]) {
          Eigen::Map<Eigen::RowVector3d>(j + 3 * i) = c.block<1, 3>(i, 1 + 3 * block);
        }
      }
    }
    return true;
  }

 private:
  const LocalSamples& s_;
};

void checkSamples(const DipoleSamples& samples) {
  const std::size_t n = samples.size();
  if (samples.east_m.size() != n || samples.north_m.size() != n || samples.depth_m.size() != n ||
      !(samples.fitted.empty() || samples.fitted.size() == n)) {
    throw Error("dipole fit: the samples' east, north, depth, anomaly and fitted differ in length");
  }
  const double cutoff_Hz = samples.lowpass.lowpass_Hz;
  if (!(cutoff_Hz >= 0) || !std::isfinite(cutoff_Hz)) {
    throw Error("dipole fit: the low-pass cutoff must be finite and ≥ 0 (0 = none)");
  }
  if (cutoff_Hz > 0 && samples.time_s.size() != n) {
    throw Error("dipole fit: a low-passed model needs the samples' times");
  }
}

/// The low-pass design at the samples' rate and its runs.
void designLowPass(const DipoleSamples& samples, LocalSamples& s) {
  const std::vector<double>& t = samples.time_s;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || (i > 0 && t[i] < t[i - 1])) {
      throw Error("dipole fit: sample " + std::to_string(i) +
                  "'s time is not finite or goes back: the low-pass runs along track");
    }
  }
  // The positions are finite, so the runs split at the time gaps only.
  processing::SampleRuns runs =
      processing::contiguousRuns(t, samples.depth_m, samples.lowpass.max_gap_intervals);
  const double cutoff_Hz = samples.lowpass.lowpass_Hz;
  if (!(cutoff_Hz < 0.5 * runs.sample_rate_Hz)) {
    throw Error("dipole fit: the low-pass cutoff " + std::to_string(cutoff_Hz) +
                " Hz is not below the samples' Nyquist frequency " +
                std::to_string(0.5 * runs.sample_rate_Hz) + " Hz");
  }
  s.sections =
      processing::butterworthLowPass(samples.lowpass.order, cutoff_Hz, runs.sample_rate_Hz);
  s.runs = std::move(runs.runs);
}

/// low_pass false fits the unfiltered model whatever the samples say (the automatic and
/// numeric derivatives).
LocalSamples localSamples(const DipoleSamples& samples, const Eigen::Vector3d& field_unit_ned,
                          double start_east_m, double start_north_m, bool low_pass) {
  checkSamples(samples);
  const std::size_t n = samples.size();
  const bool filtered = low_pass && samples.lowpass.lowpass_Hz > 0;
  auto isFitted = [&](std::size_t i) { return samples.fitted.empty() || samples.fitted[i] != 0; };
  const auto n_fitted = static_cast<std::size_t>(std::count_if(
      samples.fitted.begin(), samples.fitted.end(), [](std::uint8_t f) { return f != 0; }));
  const std::size_t fitted_count = samples.fitted.empty() ? n : n_fitted;
  if (fitted_count < kMinSamples) {
    throw Error("dipole fit: " + std::to_string(fitted_count) + " samples, at least " +
                std::to_string(kMinSamples) +
                " are needed for the 9 unknowns (the low-pass' run-in does not count)");
  }
  const double t_norm = field_unit_ned.norm();
  if (!std::isfinite(t_norm) || t_norm < 1e-6) {
    throw Error("dipole fit: the main field's direction is zero or not finite");
  }
  if (!std::isfinite(start_east_m) || !std::isfinite(start_north_m)) {
    throw Error("dipole fit: the start position is not finite");
  }
  LocalSamples s;
  s.field_unit_ned = field_unit_ned / t_norm;
  const auto modelled = static_cast<Eigen::Index>(filtered ? n : fitted_count);
  s.east_m.resize(modelled);
  s.north_m.resize(modelled);
  s.depth_m.resize(modelled);
  s.anomaly_nT.resize(static_cast<Eigen::Index>(fitted_count));
  Eigen::Index m = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!filtered && !isFitted(i)) continue;
    s.east_m[m] = samples.east_m[i] - start_east_m;
    s.north_m[m] = samples.north_m[i] - start_north_m;
    s.depth_m[m] = samples.depth_m[i];
    if (!std::isfinite(s.east_m[m]) || !std::isfinite(s.north_m[m]) ||
        !std::isfinite(s.depth_m[m]) || (isFitted(i) && !std::isfinite(samples.anomaly_nT[i]))) {
      throw Error("dipole fit: sample " + std::to_string(i) + " is not finite");
    }
    if (isFitted(i)) {
      s.anomaly_nT[static_cast<Eigen::Index>(s.fitted.size())] = samples.anomaly_nT[i];
      s.fitted.push_back(m);
    }
    ++m;
  }
  if (filtered) designLowPass(samples, s);
  return s;
}

/// The moment and background that fit best with the source at `position` (local east, north,
/// depth), and their residual sum of squares (infinite when the system is singular).
double projectLinear(const LocalSamples& s, const std::array<double, 3>& position,
                     Parameters& out) {
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  using Vector6 = Eigen::Matrix<double, 6, 1>;
  Parameters at;
  at.position = position;
  // The moment's and the background's columns: the linear part's basis, filtered as the model.
  const Eigen::Matrix<double, Eigen::Dynamic, 6> basis =
      modelColumns(s, at, Wanted::Linear).rightCols<6>();
  const Matrix6 normal = basis.transpose() * basis;
  const Vector6 rhs = basis.transpose() * s.anomaly_nT;
  const Eigen::LDLT<Matrix6> ldlt(normal);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) {
    return std::numeric_limits<double>::infinity();
  }
  const Vector6 x = ldlt.solve(rhs);
  out.position = position;
  out.moment = {x[0], x[1], x[2]};
  out.background = {x[3], x[4], x[5]};
  const double rss = s.anomaly_nT.squaredNorm() - x.dot(rhs);
  return std::isfinite(rss) ? std::max(0.0, rss) : std::numeric_limits<double>::infinity();
}

/// The best start of each scanned depth, the best first.
std::vector<Start> scanStarts(const LocalSamples& s, double top_m, double bottom_m) {
  std::vector<Start> starts;
  for (int k = 0; k < kScanDepths; ++k) {
    const double depth =
        top_m + (bottom_m - top_m) * (std::pow(2.0, k) - 1) / (std::pow(2.0, kScanDepths - 1) - 1);
    Start best, trial;
    for (double de : kScanOffsets_m) {
      for (double dn : kScanOffsets_m) {
        trial.rss = projectLinear(s, {de, dn, depth}, trial.p);
        if (trial.rss < best.rss) best = trial;
      }
    }
    if (std::isfinite(best.rss)) starts.push_back(best);
  }
  std::sort(starts.begin(), starts.end(),
            [](const Start& x, const Start& y) { return x.rss < y.rss; });
  return starts;
}

ceres::CostFunction* residuals(const LocalSamples& s, detail::Differentiation differentiation) {
  const int n = static_cast<int>(s.size());
  if (differentiation == detail::Differentiation::Analytic) return new AnalyticResiduals(s);
  if (differentiation == detail::Differentiation::Numeric) {
    return new ceres::NumericDiffCostFunction<DipoleResiduals, ceres::CENTRAL, ceres::DYNAMIC, 3, 3,
                                              3>(new DipoleResiduals{&s}, ceres::TAKE_OWNERSHIP, n);
  }
  return new ceres::AutoDiffCostFunction<DipoleResiduals, ceres::DYNAMIC, 3, 3, 3>(
      new DipoleResiduals{&s}, n);
}

/// The model at the fitted samples: the anomaly plus the residual (model − anomaly) at p.
std::vector<double> modelledAt(const ceres::CostFunction& cost, const Parameters& p,
                               const LocalSamples& s) {
  const double* blocks[] = {p.position.data(), p.moment.data(), p.background.data()};
  Eigen::VectorXd r(s.size());
  cost.Evaluate(blocks, r.data(), nullptr);
  std::vector<double> modelled(static_cast<std::size_t>(s.size()));
  for (Eigen::Index i = 0; i < s.size(); ++i)
    modelled[static_cast<std::size_t>(i)] = s.anomaly_nT[i] + r[i];
  return modelled;
}

/// How much more the estimates vary than white residuals would say: the integrated
/// autocorrelation time τ = 1 + 2 Σ ρ_k of the residuals in the samples' (along-track) order,
/// summed while ρ_k stays positive (Sokal's window; n / τ samples are independent).
/// tmi_filt's low-pass filter leaves its noise correlated over several samples, and unmodelled
/// smooth signal is correlated too.
double correlationInflation(const Eigen::VectorXd& r) {
  const double lag0 = r.squaredNorm();
  if (!(lag0 > 0)) return 1.0;
  double tau = 1.0;
  for (Eigen::Index k = 1; k < r.size() / 2; ++k) {
    const double rho = r.head(r.size() - k).dot(r.tail(r.size() - k)) / lag0;
    if (!(rho > 0)) break;
    tau += 2 * rho;
  }
  return std::min(tau, kMaxInflation);
}

/// (JᵀJ)⁻¹ s², s² = RSS / (n − 9) × correlationInflation, with the columns scaled to unit norm
/// first (metres, A·m² and nT differ by orders of magnitude). NaN when JᵀJ is singular: a
/// parameter the samples do not constrain (no dipole at all, or samples on one side only) has
/// no σ.
Eigen::Matrix<double, 9, 9> covarianceAt(const ceres::CostFunction& cost, const Parameters& p,
                                         double rss, Eigen::Index n) {
  using RowJacobian3 = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
  std::array<RowJacobian3, 3> blocks;
  std::array<double*, 3> jacobians{};
  for (int b = 0; b < 3; ++b) {
    blocks[b].resize(n, 3);
    jacobians[b] = blocks[b].data();
  }
  Eigen::VectorXd r(n);
  const std::array<const double*, 3> params = {p.position.data(), p.moment.data(),
                                               p.background.data()};
  Eigen::Matrix<double, 9, 9> covariance;
  covariance.setConstant(std::numeric_limits<double>::quiet_NaN());
  if (!cost.Evaluate(params.data(), r.data(), jacobians.data())) return covariance;
  Eigen::Matrix<double, Eigen::Dynamic, 9> j(n, 9);
  j << blocks[0], blocks[1], blocks[2];
  const Eigen::Matrix<double, 9, 1> scale = j.colwise().norm().transpose().cwiseInverse();
  if (!scale.allFinite()) return covariance;
  const Eigen::Matrix<double, 9, 9> normal =
      scale.asDiagonal() * (j.transpose() * j) * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eigen(normal);
  const auto& lambda = eigen.eigenvalues();
  if (eigen.info() != Eigen::Success || !(lambda[0] > 1e-12 * lambda[8])) return covariance;
  const Eigen::Matrix<double, 9, 9> inverse =
      eigen.eigenvectors() * lambda.cwiseInverse().asDiagonal() * eigen.eigenvectors().transpose();
  const double s2 = rss / static_cast<double>(n - 9) * correlationInflation(r);
  return s2 * scale.asDiagonal() * inverse * scale.asDiagonal();
}

struct Refined {
  Parameters p;
  ceres::Solver::Summary summary;
};

Refined refine(const LocalSamples& s, const Parameters& start, double top_m, double bottom_m,
               detail::Differentiation differentiation, int max_iterations) {
  Refined r{start, {}};
  ceres::Problem problem;
  problem.AddResidualBlock(residuals(s, differentiation), nullptr, r.p.position.data(),
                           r.p.moment.data(), r.p.background.data());
  problem.SetParameterLowerBound(r.p.position.data(), 2, top_m);
  problem.SetParameterUpperBound(r.p.position.data(), 2, bottom_m);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  options.max_num_iterations = max_iterations;
  options.function_tolerance = 1e-12;
  options.parameter_tolerance = 1e-12;
  options.logging_type = ceres::SILENT;
  ceres::Solve(options, &problem, &r.summary);
  return r;
}

void fillSigmas(DipoleFit& fit) {
  const Eigen::Matrix<double, 9, 9>& c = fit.covariance;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> horizontal(c.topLeftCorner<2, 2>());
  fit.sigma_h_m = std::sqrt(std::max(0.0, horizontal.eigenvalues()[1]));
  fit.sigma_depth_m = std::sqrt(std::max(0.0, c(2, 2)));
  const Eigen::Vector3d& m = fit.model.moment_ned_Am2;
  const double magnitude = m.norm();
  // |m|'s gradient is m / |m|; at m = 0 it is undefined and so is the moment's σ.
  const Eigen::Vector3d g =
      magnitude > 0 ? Eigen::Vector3d(m / magnitude)
                    : Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  fit.sigma_moment_Am2 = std::sqrt(std::max(0.0, g.dot(c.block<3, 3>(3, 3) * g)));
  if (!c.allFinite()) {
    fit.sigma_h_m = fit.sigma_depth_m = fit.sigma_moment_Am2 =
        std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

namespace detail {

DipoleFit fitDipoleWith(const DipoleSamples& samples, const Eigen::Vector3d& field_unit_ned,
                        double start_east_m, double start_north_m, double max_depth_below_m,
                        Differentiation differentiation) {
  const LocalSamples s = localSamples(samples, field_unit_ned, start_east_m, start_north_m,
                                      differentiation == Differentiation::Analytic);
  if (!(max_depth_below_m > kMinBelow_m)) {
    throw Error("dipole fit: the maximum depth below the sensors must exceed " +
                std::to_string(kMinBelow_m) + " m");
  }
  const double top_m = s.depth_m.maxCoeff() + kMinBelow_m;
  const double bottom_m = s.depth_m.maxCoeff() + max_depth_below_m;
  const std::vector<Start> starts = scanStarts(s, top_m, bottom_m);
  if (starts.empty()) throw Error("dipole fit: the samples do not constrain any dipole");
  Refined best;
  for (std::size_t k = 0; k < std::min(kRefinedStarts, starts.size()); ++k) {
    Refined r = refine(s, starts[k].p, top_m, bottom_m, differentiation, kTrialIterations);
    if (k == 0 || r.summary.final_cost < best.summary.final_cost) best = r;
  }
  if (best.summary.termination_type != ceres::CONVERGENCE) {
    best = refine(s, best.p, top_m, bottom_m, differentiation, kMaxIterations);
  }
  const Parameters& p = best.p;
  const ceres::Solver::Summary& summary = best.summary;

  DipoleFit fit;
  fit.model.east_m = start_east_m + p.position[0];
  fit.model.north_m = start_north_m + p.position[1];
  fit.model.depth_m = p.position[2];
  fit.model.moment_ned_Am2 = Eigen::Vector3d(p.moment[0], p.moment[1], p.moment[2]);
  fit.model.background_nT = p.background[0];
  fit.model.gradient_east_nT_per_m = p.background[1];
  fit.model.gradient_north_nT_per_m = p.background[2];
  fit.model.field_unit_ned = s.field_unit_ned;
  const double rss = 2.0 * summary.final_cost;
  const double variance = (s.anomaly_nT.array() - s.anomaly_nT.mean()).square().sum();
  fit.rms_nT = std::sqrt(rss / static_cast<double>(s.size()));
  fit.explained = variance > 0 ? 1.0 - rss / variance : 0.0;
  fit.n_samples = static_cast<std::size_t>(s.size());
  fit.converged = summary.termination_type == ceres::CONVERGENCE && summary.IsSolutionUsable();
  const std::unique_ptr<ceres::CostFunction> cost(residuals(s, differentiation));
  fit.modelled_nT = modelledAt(*cost, p, s);
  fit.covariance = covarianceAt(*cost, p, rss, s.size());
  fillSigmas(fit);
  return fit;
}

}  // namespace detail

DipoleFit fitDipole(const DipoleSamples& samples, const Eigen::Vector3d& field_unit_ned,
                    double start_east_m, double start_north_m, double max_depth_below_m) {
  return detail::fitDipoleWith(samples, field_unit_ned, start_east_m, start_north_m,
                               max_depth_below_m, detail::Differentiation::Analytic);
}

}  // namespace auvmag::targets
