#pragma once
// The grid step's transforms (project.json "transforms", docs/spec.md §6.4): each op of the
// settings applied to the product grid, for `auvmag run` to write beside it.

#include <string>
#include <vector>

#include "gridding/grid.hpp"
#include "pipeline/settings.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::pipeline {

/// "<folder>/<stem>_<op>.tif", the file of one transform of the grid saved at grid_path:
/// out/anomaly_lev.tif → out/anomaly_lev_rtp.tif.
std::string transformPath(const std::string& grid_path, transforms::Transform op);

struct TransformedGrid {
  transforms::Transform op;
  gridding::Grid grid;
};

/// Each of settings.ops applied to `grid`, in that order. The RTP's main field is the IGRF's
/// at the grid's centre at the survey's mid time. Throws Error as transformGrid does (an RTP
/// below its minimum inclination, a survey without a time).
std::vector<TransformedGrid> transformGrids(const processing::ProcessedSurvey& survey,
                                            const gridding::Grid& grid,
                                            const TransformSettings& settings,
                                            const Progress* progress = nullptr);

}  // namespace auvmag::pipeline
