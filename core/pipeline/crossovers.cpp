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
  CrossoverOutcome out;
  const double n = static_cast<double>(settings.fields.size());
  for (std::size_t i = 0; i < settings.fields.size(); ++i) {
    const Progress part = stageProgress(progress, double(i) / n, double(i + 1) / n);
    out.tables.push_back(tabulate(crossovers::findCrossovers(survey, settings.fields[i], &part)));
  }
  return out;
}

}  // namespace auvmag::pipeline
