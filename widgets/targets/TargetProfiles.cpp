#include "targets/TargetProfiles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace auvmag::widgets {
namespace {

// One profile's samples: distances along the track, zero at the closest approach.
TargetProfile profileOf(const processing::ProcessedSurvey& survey, const std::vector<double>& field,
                        const std::vector<std::size_t>& samples,
                        const std::vector<double>& modelled_nT, const targets::Target& target,
                        const gridding::UtmZone& zone) {
  TargetProfile p;
  p.samples = samples;
  std::vector<double> east(samples.size()), north(samples.size());
  double along = 0;
  std::size_t closest = 0;
  p.closest_m = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::size_t i = samples[k];
    gridding::toUtm(zone, survey.lat_deg[i], survey.lon_deg[i], east[k], north[k]);
    if (k > 0) along += std::hypot(east[k] - east[k - 1], north[k] - north[k - 1]);
    p.distance_m.push_back(along);
    p.observed_nT.push_back(field[i]);
    const double d = std::hypot(east[k] - target.easting_m, north[k] - target.northing_m);
    if (d < p.closest_m) {
      p.closest_m = d;
      closest = k;
    }
    if (!modelled_nT.empty()) p.modelled_nT.push_back(modelled_nT[k]);
  }
  const double zero = p.distance_m.empty() ? 0 : p.distance_m[closest];
  for (double& d : p.distance_m) d -= zero;
  return p;
}

}  // namespace

std::vector<TargetProfile> targetProfiles(const processing::ProcessedSurvey& survey,
                                          const std::string& field,
                                          const std::vector<std::size_t>& samples,
                                          const std::vector<double>& modelled_nT,
                                          const targets::Target& target,
                                          const gridding::UtmZone& zone, std::size_t max_lines) {
  const bool modelled = modelled_nT.size() == samples.size();
  const std::vector<double>& values = survey.field(field);
  // A line crossed twice (a tie line over the target, say) gives two passes: split where the
  // samples stop being consecutive as well as where the line changes.
  std::vector<std::vector<std::size_t>> runs;
  std::vector<std::vector<double>> run_models;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::size_t i = samples[k];
    const bool breaks = k == 0 || survey.line[i] != survey.line[samples[k - 1]] ||
                        survey.time_s[i] - survey.time_s[samples[k - 1]] > 2.0;
    if (breaks) runs.emplace_back(), run_models.emplace_back();
    runs.back().push_back(i);
    if (modelled) run_models.back().push_back(modelled_nT[k]);
  }
  std::vector<TargetProfile> profiles;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::vector<std::size_t>& run = runs[r];
    if (run.size() < 2) continue;
    TargetProfile p = profileOf(survey, values, run, run_models[r], target, zone);
    const std::int32_t line = survey.line[run.front()];
    if (line >= 0 && static_cast<std::size_t>(line) < survey.line_names.size())
      p.line = survey.line_names[static_cast<std::size_t>(line)];
    profiles.push_back(std::move(p));
  }
  std::stable_sort(
      profiles.begin(), profiles.end(),
      [](const TargetProfile& a, const TargetProfile& b) { return a.closest_m < b.closest_m; });
  if (profiles.size() > max_lines) profiles.resize(max_lines);
  return profiles;
}

}  // namespace auvmag::widgets
