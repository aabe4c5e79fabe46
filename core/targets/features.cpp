#include "targets/features.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace auvmag::targets {
namespace {

constexpr double kDeg = 180.0 / M_PI;
/// Below this many picks a chain's trace is straight; from it on it may bend (a quadratic).
constexpr std::size_t kCurvedFrom = 6;
/// A gently curving trace departs from its chord by at most this share of its length.
constexpr double kMaxSagitta = 0.1;
constexpr double kElongation = 4;

/// A trace through picks: along-axis coordinate s and offset o(s) = c0 + c1 s + c2 s².
struct Trace {
  Eigen::Vector2d centre, axis, normal;
  Eigen::Vector3d coef = Eigen::Vector3d::Zero();
  double s_min = 0, s_max = 0;

  double offset(double s) const { return coef[0] + s * (coef[1] + s * coef[2]); }
  Eigen::Vector2d at(double s) const { return centre + s * axis + offset(s) * normal; }
};

Trace fitTrace(const std::vector<Pick>& picks, const std::vector<std::size_t>& chain) {
  Trace t;
  Eigen::MatrixXd p(chain.size(), 2);
  for (std::size_t k = 0; k < chain.size(); ++k)
    p.row(k) << picks[chain[k]].east_m, picks[chain[k]].north_m;
  t.centre = p.colwise().mean();
  const Eigen::MatrixXd q = p.rowwise() - t.centre.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(q.transpose() * q);
  t.axis = eig.eigenvectors().col(1);
  t.normal = Eigen::Vector2d(-t.axis.y(), t.axis.x());
  const Eigen::VectorXd s = q * t.axis, o = q * t.normal;
  t.s_min = s.minCoeff();
  t.s_max = s.maxCoeff();
  const int degree = chain.size() >= kCurvedFrom ? 2 : 1;
  Eigen::MatrixXd a(chain.size(), degree + 1);
  for (std::size_t k = 0; k < chain.size(); ++k)
    for (int j = 0; j <= degree; ++j) a(k, j) = std::pow(s[k], j);
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(o);
  t.coef.head(degree + 1) = c;
  const double half = 0.5 * (t.s_max - t.s_min);
  if (std::abs(t.coef[2]) * half * half > kMaxSagitta * 2 * half) t.coef[2] = 0;
  return t;
}

double residual(const Trace& t, const Pick& p) {
  const Eigen::Vector2d q = Eigen::Vector2d(p.east_m, p.north_m) - t.centre;
  return std::abs(q.dot(t.normal) - t.offset(q.dot(t.axis)));
}

/// Drops the pick farthest from the trace until all lie within the offset; the chain sorted
/// along its trace, or empty when too few picks remain.
std::vector<std::size_t> straighten(const std::vector<Pick>& picks, std::vector<std::size_t> chain,
                                    const DetectionOptions& o, Trace& trace) {
  while (chain.size() >= o.min_chain) {
    trace = fitTrace(picks, chain);
    std::size_t worst = 0;
    double worst_m = -1;
    for (std::size_t k = 0; k < chain.size(); ++k) {
      const double r = residual(trace, picks[chain[k]]);
      if (r > worst_m) worst_m = r, worst = k;
    }
    if (worst_m <= o.chain_max_offset_m) {
      auto along = [&](std::size_t i) {
        return (Eigen::Vector2d(picks[i].east_m, picks[i].north_m) - trace.centre).dot(trace.axis);
      };
      std::sort(chain.begin(), chain.end(),
                [&](std::size_t a, std::size_t b) { return along(a) < along(b); });
      return chain;
    }
    chain.erase(chain.begin() + static_cast<long>(worst));
  }
  return {};
}

/// Groups of picks linked by steps of at most chain_link_m (union–find).
std::vector<std::vector<std::size_t>> linkedGroups(const std::vector<Pick>& picks, double link_m) {
  std::vector<std::size_t> parent(picks.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < picks.size(); ++i)
    for (std::size_t j = i + 1; j < picks.size(); ++j)
      if (std::hypot(picks[i].east_m - picks[j].east_m, picks[i].north_m - picks[j].north_m) <=
          link_m)
        parent[root(j)] = root(i);
  std::vector<std::vector<std::size_t>> groups(picks.size());
  for (std::size_t i = 0; i < picks.size(); ++i) groups[root(i)].push_back(i);
  groups.erase(std::remove_if(groups.begin(), groups.end(), [](auto& g) { return g.empty(); }),
               groups.end());
  return groups;
}

/// The runs of a sorted chain whose consecutive picks are within chain_link_m.
std::vector<std::vector<std::size_t>> runs(const std::vector<Pick>& picks,
                                           const std::vector<std::size_t>& chain, double link_m) {
  std::vector<std::vector<std::size_t>> out(1);
  for (std::size_t k = 0; k < chain.size(); ++k) {
    if (k > 0 && std::hypot(picks[chain[k]].east_m - picks[chain[k - 1]].east_m,
                            picks[chain[k]].north_m - picks[chain[k - 1]].north_m) > link_m)
      out.emplace_back();
    out.back().push_back(chain[k]);
  }
  return out;
}

/// A chain is a line only when it is at least kElongation times longer than it is wide (twice
/// its largest offset from the trace): picks around one compact object, which a straight trace
/// also passes within the offset of, are not.
bool elongated(const std::vector<Pick>& picks, const std::vector<std::size_t>& run,
               const Trace& trace) {
  double lo = INFINITY, hi = -INFINITY, width_m = 0;
  for (std::size_t i : run) {
    const double s =
        (Eigen::Vector2d(picks[i].east_m, picks[i].north_m) - trace.centre).dot(trace.axis);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
    width_m = std::max(width_m, 2 * residual(trace, picks[i]));
  }
  return hi - lo >= kElongation * width_m;
}

Target linearTarget(const std::vector<Pick>& picks, const std::vector<std::size_t>& chain,
                    const Trace& trace) {
  Target t;
  t.status = TargetStatus::Linear;
  t.picks = chain.size();
  t.peak_as_nT_per_m = 0;
  for (std::size_t i : chain) {
    const Pick& p = picks[i];
    t.peak_as_nT_per_m = std::max(t.peak_as_nT_per_m, p.as_nT_per_m);
    const Eigen::Vector2d q = Eigen::Vector2d(p.east_m, p.north_m) - trace.centre;
    const Eigen::Vector2d on = trace.at(q.dot(trace.axis));
    t.trace_m.push_back({on.x(), on.y()});
  }
  std::vector<double> cumulative(1, 0.0);
  for (std::size_t k = 1; k < t.trace_m.size(); ++k)
    cumulative.push_back(cumulative.back() + std::hypot(t.trace_m[k][0] - t.trace_m[k - 1][0],
                                                        t.trace_m[k][1] - t.trace_m[k - 1][1]));
  t.length_m = cumulative.back();
  // The position is the trace's middle, where a client would look for the cable first.
  const std::size_t k = static_cast<std::size_t>(
      std::lower_bound(cumulative.begin(), cumulative.end(), 0.5 * t.length_m) -
      cumulative.begin());
  t.easting_m = t.trace_m[k][0];
  t.northing_m = t.trace_m[k][1];
  const double az = std::atan2(t.trace_m.back()[0] - t.trace_m.front()[0],
                               t.trace_m.back()[1] - t.trace_m.front()[1]) *
                    kDeg;
  t.azimuth_deg = std::fmod(az + 360.0, 180.0);  // a trace has no direction
  return t;
}

}  // namespace

