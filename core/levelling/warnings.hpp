#pragma once
// The check `auvmag run`, `auvmag level`, the report and the workstation share: a levelling
// step that makes the crossover STD worse than the field it started from does harm (the
// per-profile median over an anomaly wider than the profiles bands the map line by line), so
// it is named with the better field to grid.

#include <string>
#include <vector>

#include "crossovers/statistics.hpp"

namespace auvmag::levelling {

/// Whether `after` (a levelling step's field) has a crossover STD above `before` (the field it
/// started from) by more than the sampling of the crossings explains: the STD of n normal
/// differences is known to a relative 1/√(2(n − 1)), and a rise beyond twice that (26 % for 30
/// crossings, 7.5 % for 360) is the step's doing. Fewer than 3 crossings decide nothing.
bool worse(const crossovers::CrossoverSummary& after, const crossovers::CrossoverSummary& before);

/// One warning per step that raised the STD: the per-profile median (`anomaly` against
/// `tmi_filt`) and the tie-line levelling (`anomaly_lev` against `residual`, else
/// `tmi_filt`), each naming the field with the lowest STD among the others. Fields absent from
/// `summaries` are not checked; no warning when nothing got worse.
std::vector<std::string> levellingWarnings(
    const std::vector<crossovers::CrossoverSummary>& summaries);

}  // namespace auvmag::levelling
