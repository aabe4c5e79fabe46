#pragma once
// Several manoeuvres (Oehler et al. 2024, §4 and Fig. 11): each fitted on its own, compared
// by cross-validation, inconsistent ones flagged, and one final solution (a joint fit over the
// consistent ones, or the one that best calibrates the others).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "calibration/fit.hpp"
#include "common/progress.hpp"

namespace auvmag::calibration {

enum class Strategy {
  Joint,  ///< one fit over the samples of every FoM not flagged as inconsistent
  Best,   ///< the FoM whose own fit gives the lowest mean STD on the other FoMs
};

/// Parses "joint" or "best"; throws Error otherwise.
Strategy parseStrategy(const std::string& text);
std::string strategyName(Strategy strategy);

/// Where MultiFomResult::final_fit comes from.
enum class Solution {
  Joint,   ///< one fit over the `used` FoMs
  OneFom,  ///< the fit of FoM `selected` alone
};

struct FomFit {
  FitResult fit;        ///< this FoM alone
  ResidualStats stats;  ///< its own calibration on its own samples
  /// Flagged as inconsistent with the other FoMs (see calibrateFoms), and why.
  bool flagged = false;
  std::string flag_reason;
};

struct MultiFomResult {
  std::vector<FomFit> per_fom;
  /// cross_std_nT(i, j): STD of F_cal − F_ref on FoM j with the parameters fitted on FoM i.
  Eigen::MatrixXd cross_std_nT;
  /// FoM with the lowest mean cross_std_nT over the other FoMs (0 with a single FoM).
  int selected = 0;
  Strategy strategy = Strategy::Joint;
  Solution solution = Solution::Joint;
  std::vector<int> used_foms;  ///< FoMs (0-based) in the final solution (params.json used_foms)
  FitResult final_fit;
  /// The final parameters on each FoM (docs/spec.md §3 `foms`).
  std::vector<ResidualStats> final_stats;
  std::vector<std::string> warnings;
};

/// "joint" or "fom N" (1-based): params.json's "solution" and how every view names it.
std::string solutionName(const MultiFomResult& result);

/// Fits every FoM, then the final solution by `strategy`. With one FoM both strategies give
/// its own fit. Consistency rule (needs ≥ 3 FoMs): for each parameter the median and MAD over
/// the FoMs where it is determined; a FoM is flagged when two or more of its determined
/// parameters lie more than kFlagDeviations robust deviations from the median, where the
/// deviation is max(1.4826·MAD, the FoM's own sigma, kFlagFloor). Flagged FoMs are left out
/// of the joint fit and cannot be selected. Throws what fitOlsen9 throws.
MultiFomResult calibrateFoms(const std::vector<FitSamples>& foms, const FitOptions& options,
                             Strategy strategy, const Progress* progress = nullptr);

constexpr double kFlagDeviations = 5.0;
/// Smallest deviation per parameter class: S 1e-3, u 1e-3 rad, O 10 nT.
constexpr double kFlagFloorS = 1e-3, kFlagFloorU_rad = 1e-3, kFlagFloorO_nT = 10.0;

}  // namespace auvmag::calibration
