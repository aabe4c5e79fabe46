#include "levelling/warnings.hpp"

#include <cmath>

#include "common/format.hpp"
#include "levelling/levelling.hpp"

namespace auvmag::levelling {
namespace {

using crossovers::CrossoverSummary;

const CrossoverSummary* find(const std::vector<CrossoverSummary>& all, const std::string& field) {
  for (const CrossoverSummary& s : all)
    if (s.field == field && std::isfinite(s.std_nT)) return &s;
  return nullptr;
}

bool worse(const CrossoverSummary& after, const CrossoverSummary& before) {
  return after.std_nT > kWorseStdRatio * before.std_nT &&
         after.std_nT - before.std_nT > kWorseStdMargin_nT;
}

std::string raised(const std::string& step, const CrossoverSummary& before,
                   const CrossoverSummary& after) {
  return step + " raised the crossover STD from " + formatFixed(before.std_nT, 2) + " to " +
         formatFixed(after.std_nT, 2) + " nT (" + before.field + " → " + after.field + ")";
}

std::string medianWarning(const std::vector<CrossoverSummary>& all) {
  const CrossoverSummary* filt = find(all, "tmi_filt");
  const CrossoverSummary* anomaly = find(all, "anomaly");
  if (!filt || !anomaly || !worse(*anomaly, *filt)) return {};
  std::string text = raised("per-profile median levelling", *filt, *anomaly) +
                     ": the anomaly is wider than the profiles; ";
  const CrossoverSummary* lev = find(all, kLevelledField);
  if (lev && lev->std_nT <= filt->std_nT)
    return text + "grid anomaly_lev (STD " + formatFixed(lev->std_nT, 2) + " nT) or tmi_filt";
  if (lev) return text + "grid tmi_filt";
  return text + "grid anomaly_lev (levelling.model constant) or tmi_filt";
}

std::string tieLineWarning(const std::vector<CrossoverSummary>& all) {
  const CrossoverSummary* lev = find(all, kLevelledField);
  const CrossoverSummary* before = find(all, kResidualField);
  if (!before) before = find(all, "tmi_filt");
  if (!lev || !before || !worse(*lev, *before)) return {};
  const CrossoverSummary* anomaly = find(all, "anomaly");
  const CrossoverSummary* filt = find(all, "tmi_filt");
  const CrossoverSummary* best = filt;
  if (anomaly && (!best || anomaly->std_nT < best->std_nT)) best = anomaly;
  return raised("tie-line levelling", *before, *lev) + ": grid " +
         (best ? best->field : std::string("tmi_filt")) + " instead";
}

}  // namespace

std::vector<std::string> levellingWarnings(const std::vector<CrossoverSummary>& summaries) {
  std::vector<std::string> out;
  for (std::string w : {medianWarning(summaries), tieLineWarning(summaries)})
    if (!w.empty()) out.push_back(std::move(w));
  return out;
}

}  // namespace auvmag::levelling