std::vector<Candidate> chainFeatures(std::vector<Candidate> candidates, const DetectionOptions& o) {
  std::vector<Pick> picks;
  for (const Candidate& c : candidates) picks.push_back(c.pick);
  std::vector<bool> taken(picks.size(), false);
  std::vector<Candidate> out;
  for (const auto& group : linkedGroups(picks, o.chain_link_m)) {
    if (group.size() < o.min_chain) continue;
    Trace trace;
    const std::vector<std::size_t> chain = straighten(picks, group, o, trace);
    for (const auto& run : runs(picks, chain, o.chain_link_m)) {
      if (run.size() < o.min_chain || !elongated(picks, run, trace)) continue;
      Candidate linear;
      linear.target = linearTarget(picks, run, trace);
      linear.pick = picks[run.front()];
      for (std::size_t i : run) {
        taken[i] = true;
        if (picks[i].as_nT_per_m > linear.pick.as_nT_per_m) linear.pick = picks[i];
        linear.samples.insert(linear.samples.end(), candidates[i].samples.begin(),
                              candidates[i].samples.end());
      }
      std::sort(linear.samples.begin(), linear.samples.end());
      linear.samples.erase(std::unique(linear.samples.begin(), linear.samples.end()),
                           linear.samples.end());
      out.push_back(std::move(linear));
    }
  }
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (!taken[i]) out.push_back(std::move(candidates[i]));
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    return a.pick.as_nT_per_m > b.pick.as_nT_per_m;
  });
  for (std::size_t k = 0; k < out.size(); ++k) out[k].target.id = static_cast<int>(k) + 1;
  return out;
}

}  // namespace auvmag::targets
