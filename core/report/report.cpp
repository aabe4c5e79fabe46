#include "report/report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "common/progress.hpp"
#include "common/statistics.hpp"
#include "gridding/utm.hpp"
#include "pipeline/grid.hpp"
#include "project/run.hpp"

namespace auvmag::report {

FomSeries fomTableRow(const project::RunReport& run, std::size_t index) {
  FomSeries s;
  s.interval = run.calibration.foms[index];
  s.quality = run.calibration.quality[index];
  if (index < run.calibration.params.foms.size()) s.record = run.calibration.params.foms[index];
  const calibration::ResidualStats& stats = run.calibration.result.final_stats[index];
  s.heading_effect_raw_nT = stats.heading_effect_raw_nT;
  s.heading_effect_cal_nT = stats.heading_effect_cal_nT;
  return s;
}

namespace {

namespace fs = std::filesystem;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double valueAt(const std::vector<double>& channel, std::size_t i) {
  return channel.empty() ? kNaN : channel[i];
}

FomSeries fomSeries(const project::RunReport& run, const calibration::Olsen9& params,
                    std::size_t index, const gridding::UtmZone* zone) {
  const io::DiveLog& log = run.log.fom_samples;
  FomSeries s = fomTableRow(run, index);
  const auto first = std::lower_bound(log.time_s.begin(), log.time_s.end(), s.interval.start_s);
  const auto last = std::upper_bound(first, log.time_s.end(), s.interval.end_s);
  double east0_m = kNaN, north0_m = kNaN;
  for (auto it = first; it != last; ++it) {
    const auto i = static_cast<std::size_t>(it - log.time_s.begin());
    s.time_s.push_back(log.time_s[i]);
    double east_m = kNaN, north_m = kNaN;
    const double lat = valueAt(log.lat_deg, i), lon = valueAt(log.lon_deg, i);
    if (zone && std::isfinite(lat) && std::isfinite(lon)) {
      gridding::toUtm(*zone, lat, lon, east_m, north_m);
      if (!std::isfinite(east0_m)) {
        east0_m = east_m;
        north0_m = north_m;
      }
    }
    s.east_m.push_back(east_m - east0_m);
    s.north_m.push_back(north_m - north0_m);
    s.heading_deg.push_back(valueAt(log.heading_deg, i));
    s.pitch_deg.push_back(valueAt(log.pitch_deg, i));
    s.roll_deg.push_back(valueAt(log.roll_deg, i));
  }
  const calibration::FitSamples& samples = run.calibration.samples[index];
  for (std::size_t k = 0; k < samples.size(); ++k) {
    s.residual_time_s.push_back(samples.time_s.empty() ? kNaN : samples.time_s[k]);
    s.residual_raw_nT.push_back(samples.h_mes_nT[k].norm() - samples.f_ref_nT[k]);
    s.residual_cal_nT.push_back(params.calibratedTotal(samples.h_mes_nT[k]) - samples.f_ref_nT[k]);
  }
  return s;
}

void flatten(const nlohmann::ordered_json& j, const std::string& key,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (j.is_object()) {
    for (const auto& item : j.items()) {
      flatten(item.value(), key.empty() ? item.key() : key + "." + item.key(), out);
    }
    return;
  }
  if (j.is_array()) {
    const bool scalars = std::none_of(j.begin(), j.end(),
                                      [](const auto& v) { return v.is_object() || v.is_array(); });
    if (!scalars) {
      for (std::size_t i = 0; i < j.size(); ++i) flatten(j[i], key + "." + std::to_string(i), out);
      return;
    }
    std::string joined = "[";
    for (std::size_t i = 0; i < j.size(); ++i) joined += (i ? ", " : "") + j[i].dump();
    out.emplace_back(key, joined + "]");
    return;
  }
  out.emplace_back(key, j.dump());
}

class WarningList {
 public:
  void add(WarningSource source, const std::vector<std::string>& texts, int fom = 0) {
    for (const auto& t : texts) {
      if (seen_.insert(t).second) list_.push_back({source, fom, t});
    }
  }
  std::vector<Warning> take() { return std::move(list_); }

