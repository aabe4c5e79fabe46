#pragma once
// Crossover statistics: the survey-wide summary of docs/spec.md §5 and, per profile, the table of
// GMT's x2sys_report (n, mean, STD, RMS of the differences a profile takes part in).

#include <cstddef>
#include <string>
#include <vector>

#include "crossovers/crossovers.hpp"

namespace auvmag::crossovers {

struct CrossoverSummary {
  std::string field;
  std::size_t count = 0;
  double std_nT = 0;      ///< sample STD of value_a − value_b (NaN for fewer than 2)
  double max_abs_nT = 0;  ///< NaN when there is no crossing
  double mean_nT = 0;     ///< NaN when there is no crossing
  std::size_t skipped_nan = 0;
};

/// Differences as seen from one profile: value on this profile − value on the other.
struct ProfileCrossoverStats {
  std::string line;
  std::size_t n = 0;
  double mean_nT = 0;
  double std_nT = 0;  ///< sample STD (NaN for fewer than 2)
  double rms_nT = 0;
};

CrossoverSummary summarize(const CrossoverResult& result);
/// One entry per profile with at least one crossing, in line_names order.
std::vector<ProfileCrossoverStats> perProfile(const CrossoverResult& result);

/// crossovers.csv (docs/spec.md §5), written atomically; times ISO 8601 to the microsecond.
void writeCrossoversCsv(const std::string& path, const CrossoverResult& result);
/// The docs/spec.md §5 summary JSON (plus "skipped_nan"); NaN statistics are written as null.
void writeSummaryJson(const std::string& path, const CrossoverSummary& summary);
/// A JSON list of those summaries, one per field (`auvmag run`'s crossovers_summary.json).
std::string summariesJsonText(const std::vector<CrossoverSummary>& summaries);
/// line,n,mean_nT,std_nT,rms_nT (empty cell for NaN), written atomically.
void writePerProfileCsv(const std::string& path, const std::vector<ProfileCrossoverStats>& stats);

}  // namespace auvmag::crossovers
