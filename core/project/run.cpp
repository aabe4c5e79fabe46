#include "project/run.hpp"

#include <filesystem>
#include <system_error>
#include <utility>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/progress.hpp"
#include "export/geotiff.hpp"
#include "levelling/levelling.hpp"
#include "pipeline/grid.hpp"
#include "processing/processed_csv.hpp"
#include "project/manifest.hpp"
#include "targets/target.hpp"

namespace auvmag::project {
namespace {

void writeText(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& o) { o << text; });
}

void writeGridProducts(const Project& p, RunReport& report, const Progress* progress) {
  if (!p.outputs.grid.empty()) {
    exporting::GeoTiffOptions tiff;
    tiff.band_description = p.grid.field;
    exporting::writeGeoTiff(p.outputs.grid, report.grid, tiff);
    report.written.push_back(p.outputs.grid);
  }
  if (!p.outputs.geopackage.empty()) {
    if (progress) progress->update(0.95, "writing GeoPackage");
    const auto rows = crossoverRecords(report.grid_field_crossings);
    exporting::GeoPackageOptions gpkg;
    gpkg.epsg = report.grid.epsg();
    gpkg.cleaning = &p.processing.options.cleaning;
    gpkg.cleaning_report = &report.processing.processed.report.cleaning;
    if (report.targets) {
      gpkg.targets = &report.targets->detection.targets;
      gpkg.targets_zone = {report.grid.utm_zone, report.grid.northern};
    }
    exporting::writeGeoPackage(p.outputs.geopackage, report.processing.processed.survey, &rows,
                               gpkg);
    report.written.push_back(p.outputs.geopackage);
  }
  if (p.outputs.grid.empty()) return;
  const Progress transform_progress = stageProgress(progress, 0.97, 1.0);
  report.transforms = pipeline::transformGrids(report.processing.processed.survey, report.grid,
                                               p.transforms, &transform_progress);
  for (const pipeline::TransformedGrid& t : report.transforms) {
    const std::string path = pipeline::transformPath(p.outputs.grid, t.op);
    exporting::writeGeoTiff(path, t.grid,
                            {transforms::transformName(t.op), transforms::transformUnits(t.op)});
    report.written.push_back(path);
  }
}

}  // namespace

std::vector<exporting::CrossoverRecord> crossoverRecords(const crossovers::CrossoverResult& r) {
  std::vector<exporting::CrossoverRecord> out;
  out.reserve(r.crossings.size());
  for (const auto& c : r.crossings) {
    out.push_back({c.time_a_s, c.time_b_s, r.line_names[c.line_a], r.line_names[c.line_b],
                   c.lat_deg, c.lon_deg, c.value_a, c.value_b, c.difference()});
  }
  return out;
}

