#pragma once
// The check `auvmag run`, `auvmag level`, the report and the workstation share: a levelling
// step that makes the crossover STD worse than the field it started from does harm (the
// per-profile median over an anomaly wider than the profiles bands the map line by line), so
// it is named with the better field to grid.

#include <string>
#include <vector>

#include "crossovers/statistics.hpp"

namespace auvmag::levelling {

/// A step is worse when its crossover STD exceeds the STD before it by this factor and by this
/// many nT: a rise within the magnetometer's noise floor (1–1.5 nT for the simulated
/// vehicles) bands no map, and the STD of a few dozen crossings varies by that much.
inline constexpr double kWorseStdRatio = 1.5;
inline constexpr double kWorseStdMargin_nT = 1.0;

/// One warning per step that raised the STD: the per-profile median (`anomaly` against
/// `tmi_filt`) and the tie-line levelling (`anomaly_lev` against `residual`, else
/// `tmi_filt`), each naming the field with the lowest STD among the others. Fields absent from
/// `summaries` are not checked; no warning when nothing got worse.
std::vector<std::string> levellingWarnings(
    const std::vector<crossovers::CrossoverSummary>& summaries);

}  // namespace auvmag::levelling
