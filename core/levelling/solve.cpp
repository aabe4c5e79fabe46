#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <numeric>

#include "common/error.hpp"
#include "levelling/levelling.hpp"

namespace auvmag::levelling {
namespace {

using crossovers::Crossing;
using crossovers::CrossoverResult;

// Profiles joined by chains of crossings: the group index of every profile.
std::vector<std::size_t> groups(const CrossoverResult& r) {
  std::vector<std::size_t> parent(r.line_names.size());
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  const auto root = [&](std::size_t p) {
    while (parent[p] != p) p = parent[p] = parent[parent[p]];
    return p;
  };
  for (const Crossing& c : r.crossings)
    parent[root(std::size_t(c.line_a))] = root(std::size_t(c.line_b));
  for (std::size_t p = 0; p < parent.size(); ++p) parent[p] = root(p);
  return parent;
}

std::size_t profileIndex(const CrossoverResult& r, const std::string& name) {
  const auto it = std::find(r.line_names.begin(), r.line_names.end(), name);
  if (it == r.line_names.end()) {
    std::string names;
    for (const auto& n : r.line_names) names += (names.empty() ? "" : ", ") + n;
    throw Error("hold_profile \"" + name + "\" is not a profile of the survey (profiles: " + names +
                ")");
  }
  return std::size_t(it - r.line_names.begin());
}

// The main group: the held profile's, else the one with most crossings.
std::size_t mainGroup(const CrossoverResult& r, const std::vector<std::size_t>& group,
                      const LevelOptions& o, const std::vector<std::size_t>& count) {
  if (!o.hold_profile.empty()) {
    const std::size_t held = profileIndex(r, o.hold_profile);
    if (count[held] == 0)
      throw Error("hold_profile \"" + o.hold_profile +
                  "\" crosses no other profile: hold a profile that crosses the others, or "
                  "leave hold_profile empty to hold the mean");
    return group[held];
  }
  std::vector<std::size_t> per_group(group.size(), 0);
  for (const Crossing& c : r.crossings) ++per_group[group[std::size_t(c.line_a)]];
  return std::size_t(std::max_element(per_group.begin(), per_group.end()) - per_group.begin());
}

// Column of each profile's offset and drift in the reduced system (−1: fixed at 0).
struct Unknowns {
  std::vector<int> offset, drift;
  int count = 0;
};

Unknowns numberUnknowns(const std::vector<bool>& in_main, const std::vector<std::size_t>& count,
                        LevelModel model, std::size_t fixed_offset, bool fix_drift_too) {
  Unknowns u;
  u.offset.assign(in_main.size(), -1);
  u.drift.assign(in_main.size(), -1);
  for (std::size_t p = 0; p < in_main.size(); ++p) {
    if (!in_main[p]) continue;
    if (p != fixed_offset) u.offset[p] = u.count++;
    const bool drifts = model == LevelModel::Drift && count[p] >= 2;
    if (drifts && !(fix_drift_too && p == fixed_offset)) u.drift[p] = u.count++;
  }
  return u;
}

// Per profile, the span of its crossings' times from t0: drift columns in units of it are as
// large as the offsets' columns, and the damping below means the same on every profile.
std::vector<double> driftScales(const CrossoverResult& r, const std::vector<double>& t0_s) {
  std::vector<double> scale(r.line_names.size(), 0.0);
  for (const Crossing& c : r.crossings) {
    double& a = scale[std::size_t(c.line_a)];
    double& b = scale[std::size_t(c.line_b)];
    a = std::max(a, std::abs(c.time_a_s - t0_s[std::size_t(c.line_a)]));
    b = std::max(b, std::abs(c.time_b_s - t0_s[std::size_t(c.line_b)]));
  }
  for (double& s : scale)
    if (!(s > 0)) s = 1.0;
  return scale;
}

// Straight profiles flown at constant speed cannot tell a drift from a plane tilting the whole
// survey (the plane is linear in time along each of them): a damping far below the data's
// weight on the drifts picks, among the equally good solutions, the one with the smallest
// drifts, and changes a determined solution by ~1e-9 of itself.
constexpr double kDriftDamping = 1e-9;

// Normal equations of Σ w (d − c_a(τ_a) + c_b(τ_b))², τ = (t − t0) / scale.
Eigen::VectorXd solveNormal(const CrossoverResult& r, const std::vector<double>& t0_s,
                            const std::vector<double>& weights, const Unknowns& u,
                            const std::vector<double>& scale) {
  std::vector<Eigen::Triplet<double>> triplets;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(u.count);
  double weight_sum = 0;
  for (std::size_t k = 0; k < r.crossings.size(); ++k) {
    const Crossing& c = r.crossings[k];
    const std::size_t a = std::size_t(c.line_a), b = std::size_t(c.line_b);
    const int cols[4] = {u.offset[a], u.drift[a], u.offset[b], u.drift[b]};
    const double g[4] = {1.0, (c.time_a_s - t0_s[a]) / scale[a], -1.0,
                         -(c.time_b_s - t0_s[b]) / scale[b]};
    const double w = weights.empty() ? 1.0 : weights[k];
    weight_sum += w;
    for (int i = 0; i < 4; ++i) {
      if (cols[i] < 0) continue;
      rhs[cols[i]] += w * c.difference() * g[i];
      for (int j = 0; j < 4; ++j)
        if (cols[j] >= 0) triplets.emplace_back(cols[i], cols[j], w * g[i] * g[j]);
    }
  }
  for (const int d : u.drift)
    if (d >= 0) triplets.emplace_back(d, d, kDriftDamping * weight_sum);
  Eigen::SparseMatrix<double> normal(u.count, u.count);
  normal.setFromTriplets(triplets.begin(), triplets.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(normal);
  Eigen::VectorXd x;
  if (ldlt.info() == Eigen::Success) x = ldlt.solve(rhs);
  if (ldlt.info() != Eigen::Success || !x.allFinite())
    throw Error(
        "the crossings do not determine the levelling corrections: use the constant "
        "model, or hold a profile that crosses the others");
  return x;
}

void requireInputs(const CrossoverResult& r, const std::vector<double>& t0_s,
                   const std::vector<double>& weights) {
  if (t0_s.size() != r.line_names.size())
    throw Error("levelling needs one t0 per profile (" + std::to_string(r.line_names.size()) +
                "), got " + std::to_string(t0_s.size()));
  if (!weights.empty() && weights.size() != r.crossings.size())
    throw Error("levelling needs one weight per crossing (" + std::to_string(r.crossings.size()) +
                "), got " + std::to_string(weights.size()));
}

std::string unjoinedWarning(const LevelResult& result) {
  std::string names;
  std::size_t n = 0;
  for (const ProfileCorrection& c : result.corrections) {
    if (c.solved) continue;
    ++n;
    if (n <= 8) names += (names.empty() ? "" : ", ") + c.line;
  }
  if (n == 0) return {};
  if (n > 8) names += ", …";
  return std::to_string(n) + " profile(s) joined to the main group by no crossing, left " +
         "unlevelled: " + names;
}

}  // namespace

LevelResult solveLevelling(const CrossoverResult& r, const std::vector<double>& t0_s,
                           const LevelOptions& o, const std::vector<double>& weights) {
  requireInputs(r, t0_s, weights);
  std::vector<std::size_t> count(r.line_names.size(), 0);
  for (const Crossing& c : r.crossings) {
    ++count[std::size_t(c.line_a)];
    ++count[std::size_t(c.line_b)];
  }
  LevelResult result;
  result.model = o.model;
  result.hold_profile = o.hold_profile;
  for (std::size_t p = 0; p < r.line_names.size(); ++p)
    result.corrections.push_back({r.line_names[p], 0, 0, t0_s[p], count[p], false});
  result.before = crossovers::summarize(r);
  if (r.crossings.empty()) {
    result.after = result.before;
    result.warnings.push_back("no crossings of " + r.field + ": nothing to level");
    return result;
  }
  const std::vector<std::size_t> group = groups(r);
  const std::size_t main = mainGroup(r, group, o, count);
  std::vector<bool> in_main(group.size());
  for (std::size_t p = 0; p < group.size(); ++p) in_main[p] = group[p] == main && count[p] > 0;
  const bool hold_mean = o.hold_profile.empty();
  const std::size_t fixed =
      hold_mean ? std::size_t(std::find(in_main.begin(), in_main.end(), true) - in_main.begin())
                : profileIndex(r, o.hold_profile);
  const Unknowns u = numberUnknowns(in_main, count, o.model, fixed, !hold_mean);
  const std::vector<double> scale = driftScales(r, t0_s);
  const Eigen::VectorXd x = solveNormal(r, t0_s, weights, u, scale);
  double offsets = 0;
  std::size_t members = 0;
  for (std::size_t p = 0; p < in_main.size(); ++p) {
    if (!in_main[p]) continue;
    ProfileCorrection& c = result.corrections[p];
    c.solved = true;
    c.offset_nT = u.offset[p] >= 0 ? x[u.offset[p]] : 0.0;
    c.drift_nT_per_s = u.drift[p] >= 0 ? x[u.drift[p]] / scale[p] : 0.0;
    offsets += c.offset_nT;
    ++members;
  }
  // The mean held: the one free constant is the offsets' mean, set to 0 (x2sys_solve).
  if (hold_mean)
    for (ProfileCorrection& c : result.corrections)
      if (c.solved) c.offset_nT -= offsets / double(members);
  if (const std::string w = unjoinedWarning(result); !w.empty()) result.warnings.push_back(w);
  result.after = crossovers::summarize(levelCrossings(r, result));
  return result;
}

CrossoverResult levelCrossings(const CrossoverResult& crossings, const LevelResult& result) {
  CrossoverResult out = crossings;
  for (Crossing& c : out.crossings) {
    c.value_a -= result.corrections[std::size_t(c.line_a)].at(c.time_a_s);
    c.value_b -= result.corrections[std::size_t(c.line_b)].at(c.time_b_s);
  }
  return out;
}

}  // namespace auvmag::levelling