namespace {

// On the product grid when it is of the field inverted, else on that field gridded alike.
void detectTargets(const Project& p, RunReport& report, const Progress* progress) {
  if (!p.target_detection.enabled) return;
  const processing::ProcessedSurvey& survey = report.processing.processed.survey;
  const std::string field = pipeline::detectionField(survey, p.target_detection);
  const Progress detect_progress = stageProgress(progress, 0.9, 0.95);
  if (progress) progress->update(0.9, "detecting targets");
  const std::vector<io::Target> known =
      p.targets.empty() ? std::vector<io::Target>{} : io::readTargetsCsv(p.targets);
  const gridding::Grid own =
      field == p.grid.field ? gridding::Grid{}
                            : pipeline::grid(survey, {field, p.grid.options}, &detect_progress);
  report.targets = pipeline::detect(survey, field == p.grid.field ? report.grid : own,
                                    p.target_detection, p.processing, known, &detect_progress);
  report.warnings.insert(report.warnings.end(), report.targets->warnings.begin(),
                         report.targets->warnings.end());
  if (!p.outputs.targets.empty()) {
    targets::writeTargetList(p.outputs.targets, report.targets->detection.targets);
    report.written.push_back(p.outputs.targets);
  }
}

void levelSurvey(const Project& p, RunReport& report, const Progress* progress) {
  if (!p.levelling.enabled) return;
  if (progress) progress->update(0.6, "levelling");
  report.levelling = pipeline::level(report.processing.processed.survey, p.levelling);
  report.levelling_warnings = report.levelling->result.warnings;
  if (!p.outputs.corrections.empty()) {
    levelling::writeCorrectionsCsv(p.outputs.corrections, report.levelling->result);
    report.written.push_back(p.outputs.corrections);
  }
}

// The log is returned for processing to take: the run keeps only its summary.
io::DiveLog readAndCalibrate(const Project& p, const pipeline::CalibrationOutcome* given,
                             RunReport& report, const Progress* progress) {
  const Progress read_progress = stageProgress(progress, 0.0, 0.25);
  io::DiveLog log = io::readDiveLog(p.logs, p.read, &read_progress);
  report.warnings = log.report.warnings;

  if (progress) progress->update(0.25, "calibrating");
  report.calibration = given ? *given : pipeline::calibrate(log, p.calibration, progress);
  pipeline::requireAcceptable(report.calibration, p.calibration,
                              "set \"accept_failed\": true in " + p.path + "'s calibration");
  if (!p.outputs.params.empty()) {
    writeText(p.outputs.params, report.calibration.params_json_text);
    report.written.push_back(p.outputs.params);
  }
  report.log = summarizeLog(log, report.calibration.foms);
  return log;
}

void runChain(const Project& p, const pipeline::CalibrationOutcome* given, RunReport& report,
              const Progress* progress) {
  io::DiveLog log = readAndCalibrate(p, given, report, progress);
  const Progress process_progress = stageProgress(progress, 0.35, 0.6);
  report.processing =
      pipeline::process(std::move(log), report.calibration.params, p.processing, &process_progress);
  std::vector<double>().swap(report.processing.cleaned_nT);
  processing::ProcessedSurvey& survey = report.processing.processed.survey;
  const auto& process_warnings = report.processing.processed.report.warnings;
  report.warnings.insert(report.warnings.end(), process_warnings.begin(), process_warnings.end());
  levelSurvey(p, report, progress);
  if (!p.outputs.processed.empty()) {
    if (progress) progress->update(0.6, "writing processed.csv");
    processing::writeProcessedCsv(p.outputs.processed, survey);
    report.written.push_back(p.outputs.processed);
  }

  const Progress crossover_progress = stageProgress(progress, 0.6, 0.7);
  report.crossovers = pipeline::analyseCrossovers(
      survey, pipeline::withLevelledField(p.crossovers, p.levelling), &crossover_progress);
  for (std::string& w : pipeline::levellingWarnings(
           report.crossovers, report.levelling ? &*report.levelling : nullptr))
    report.levelling_warnings.push_back(std::move(w));
  report.warnings.insert(report.warnings.end(), report.levelling_warnings.begin(),
                         report.levelling_warnings.end());
  const pipeline::CrossoverTable* grid_table = report.crossovers.find(p.grid.field);
  report.grid_field_crossings =
      grid_table ? grid_table->result : crossovers::findCrossovers(survey, p.grid.field);
  if (!p.outputs.crossovers.empty()) {
    crossovers::writeCrossoversCsv(p.outputs.crossovers, report.grid_field_crossings);
    report.written.push_back(p.outputs.crossovers);
  }
  if (!p.outputs.crossovers_summary.empty()) {
    writeText(p.outputs.crossovers_summary, report.crossovers.summariesJsonText());
    report.written.push_back(p.outputs.crossovers_summary);
  }

  const Progress grid_progress = stageProgress(progress, 0.7, 0.9);
  report.grid =
      pipeline::microLevelGrid(survey, pipeline::grid(survey, p.grid, &grid_progress), p.levelling);
  detectTargets(p, report, progress);
  writeGridProducts(p, report, progress);
  if (progress) progress->update(1.0, "done");
}

// The manifest of a run that stopped: its status and the products already written. Failing
// to write it must not hide why the run stopped; run.json then still says "running".
void recordStop(const Project& p, RunManifest& manifest, const RunReport& report,
                const std::string& status, const std::string& error) noexcept {
  try {
    manifest.status = status;
    manifest.error = error;
    manifest.finished_utc = utcNow();
    for (const auto& f : report.written) manifest.products.push_back(describeProduct(p, f));
    writeManifest(p, manifest);
  } catch (...) {
  }
}

}  // namespace

namespace {

RunReport runWith(const Project& p, const pipeline::CalibrationOutcome* given,
                  const std::vector<NamedPath>& fitted_on, const Progress* progress) {
  if (!given) pipeline::requireFoms(p.calibration, p.path);
  requireDistinctPaths(projectInputs(p), projectOutputs(p));
  std::error_code ec;
  std::filesystem::create_directories(p.outputs.dir, ec);
  if (ec) throw Error("cannot create the output folder " + p.outputs.dir + ": " + ec.message());

  // Before any product is replaced: a reader of run.json never takes a mix for one run.
  RunManifest manifest{"running", utcNow(), "", "", describeInputs(p, fitted_on), {}, {}, {}};
  writeManifest(p, manifest);
  RunReport report;
  try {
    runChain(p, given, report, progress);
  } catch (const Cancelled&) {
    recordStop(p, manifest, report, "cancelled", "");
    throw;
  } catch (const std::exception& e) {
    recordStop(p, manifest, report, "failed", e.what());
    throw;
  }
  for (const auto& f : report.written) manifest.products.push_back(describeProduct(p, f));
  FileDigests digests;
  const std::filesystem::path folder = std::filesystem::absolute(p.path).parent_path();
  for (const ManifestFile& f : manifest.inputs)
    digests[(folder / f.path).lexically_normal().string()] = f.sha256;
  const ProjectStamps stamps = stampProject(p, digests);
  for (Step step : kSteps) manifest.steps.push_back(recordStep(p, stamps, step));
  const cleaning::CleaningSettings& cleaning = p.processing.options.cleaning;
  if (!cleaning.empty() || !cleaning.kept_spikes_s.empty())
    manifest.cleaning = cleaningCounts(report.processing.processed.report.cleaning);
  manifest.status = "complete";
  manifest.finished_utc = utcNow();
  // Last, so that "complete" is never said of products still to come.
  writeManifest(p, manifest);
  report.manifest = manifest;
  return report;
}

}  // namespace

RunReport runProject(const Project& p, const Progress* progress) {
  return runWith(p, nullptr, {}, progress);
}

RunReport runProjectCalibrated(const Project& p, const pipeline::CalibrationOutcome& calibration,
                               const std::vector<NamedPath>& fitted_on, const Progress* progress) {
  return runWith(p, &calibration, fitted_on, progress);
}

}  // namespace auvmag::project
