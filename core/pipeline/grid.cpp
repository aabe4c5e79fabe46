#include "pipeline/grid.hpp"

#include "gridding/interpolate.hpp"

namespace auvmag::pipeline {

gridding::Grid grid(const processing::ProcessedSurvey& survey, const std::vector<double>& values_nT,
                    const gridding::GridOptions& options, const Progress* progress) {
  return gridding::gridGeographic(survey.lat_deg, survey.lon_deg, values_nT, options, progress);
}

gridding::Grid grid(const processing::ProcessedSurvey& survey, const GridSettings& settings,
                    const Progress* progress) {
  return grid(survey, survey.field(settings.field), settings.options, progress);
}

}  // namespace auvmag::pipeline
