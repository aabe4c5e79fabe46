#include "pipeline/level.hpp"

#include <algorithm>

#include "common/progress.hpp"
#include "levelling/micro.hpp"
#include "levelling/warnings.hpp"

namespace auvmag::pipeline {

namespace {

LevelOutcome adopt(processing::ProcessedSurvey& survey, levelling::SurveyLevelling lev) {
  const auto it =
      std::find(survey.field_names.begin(), survey.field_names.end(), levelling::kLevelledField);
  if (it == survey.field_names.end()) {
    survey.field_names.push_back(levelling::kLevelledField);
    survey.fields.push_back(std::move(lev.anomaly_lev_nT));
  } else {
    survey.fields[std::size_t(it - survey.field_names.begin())] = std::move(lev.anomaly_lev_nT);
  }
  LevelOutcome out;
  out.result = std::move(lev.result);
  out.residual = tabulate(std::move(lev.residual_crossings));
  return out;
}

}  // namespace

LevelOutcome level(processing::ProcessedSurvey& survey, const LevellingSettings& settings,
                   const Progress* progress) {
  return adopt(survey, levelling::levelSurvey(survey, settings.options, progress));
}

LevelOutcome level(processing::ProcessedSurvey& survey, const LevellingSettings& settings,
                   const crossovers::CrossingGeometry& geometry) {
  return adopt(survey, levelling::levelSurvey(survey, settings.options, geometry));
}

CrossoverSettings withLevelledField(CrossoverSettings fields, const LevellingSettings& settings) {
  std::vector<std::string>& f = fields.fields;
  if (settings.enabled && std::find(f.begin(), f.end(), levelling::kLevelledField) == f.end())
    f.push_back(levelling::kLevelledField);
  return fields;
}

gridding::Grid microLevelGrid(const processing::ProcessedSurvey& survey, gridding::Grid grid,
                              const LevellingSettings& settings, const Progress* progress) {
  if (!settings.enabled || !settings.micro.enabled) return grid;
  const double azimuth_deg = levelling::lineAzimuthDeg(survey, {grid.utm_zone, grid.northern});
  return levelling::microLevel(grid, azimuth_deg, settings.micro, progress);
}

std::vector<std::string> levellingWarnings(const CrossoverOutcome& crossovers,
                                           const LevelOutcome* levelled) {
  std::vector<crossovers::CrossoverSummary> summaries;
  for (const CrossoverTable& t : crossovers.tables) summaries.push_back(t.summary);
  if (levelled) summaries.push_back(levelled->residual.summary);
  return levelling::levellingWarnings(summaries);
}

}  // namespace auvmag::pipeline
