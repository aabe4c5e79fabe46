// The report's target chapter as data (docs/spec.md §12): the targets of targets.csv, and per
// target the grid about it and its samples observed and modelled, so that the client sees what
// each fit rests on.

#include <algorithm>
#include <cmath>
#include <limits>

#include "gridding/utm.hpp"
#include "report/report.hpp"
#include "targets/target.hpp"

namespace auvmag::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// Between two passes over a target, on the panel's distance axis.
constexpr double kPassGap_m = 2;

// The cells of `grid` within half_m of (east_m, north_m), whole cells.
gridding::Grid crop(const gridding::Grid& grid, double east_m, double north_m, double half_m) {
  gridding::Grid out = grid;
  out.values.clear();
  const auto index = [&](double offset_m) {
    return static_cast<int>(std::floor(offset_m / grid.cell_m));
  };
  const int c0 = std::max(0, index(east_m - half_m - grid.west_m));
  const int c1 = std::min(grid.cols - 1, index(east_m + half_m - grid.west_m));
  const int r0 = std::max(0, index(grid.north_m - (north_m + half_m)));
  const int r1 = std::min(grid.rows - 1, index(grid.north_m - (north_m - half_m)));
  out.cols = std::max(0, c1 - c0 + 1);
  out.rows = std::max(0, r1 - r0 + 1);
  if (out.cols == 0 || out.rows == 0) {
    out.cols = out.rows = 0;
    return out;
  }
  out.west_m = grid.west_m + c0 * grid.cell_m;
  out.north_m = grid.north_m - r0 * grid.cell_m;
  for (int r = r0; r <= r1; ++r)
    for (int c = c0; c <= c1; ++c) out.values.push_back(grid.at(c, r));
  return out;
}

TargetPanel panel(const targets::Target& t, const std::vector<std::size_t>& samples,
                  const std::vector<double>& modelled_nT, const processing::ProcessedSurvey& survey,
                  const std::vector<double>& field, const gridding::Grid& map, double half_m) {
  TargetPanel p;
  p.crop = crop(map, t.easting_m, t.northing_m, half_m);
  const gridding::UtmZone zone{map.utm_zone, map.northern};
  // The model as fitted, through the processing's low-pass as the observed anomaly was.
  const bool fitted = modelled_nT.size() == samples.size();
  double along_m = 0;
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::size_t i = samples[k];
    double east_m = kNaN, north_m = kNaN;
    gridding::toUtm(zone, survey.lat_deg[i], survey.lon_deg[i], east_m, north_m);
    if (k > 0 && i != samples[k - 1] + 1) {
      for (auto* v : {&p.east_m, &p.north_m, &p.along_m, &p.observed_nT, &p.modelled_nT})
        v->push_back(kNaN);
      along_m += kPassGap_m;
    } else if (k > 0) {
      along_m += std::hypot(east_m - p.east_m.back(), north_m - p.north_m.back());
    }
    p.east_m.push_back(east_m);
    p.north_m.push_back(north_m);
    p.along_m.push_back(along_m);
    p.observed_nT.push_back(field[i]);
    p.modelled_nT.push_back(fitted ? modelled_nT[k] : kNaN);
  }
  return p;
}

}  // namespace

TargetChapter targetChapter(const pipeline::TargetOutcome& outcome,
                            const processing::ProcessedSurvey& survey, const gridding::Grid& map,
                            double sample_radius_m) {
  const targets::DetectionResult& d = outcome.detection;
  TargetChapter c;
  c.field = d.field;
  c.noise_nT_per_m = d.noise_nT_per_m;
  c.threshold_nT_per_m = d.threshold_nT_per_m;
  c.targets = d.targets;
  c.known = d.known;
  const std::vector<double>& field = survey.field(d.field);
  // Wide enough to show the samples fitted and the anomaly's flanks.
  const double half_m = 1.25 * sample_radius_m;
  for (std::size_t k = 0; k < d.targets.size(); ++k) {
    const std::vector<std::size_t> none;
    const std::vector<double> no_model;
    c.panels.push_back(panel(d.targets[k], k < d.samples.size() ? d.samples[k] : none,
                             k < d.modelled_nT.size() ? d.modelled_nT[k] : no_model, survey, field,
                             map, half_m));
  }
  return c;
}

}  // namespace auvmag::report
