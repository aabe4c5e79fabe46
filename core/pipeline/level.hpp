#pragma once
// The levelling step (docs/spec.md §5.5): after processing, the tie-line corrections solved
// from the crossings of the residual tmi_filt − igrf_f − base_var, and anomaly_lev added to
// processed.csv. `auvmag level`, `auvmag run` and the workstation call level().

#include <string>
#include <vector>

#include "gridding/grid.hpp"
#include "levelling/levelling.hpp"
#include "pipeline/crossovers.hpp"
#include "pipeline/settings.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::pipeline {

struct LevelOutcome {
  levelling::LevelResult result;
  CrossoverTable residual;  ///< the crossings solved from, field "residual"
};

/// Levels `survey` and sets its anomaly_lev field (added, or replaced when there is one).
/// Throws what solveLevelling throws; Cancelled on cancel.
LevelOutcome level(processing::ProcessedSurvey& survey, const LevellingSettings& settings,
                   const Progress* progress = nullptr);
/// The same on the survey's crossing geometry found beforehand (shared with the crossovers).
LevelOutcome level(processing::ProcessedSurvey& survey, const LevellingSettings& settings,
                   const crossovers::CrossingGeometry& geometry);

/// The crossover fields with anomaly_lev added when levelling is on and it is not there.
CrossoverSettings withLevelledField(CrossoverSettings fields, const LevellingSettings& settings);

/// The grid micro-levelled along the survey's lines when settings.enabled and
/// settings.micro.enabled, else as it is.
gridding::Grid microLevelGrid(const processing::ProcessedSurvey& survey, gridding::Grid grid,
                              const LevellingSettings& settings,
                              const Progress* progress = nullptr);

/// levelling::levellingWarnings on every table of `crossovers` and, when given, the residual's.
std::vector<std::string> levellingWarnings(const CrossoverOutcome& crossovers,
                                           const LevelOutcome* levelled);

}  // namespace auvmag::pipeline
