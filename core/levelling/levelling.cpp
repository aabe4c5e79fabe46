#include "levelling/levelling.hpp"

#include <cmath>
#include <limits>
#include <ostream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/format.hpp"
#include "common/time.hpp"

namespace auvmag::levelling {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

const char* modelName(LevelModel model) {
  return model == LevelModel::Drift ? "drift" : "constant";
}

LevelModel parseModel(const std::string& name) {
  if (name == "constant") return LevelModel::Constant;
  if (name == "drift") return LevelModel::Drift;
  throw Error("unknown levelling model \"" + name + "\": use constant or drift");
}

std::vector<double> levellingResidual(const processing::ProcessedSurvey& s) {
  const std::vector<double>& filt = s.field("tmi_filt");
  const std::vector<double>& igrf = s.field("igrf_f");
  const std::vector<double>* base = nullptr;
  const std::vector<double>* anomaly = nullptr;
  for (std::size_t k = 0; k < s.field_names.size(); ++k) {
    if (s.field_names[k] == "base_var") base = &s.fields[k];
    if (s.field_names[k] == "anomaly") anomaly = &s.fields[k];
  }
  std::vector<double> residual(s.size(), kNaN);
  for (std::size_t i = 0; i < s.size(); ++i) {
    // A sample cleaning left out of the anomaly stays out of the levelled field.
    if (s.line[i] < 0 || (anomaly && std::isnan((*anomaly)[i]))) continue;
    residual[i] = filt[i] - igrf[i] - (base ? (*base)[i] : 0.0);
  }
  return residual;
}

std::vector<double> profileStartTimes(const processing::ProcessedSurvey& s) {
  std::vector<double> t0(s.line_names.size(), kNaN);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.line[i] < 0) continue;
    double& t = t0[std::size_t(s.line[i])];
    if (std::isnan(t) || s.time_s[i] < t) t = s.time_s[i];
  }
  return t0;
}

std::vector<double> applyLevelling(const processing::ProcessedSurvey& s,
                                   const std::vector<double>& residual, const LevelResult& result) {
  if (residual.size() != s.size() || result.corrections.size() != s.line_names.size())
    throw Error("levelling: the residual or the corrections do not match the survey");
  std::vector<double> out(s.size(), kNaN);
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.line[i] < 0) continue;
    out[i] = residual[i] - result.corrections[std::size_t(s.line[i])].at(s.time_s[i]);
  }
  return out;
}

namespace {

// The residual's crossings from `geometry`, else found on the survey's tracks.
SurveyLevelling levelOn(const processing::ProcessedSurvey& s, const LevelOptions& options,
                        const crossovers::CrossingGeometry* geometry, const Progress* progress) {
  SurveyLevelling out;
  const std::vector<double> residual = levellingResidual(s);
  const crossovers::TrackColumns columns{&s.time_s, &s.lat_deg,    &s.lon_deg,
                                         &s.line,   &s.line_names, &residual};
  out.residual_crossings = geometry ? crossovers::crossingsAt(*geometry, columns, kResidualField)
                                    : crossovers::findCrossovers(columns, kResidualField, progress);
  out.result = solveLevelling(out.residual_crossings, profileStartTimes(s), options);
  out.anomaly_lev_nT = applyLevelling(s, residual, out.result);
  return out;
}

}  // namespace

SurveyLevelling levelSurvey(const processing::ProcessedSurvey& s, const LevelOptions& options,
                            const Progress* progress) {
  return levelOn(s, options, nullptr, progress);
}

SurveyLevelling levelSurvey(const processing::ProcessedSurvey& s, const LevelOptions& options,
                            const crossovers::CrossingGeometry& geometry) {
  return levelOn(s, options, &geometry, nullptr);
}

void writeCorrectionsCsv(const std::string& path, const LevelResult& result) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "line,offset_nT,drift_nT_per_s,t0,crossings\n";
    for (const ProfileCorrection& c : result.corrections) {
      out << c.line << ',' << (c.solved ? formatFixed(c.offset_nT, 6) : "") << ','
          << (c.solved ? formatFixed(c.drift_nT_per_s, 12) : "") << ','
          << (std::isnan(c.t0_s) ? "" : formatIsoTime(c.t0_s, 6)) << ',' << c.crossings << '\n';
    }
  });
}

}  // namespace auvmag::levelling
