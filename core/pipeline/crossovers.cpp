#include "pipeline/crossovers.hpp"

#include "common/progress.hpp"

namespace auvmag::pipeline {

const CrossoverTable* CrossoverOutcome::find(const std::string& field) const {
  for (const auto& t : tables) {
    if (t.result.field == field) return &t;
  }
  return nullptr;
}

std::string CrossoverOutcome::summariesJsonText() const {
  std::vector<crossovers::CrossoverSummary> summaries;
  for (const auto& t : tables) summaries.push_back(t.summary);
  return crossovers::summariesJsonText(summaries);
}

CrossoverTable tabulate(crossovers::CrossoverResult result) {
  CrossoverTable t;
  t.summary = crossovers::summarize(result);
  t.per_profile = crossovers::perProfile(result);
  t.result = std::move(result);
  return t;
}

CrossoverOutcome analyseCrossovers(const processing::ProcessedSurvey& survey,
                                   const CrossoverSettings& settings, const Progress* progress) {
  if (settings.fields.empty()) return {};
  return analyseCrossovers(survey, settings, crossovers::findCrossingGeometry(survey, progress));
}

CrossoverOutcome analyseCrossovers(const processing::ProcessedSurvey& survey,
                                   const CrossoverSettings& settings,
                                   const crossovers::CrossingGeometry& geometry) {
  CrossoverOutcome out;
  for (const std::string& field : settings.fields)
    out.tables.push_back(tabulate(crossovers::crossingsAt(geometry, survey, field)));
  return out;
}

}  // namespace auvmag::pipeline
