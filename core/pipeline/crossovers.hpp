#pragma once
// The crossover step (docs/spec.md §5): every crossing of two profiles for each field of the
// settings, with the survey-wide summary and the per-profile table of each. `auvmag
// crossovers`, `auvmag run`, the report (Table 2 and its histograms) and the workstation's
// review table all read the same CrossoverOutcome.

#include <string>
#include <vector>

#include "crossovers/crossovers.hpp"
#include "crossovers/statistics.hpp"
#include "pipeline/settings.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::pipeline {

struct CrossoverTable {
  crossovers::CrossoverResult result;
  crossovers::CrossoverSummary summary;
  std::vector<crossovers::ProfileCrossoverStats> per_profile;
};

struct CrossoverOutcome {
  std::vector<CrossoverTable> tables;  ///< one per settings.fields entry, in that order

  /// The table of `field`, or nullptr when it was not compared.
  const CrossoverTable* find(const std::string& field) const;
  /// crossovers_summary.json: the summary of every table.
  std::string summariesJsonText() const;
};

/// The summary and per-profile table of one field's crossings.
CrossoverTable tabulate(crossovers::CrossoverResult result);

/// Throws Error for a field processed.csv lacks; Cancelled on cancel. The fields share one
/// crossing geometry (crossovers::findCrossingGeometry).
CrossoverOutcome analyseCrossovers(const processing::ProcessedSurvey& survey,
                                   const CrossoverSettings& settings,
                                   const Progress* progress = nullptr);
/// The same on the survey's geometry found beforehand (shared with the levelling).
CrossoverOutcome analyseCrossovers(const processing::ProcessedSurvey& survey,
                                   const CrossoverSettings& settings,
                                   const crossovers::CrossingGeometry& geometry);

}  // namespace auvmag::pipeline
