#pragma once
// The grid step (docs/spec.md §6): a field of the processed survey gridded in the UTM zone of
// the survey's centre. `auvmag grid`, `auvmag run`, the report's maps and the workstation's
// grid job all call grid().

#include <vector>

#include "gridding/grid.hpp"
#include "pipeline/settings.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::pipeline {

/// Grids `values_nT` (one per sample of `survey`) with the settings' options.
gridding::Grid grid(const processing::ProcessedSurvey& survey, const std::vector<double>& values_nT,
                    const gridding::GridOptions& options, const Progress* progress = nullptr);

/// Grids the field settings.field of `survey`. Throws Error for a field it lacks.
gridding::Grid grid(const processing::ProcessedSurvey& survey, const GridSettings& settings,
                    const Progress* progress = nullptr);

}  // namespace auvmag::pipeline
