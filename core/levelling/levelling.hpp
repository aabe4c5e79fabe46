#pragma once
// Tie-line levelling (docs/spec.md §5.5): from the crossings of two profiles, one correction per
// profile by weighted least squares, as GMT x2sys_solve does (-Ec: a constant; -Et: a constant
// and a linear drift in time, here offset + rate × (t − t0) with t0 the profile's first sample).
// The crossover difference d = value_a − value_b becomes d − (c_a(t_a) − c_b(t_b)) once each
// profile has its correction subtracted; the solver minimises Σ w (d − c_a + c_b)².
//
// The absolute level is free (adding one constant to every offset changes no difference), so
// it is fixed either as x2sys_solve fixes it, the offsets summing to 0, or by holding one named
// profile (offset and drift) at 0. Profiles that no chain of crossings joins to the main group
// (the one of the held profile, else the one with most crossings) are left uncorrected and
// named in a warning. As x2sys_solve, a profile with a single crossing gets no drift.
//
// The levelled field is the residual before the per-profile median, tmi_filt − igrf_f −
// base_var (base_var when processed.csv has it): the median already removed each profile's
// level, so levelling `anomaly` would only undo it. anomaly_lev = residual − correction(t).

#include <cstddef>
#include <string>
#include <vector>

#include "crossovers/crossovers.hpp"
#include "crossovers/statistics.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag::levelling {

enum class LevelModel { Constant, Drift };

/// "constant" / "drift", the names of the CLI, the project file and the corrections CSV.
const char* modelName(LevelModel model);
/// Throws Error naming the models there are.
LevelModel parseModel(const std::string& name);

struct LevelOptions {
  LevelModel model = LevelModel::Constant;
  /// The profile held at 0; empty = the offsets sum to 0 (x2sys_solve).
  std::string hold_profile;
};

struct ProfileCorrection {
  std::string line;
  double offset_nT = 0;
  double drift_nT_per_s = 0;
  double t0_s = 0;  ///< the time the drift is counted from (Unix seconds)
  std::size_t crossings = 0;
  bool solved = false;  ///< false: joined to the main group by no crossing, left uncorrected

  double at(double time_s) const {
    return drift_nT_per_s == 0 ? offset_nT : offset_nT + drift_nT_per_s * (time_s - t0_s);
  }
};

struct LevelResult {
  LevelModel model = LevelModel::Constant;
  std::string hold_profile;
  std::vector<ProfileCorrection> corrections;  ///< one per line_names entry, in that order
  crossovers::CrossoverSummary before, after;  ///< of the crossings solved from, then levelled
  std::vector<std::string> warnings;
};

/// The name of the levelled field's crossover table and of processed.csv's output column.
inline constexpr const char* kResidualField = "residual";
inline constexpr const char* kLevelledField = "anomaly_lev";

/// tmi_filt − igrf_f − base_var per sample (base_var when the survey has it); NaN off profile,
/// where any of them is NaN and where `anomaly` is NaN (samples cleaning left out).
std::vector<double> levellingResidual(const processing::ProcessedSurvey& survey);
/// The time of each profile's first sample (NaN for a profile without samples).
std::vector<double> profileStartTimes(const processing::ProcessedSurvey& survey);

/// Solves for the corrections. t0_s: per line_names entry, the drift's origin. weights: per
/// crossing (empty = all 1). Throws Error for a hold_profile that is not a profile or crosses
/// none, for weights of the wrong length, and for a drift model the crossings cannot
/// determine.
LevelResult solveLevelling(const crossovers::CrossoverResult& crossings,
                           const std::vector<double>& t0_s, const LevelOptions& options,
                           const std::vector<double>& weights = {});

/// The crossings with each profile's correction subtracted from its value.
crossovers::CrossoverResult levelCrossings(const crossovers::CrossoverResult& crossings,
                                           const LevelResult& result);

/// residual − correction of the sample's profile at its time (NaN off profile or where the
/// residual is NaN); corrections parallel to survey.line_names.
std::vector<double> applyLevelling(const processing::ProcessedSurvey& survey,
                                   const std::vector<double>& residual, const LevelResult& result);

/// The whole step on a survey: crossings of the residual, the solve, anomaly_lev.
struct SurveyLevelling {
  crossovers::CrossoverResult residual_crossings;
  LevelResult result;
  std::vector<double> anomaly_lev_nT;
};
SurveyLevelling levelSurvey(const processing::ProcessedSurvey& survey, const LevelOptions& options,
                            const Progress* progress = nullptr);
/// The same on the survey's crossing geometry found beforehand.
SurveyLevelling levelSurvey(const processing::ProcessedSurvey& survey, const LevelOptions& options,
                            const crossovers::CrossingGeometry& geometry);

/// line,offset_nT,drift_nT_per_s,t0,crossings (t0 ISO 8601; uncorrected profiles have empty
/// correction cells), written atomically.
void writeCorrectionsCsv(const std::string& path, const LevelResult& result);

}  // namespace auvmag::levelling
