// The observability analysis of fitOlsen9: the spectrum of the scaled normal matrix whose small
// singular values name the combinations to hold, the noise level it is judged against, the
// coverage of field directions, and the warnings that tell the user what was held.

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "calibration/fit_internal.hpp"
#include "common/statistics.hpp"

namespace auvmag::calibration {
namespace {

// A component of a held direction at least this large relative to its largest (the direction
// is a unit vector in the effect-scaled parameters) names its parameter in the warning.
constexpr double kDominantComponent = 0.5;

const char* describe(int k) {
  static const char* const names[9] = {"x sensitivity",
                                       "y sensitivity",
                                       "vertical (z) sensitivity",
                                       "x-y non-orthogonality",
                                       "x-z non-orthogonality",
                                       "y-z non-orthogonality",
                                       "x offset",
                                       "y offset",
                                       "vertical (z) offset"};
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

int sphereCell(const Eigen::Vector3d& h) {
  constexpr int bands = Observability::kSphereBands, sectors = Observability::kSphereSectors;
  const double norm = h.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return -1;
  const Eigen::Vector3d u = h / norm;
  // Bands of equal height in z have equal area (Archimedes).
  const int band = std::clamp(static_cast<int>((u.z() + 1.0) * 0.5 * bands), 0, bands - 1);
  const double az = binningAtan2(u.y(), u.x()) + kPi;
  const int sector = std::clamp(static_cast<int>(az / (2 * kPi) * sectors), 0, sectors - 1);
  return band * sectors + sector;
}

void directionCoverage(const std::vector<Eigen::Vector3d>& h_nT, double& coverage,
                       double& max_angle_from_mean_deg) {
  std::vector<char> hit(Observability::kSphereCells, 0);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& h : h_nT) {
    const int cell = sphereCell(h);
    if (cell < 0) continue;
    mean += h.normalized();
    hit[cell] = 1;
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

namespace fit_detail {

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

void summariseObservability(const FitSamples& s, const Spectrum& sp, double sigma_eff,
                            const Eigen::Vector3d& start_offset_nT, Observability& obs) {
  obs.relative_singular_values.clear();
  obs.combination_sigma.clear();
  for (int k = 0; k < 9; ++k) {
    obs.relative_singular_values.push_back(sp.singular[0] > 0 ? sp.singular[k] / sp.singular[0]
                                                              : 0.0);
    obs.combination_sigma.push_back(sp.singular[k] > 0 ? sigma_eff / sp.singular[k]
                                                       : std::numeric_limits<double>::infinity());
  }
  std::vector<Eigen::Vector3d> corrected(s.h_mes_nT);
  for (auto& h : corrected) h -= start_offset_nT;
  directionCoverage(corrected, obs.sphere_coverage, obs.max_angle_from_mean_deg);
}

void warnAboutHolds(const std::set<int>& absurd_held, const Plausibility& absurd,
                    Observability& obs, std::vector<std::string>& warnings) {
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
    warnings.push_back(
        "this manoeuvre determines only " + std::to_string(9 - obs.held_directions.size()) +
        " of the 9 parameter combinations " + cover.str() + ": " + joinNames(ks) +
        " are not determined by it: held at their prior (only the combinations the data see "
        "are fitted)");
  } else {
    for (const auto& ks : per_direction) {
      warnings.push_back(joinNames(ks) + " (" + describeSet(ks) + ") " +
                         (ks.size() == 1 ? "is" : "are") +
                         " not determined by this manoeuvre: held at " +
                         (ks.size() == 1 ? "its" : "their") + " prior " + cover.str());
    }
  }
  for (int k : absurd_held) {
    warnings.push_back(std::string(Olsen9::kNames[k]) + " (" + describe(k) +
                       ") came out implausible (beyond " + describeLimits(absurd) +
                       "): held at its prior");
  }
  for (int k = 0; k < 9; ++k) obs.held[k] = all_held.count(k) > 0 || absurd_held.count(k) > 0;
}

}  // namespace fit_detail
}  // namespace auvmag::calibration
