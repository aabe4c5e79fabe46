#include "pipeline/transforms.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "common/progress.hpp"

namespace auvmag::pipeline {
namespace {

// Halfway between the first and last sample times (NaN times ignored).
double midTime_s(const processing::ProcessedSurvey& survey) {
  double first = HUGE_VAL, last = -HUGE_VAL;
  for (double t : survey.time_s) {
    if (!std::isfinite(t)) continue;
    first = std::min(first, t);
    last = std::max(last, t);
  }
  if (first > last)
    throw Error("transforms: the RTP needs the survey's time, and no sample has one");
  return 0.5 * (first + last);
}

}  // namespace

std::string transformPath(const std::string& grid_path, transforms::Transform op) {
  const std::filesystem::path grid(grid_path);
  const std::string name = grid.stem().string() + "_" + transforms::transformName(op) + ".tif";
  return (grid.parent_path() / name).string();
}

std::vector<TransformedGrid> transformGrids(const processing::ProcessedSurvey& survey,
                                            const gridding::Grid& grid,
                                            const TransformSettings& settings,
                                            const Progress* progress) {
  transforms::TransformOptions options;
  const auto& ops = settings.ops;
  if (std::find(ops.begin(), ops.end(), transforms::Transform::Rtp) != ops.end()) {
    options.field = transforms::mainFieldDirection(grid, midTime_s(survey));
  }
  std::vector<TransformedGrid> out;
  for (std::size_t i = 0; i < ops.size(); ++i) {
    const double n = static_cast<double>(ops.size());
    const Progress op_progress = stageProgress(progress, i / n, (i + 1) / n);
    out.push_back({ops[i], transforms::transformGrid(grid, ops[i], options, &op_progress)});
  }
  return out;
}

}  // namespace auvmag::pipeline
