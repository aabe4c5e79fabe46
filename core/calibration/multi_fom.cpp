#include "calibration/multi_fom.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/error.hpp"
#include "common/statistics.hpp"

namespace auvmag::calibration {
namespace {

double floorFor(int k) {
  if (k < 3) return kFlagFloorS;
  if (k < 6) return kFlagFloorU_rad;
  return kFlagFloorO_nT;
}

void flagInconsistent(std::vector<FomFit>& fits) {
  const std::size_t n = fits.size();
  if (n < 3) return;
  Eigen::MatrixXd dev = Eigen::MatrixXd::Zero(n, 9);
  for (int k = 0; k < 9; ++k) {
    std::vector<double> values;
    for (const auto& f : fits) {
      if (!f.fit.observability.held[k]) values.push_back(f.fit.params.vector()[k]);
    }
    if (values.size() < 3) continue;
    const double m = median(values);
    const double mad = 1.4826 * medianAbsoluteDeviation(values);
    for (std::size_t i = 0; i < n; ++i) {
      if (fits[i].fit.observability.held[k]) continue;
      const double scale = std::max({mad, fits[i].fit.sigma.vector()[k], floorFor(k)});
      dev(i, k) = std::abs(fits[i].fit.params.vector()[k] - m) / scale;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<int> off;
    for (int k = 0; k < 9; ++k) {
      if (dev(i, k) > kFlagDeviations) off.push_back(k);
    }
    if (off.size() < 2) continue;
    std::ostringstream why;
    why.precision(1);
    why << std::fixed;
    for (std::size_t j = 0; j < off.size(); ++j) {
      why << (j ? ", " : "") << Olsen9::kNames[off[j]] << " " << dev(i, off[j]) << " dev";
    }
    fits[i].flagged = true;
    fits[i].flag_reason = "parameters far from the other FoMs' median (" + why.str() + ")";
  }
}

double calibratedStd(const FitSamples& s, const Olsen9& p) {
  return residualStats(s, p).std_cal_nT;
}

}  // namespace

Strategy parseStrategy(const std::string& text) {
  if (text == "joint") return Strategy::Joint;
  if (text == "best") return Strategy::Best;
  throw Error("unknown strategy '" + text + "': expected joint or best");
}

std::string strategyName(Strategy strategy) {
  return strategy == Strategy::Joint ? "joint" : "best";
}

std::string solutionName(const MultiFomResult& result) {
  return result.solution == Solution::Joint ? "joint"
                                            : "fom " + std::to_string(result.selected + 1);
}

MultiFomResult calibrateFoms(const std::vector<FitSamples>& foms, const FitOptions& options,
                             Strategy strategy, const Progress* progress) {
  if (foms.empty()) throw Error("no FoM to calibrate on: give at least one --fom START/END");
  MultiFomResult out;
  out.strategy = strategy;
  const int n = static_cast<int>(foms.size());
  for (int i = 0; i < n; ++i) {
    if (progress != nullptr)
      progress->update(double(i) / (n + 1), "fitting FoM " + std::to_string(i + 1));
    FomFit f;
    f.fit = fitOlsen9(foms[i], options, progress);
    f.stats = residualStats(foms[i], f.fit.params);
    out.per_fom.push_back(std::move(f));
  }
  out.cross_std_nT = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      out.cross_std_nT(i, j) = calibratedStd(foms[j], out.per_fom[i].fit.params);
  }
  flagInconsistent(out.per_fom);

  // The paper's manual choice made automatic: the FoM whose calibration works best elsewhere.
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < n; ++i) {
    if (out.per_fom[i].flagged || !out.per_fom[i].fit.isSolutionUsable()) continue;
    double sum = 0;
    for (int j = 0; j < n; ++j) {
      if (j != i) sum += out.cross_std_nT(i, j);
    }
    const double mean = n > 1 ? sum / (n - 1) : out.cross_std_nT(i, i);
    if (mean < best) {
      best = mean;
      out.selected = i;
    }
  }
  for (int i = 0; i < n; ++i) {
    if (out.per_fom[i].flagged) {
      out.warnings.push_back("FoM " + std::to_string(i + 1) + " is inconsistent with the others: " +
                             out.per_fom[i].flag_reason + "; left out");
    }
  }

  if (n == 1 || strategy == Strategy::Best) {
    out.final_fit = out.per_fom[out.selected].fit;
    out.used_foms = {out.selected};
    out.solution = Solution::OneFom;
  } else {
    FitSamples joint;
    for (int i = 0; i < n; ++i) {
      if (out.per_fom[i].flagged) continue;
      if (out.used_foms.empty()) {
        joint = foms[i];
      } else {
        joint.append(foms[i]);
      }
      out.used_foms.push_back(i);
    }
    if (progress != nullptr) progress->update(double(n) / (n + 1), "joint fit");
    out.final_fit = fitOlsen9(joint, options, progress);
    out.solution = Solution::Joint;
  }
  for (int i = 0; i < n; ++i)
    out.final_stats.push_back(residualStats(foms[i], out.final_fit.params));
  return out;
}

}  // namespace auvmag::calibration