 private:
  std::set<std::string> seen_;
  std::vector<Warning> list_;
};

}  // namespace

std::vector<std::pair<std::string, std::string>> flattenJson(const std::string& json_text) {
  std::vector<std::pair<std::string, std::string>> out;
  flatten(nlohmann::ordered_json::parse(json_text), "", out);
  return out;
}

std::pair<double, double> quantileRange(const std::vector<const gridding::Grid*>& grids, double lo,
                                        double hi) {
  std::vector<double> v;
  for (const gridding::Grid* g : grids) {
    std::copy_if(g->values.begin(), g->values.end(), std::back_inserter(v),
                 [](double x) { return std::isfinite(x); });
  }
  if (v.empty()) return {kNaN, kNaN};
  return {quantile(v, lo), quantile(std::move(v), hi)};
}

namespace {

// Title-page facts: the survey's name, its logs, time span and bounding box.
void describeSurvey(const project::Project& p, const project::LogSummary& log, ReportData& r) {
  r.software_version = AUVMAG_VERSION;
  r.project_path = p.path;
  const fs::path project_file(p.path);
  r.survey_name = p.survey.name.empty() ? project_file.stem().string() : p.survey.name;
  if (p.survey.name.empty() && r.survey_name == "project") {
    const std::string folder = fs::absolute(project_file).parent_path().filename().string();
    if (!folder.empty()) r.survey_name = folder;
  }
  r.log_files = log.report.files;
  r.samples = log.samples;
  r.start_s = log.start_s;
  r.end_s = log.end_s;
  r.lat_min_deg = log.lat_min_deg;
  r.lat_max_deg = log.lat_max_deg;
  r.lon_min_deg = log.lon_min_deg;
  r.lon_max_deg = log.lon_max_deg;
  r.settings = flattenJson(project::projectJsonText(p, p.path));
  // The FoMs' numbers are the workstation's names for them, not a setting of the run.
  const std::string fom_ids = "calibration.fom_ids.";
  r.settings.erase(std::remove_if(r.settings.begin(), r.settings.end(),
                                  [&](const auto& s) { return s.first.rfind(fom_ids, 0) == 0; }),
                   r.settings.end());
  r.project = p;
}

// Raw and calibrated maps on the same options and extent rule, their shared colour range, and
// the targets in their zone. The calibrated map is the run's own grid when it is the anomaly's.
void gridMaps(const project::Project& p, project::RunReport& run,
              const std::vector<io::Target>& targets, const Progress* progress, ReportData& r) {
  const processing::ProcessedSurvey& survey = run.processing.processed.survey;
  const gridding::GridOptions& grid_options = p.grid.options;
  const auto gridStage = [&](double from, double to) {
    return Progress([progress, from, to](double f, const std::string&) {
      if (progress) progress->update(from + f * (to - from), "gridding the anomaly maps");
    });
  };
  const Progress raw_progress = gridStage(0.82, 0.98);
  r.raw_map = {"tmi_raw - igrf_f, levelled",
               pipeline::grid(survey, run.processing.anomaly_raw_nT, grid_options, &raw_progress)};
  if (p.grid.field == "anomaly") {
    r.calibrated_map = {"anomaly", std::move(run.grid)};
  } else {
    const Progress cal_progress = gridStage(0.98, 0.99);
    r.calibrated_map = {
        "anomaly", pipeline::grid(survey, survey.field("anomaly"), grid_options, &cal_progress)};
    r.product_map = {p.grid.field, std::move(run.grid)};
    std::tie(r.product_lo_nT, r.product_hi_nT) = quantileRange({&r.product_map.grid}, 0.02, 0.98);
  }
  std::tie(r.colour_lo_nT, r.colour_hi_nT) =
      quantileRange({&r.raw_map.grid, &r.calibrated_map.grid}, 0.02, 0.98);

  const gridding::UtmZone map_zone{r.calibrated_map.grid.utm_zone, r.calibrated_map.grid.northern};
  for (const io::Target& t : targets) {
    MapTarget m{t, 0, 0};
    gridding::toUtm(map_zone, t.lat_deg, t.lon_deg, m.east_m, m.north_m);
    r.targets.push_back(std::move(m));
  }
}

}  // namespace

std::vector<Warning> runWarnings(const project::RunReport& run) {
  WarningList warnings;
  warnings.add(WarningSource::Log, run.log.report.warnings);
  warnings.add(WarningSource::Calibration, run.calibration.params.warnings);
  for (std::size_t i = 0; i < run.calibration.result.per_fom.size(); ++i) {
    warnings.add(WarningSource::Fom, run.calibration.result.per_fom[i].fit.warnings,
                 static_cast<int>(i + 1));
  }
  warnings.add(WarningSource::Processing, run.processing.processed.report.warnings);
  warnings.add(WarningSource::Crossovers, run.levelling_warnings);
  if (run.targets) warnings.add(WarningSource::Targets, run.targets->warnings);
  for (const pipeline::CrossoverTable& table : run.crossovers.tables) {
    if (table.summary.skipped_nan > 0) {
      warnings.add(WarningSource::Crossovers, {skippedCrossingsWarning(table.summary)});
    }
  }
  return warnings.take();
}

std::string skippedCrossingsWarning(const crossovers::CrossoverSummary& summary) {
  return std::to_string(summary.skipped_nan) + " crossings of " + summary.field +
         " left out: the field is empty (NaN) there";
}

ReportData buildReport(const project::Project& p, const Progress* progress) {
  // The chain takes most of the time; the raw-anomaly grid is the one extra stage.
  const Progress run_progress([progress](double f, const std::string& stage) {
    // runProject's own "done" is not the end of the report's work.
    if (progress) progress->update(0.8 * f, stage == "done" ? "gridding the anomaly maps" : stage);
  });
  // A bad targets file is refused before the long work.
  const std::vector<io::Target> targets =
      p.targets.empty() ? std::vector<io::Target>{} : io::readTargetsCsv(p.targets);
  project::RunReport run = project::runProject(p, &run_progress);

  ReportData r;
  describeSurvey(p, run.log, r);
  r.params = run.calibration.params;
  const gridding::UtmZone zone{run.grid.utm_zone, run.grid.northern};
  for (std::size_t i = 0; i < run.calibration.foms.size(); ++i) {
    r.foms.push_back(fomSeries(run, r.params.params, i, run.log.has_position ? &zone : nullptr));
  }
  r.processing = run.processing.processed.report;
  r.calibration = run.calibration.result;
  for (const pipeline::CrossoverTable& table : run.crossovers.tables) {
    CrossoverField x;
    x.field = table.result.field;
    x.summary = table.summary;
    for (const auto& c : table.result.crossings) x.differences_nT.push_back(c.difference());
    r.crossovers.push_back(std::move(x));
  }
  gridMaps(p, run, targets, progress, r);
  if (run.targets) {
    const AnomalyMap& delivered = r.product_map.grid.cols > 0 ? r.product_map : r.calibrated_map;
    r.target_chapter = targetChapter(*run.targets, run.processing.processed.survey, delivered.grid,
                                     p.target_detection.options.sample_radius_m);
  }
  r.warnings = runWarnings(run);
  r.written = run.written;
  r.inputs = run.manifest.inputs;
  r.products = run.manifest.products;
  if (progress) progress->update(1.0, "report data");
  return r;
}

}  // namespace auvmag::report
