#include "SurveyProducts.hpp"

#include <filesystem>
#include <ostream>
#include <vector>

#include "SurveyDocument.hpp"
#include "common/atomic_file.hpp"
#include "crossovers/statistics.hpp"
#include "export/geopackage.hpp"
#include "export/geotiff.hpp"
#include "levelling/levelling.hpp"
#include "processing/processed_csv.hpp"
#include "project/run.hpp"

namespace auvmag::workstation::products {

void writeGeoTiff(const SurveyDocument& document, const std::string& path) {
  exporting::GeoTiffOptions options;
  options.band_description = document.gridField().toStdString();
  exporting::writeGeoTiff(path, *document.grid(), options);
}

namespace {

// Each mask's stretches of track: processing's own, or, for a processed.csv reopened (which
// holds the flags only), the masks again on its positions (the lag already applied there)
// with the log's other channels, sample for sample (altitude, which processed.csv lacks, not
// shifted by a lag).
cleaning::CleaningReport maskedStretches(const SurveyDocument& document) {
  const ProcessOutcome& processed = *document.processed();
  cleaning::CleaningReport report = processed.processed.report.cleaning;
  if (report.mask_runs.size() == processed.cleaning.masks.size() || !document.log()) return report;
  const processing::ProcessedSurvey& s = processed.processed.survey;
  io::DiveLog nav = *document.log();
  if (nav.size() != s.size()) return report;
  nav.lat_deg = s.lat_deg;
  nav.lon_deg = s.lon_deg;
  nav.depth_m = s.depth_m;
  cleaning::recordMasks(processed.cleaning.masks, nav,
                        {{"tmi_raw", &s.field("tmi_raw")}, {"tmi_cal", &s.field("tmi_cal")}},
                        report);
  return report;
}

}  // namespace

void writeGeoPackage(const SurveyDocument& document, const std::string& path) {
  const auto& processed = document.processed();
  std::vector<exporting::CrossoverRecord> records;
  if (const auto* table = processed->crossovers.find(document.settings().grid.field))
    records = project::crossoverRecords(table->result);
  exporting::GeoPackageOptions options;
  if (document.grid()) options.epsg = document.grid()->epsg();
  const cleaning::CleaningReport masks = maskedStretches(document);
  options.cleaning = &processed->cleaning;
  options.cleaning_report = &masks;
  exporting::writeGeoPackage(path, processed->processed.survey, &records, options);
}

void writeProcessedCsv(const SurveyDocument& document, const std::string& path) {
  processing::writeProcessedCsv(path, document.processed()->processed.survey);
}

void writeParams(const SurveyDocument& document, const std::string& path) {
  const std::string& text = document.calibration()->params_json_text;
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

namespace {

void writeCrossovers(const SurveyDocument& document, const project::Project& p) {
  const pipeline::CrossoverOutcome& outcome = document.processed()->crossovers;
  if (!p.outputs.crossovers.empty()) {
    const pipeline::CrossoverTable* table = outcome.find(p.grid.field);
    crossovers::writeCrossoversCsv(
        p.outputs.crossovers,
        table ? table->result
              : crossovers::findCrossovers(document.processed()->processed.survey, p.grid.field));
  }
  if (!p.outputs.crossovers_summary.empty()) {
    const std::string text = outcome.summariesJsonText();
    writeFileAtomically(p.outputs.crossovers_summary, [&](std::ostream& out) { out << text; });
  }
}

}  // namespace

void writeStepProducts(const SurveyDocument& document, const project::Project& p,
                       project::Step step) {
  std::filesystem::create_directories(p.outputs.dir);
  const auto write = [](const std::string& path,
                        void (*writer)(const SurveyDocument&, const std::string&),
                        const SurveyDocument& d) {
    if (!path.empty()) writer(d, path);
  };
  switch (step) {
    case project::Step::Calibration:
      write(p.outputs.params, writeParams, document);
      break;
    case project::Step::Processing:
      write(p.outputs.processed, writeProcessedCsv, document);
      if (const auto& levelled = document.processed()->levelling;
          levelled && !p.outputs.corrections.empty())
        levelling::writeCorrectionsCsv(p.outputs.corrections, levelled->result);
      break;
    case project::Step::Crossovers:
      writeCrossovers(document, p);
      break;
    case project::Step::Grid:
      write(p.outputs.grid, writeGeoTiff, document);
      write(p.outputs.geopackage, writeGeoPackage, document);
      break;
    case project::Step::Targets:
      // With the analyst's verdicts and comments as they are at the save.
      if (!p.outputs.targets.empty() && document.targetDetection())
        targets::writeTargetList(p.outputs.targets, document.targets());
      break;
  }
}

}  // namespace auvmag::workstation::products
