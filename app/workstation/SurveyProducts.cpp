#include "SurveyProducts.hpp"

#include <ostream>
#include <vector>

#include "SurveyDocument.hpp"
#include "common/atomic_file.hpp"
#include "export/geopackage.hpp"
#include "export/geotiff.hpp"
#include "processing/processed_csv.hpp"
#include "project/run.hpp"

namespace auvmag::workstation::products {

void writeGeoTiff(const SurveyDocument& document, const std::string& path) {
  exporting::GeoTiffOptions options;
  options.band_description = document.gridField().toStdString();
  exporting::writeGeoTiff(path, *document.grid(), options);
}

void writeGeoPackage(const SurveyDocument& document, const std::string& path) {
  const auto& processed = document.processed();
  std::vector<exporting::CrossoverRecord> records;
  if (const auto* table = processed->crossovers.find(document.settings().grid.field))
    records = project::crossoverRecords(table->result);
  exporting::GeoPackageOptions options;
  if (document.grid()) options.epsg = document.grid()->epsg();
  exporting::writeGeoPackage(path, processed->processed.survey, &records, options);
}

void writeProcessedCsv(const SurveyDocument& document, const std::string& path) {
  processing::writeProcessedCsv(path, document.processed()->processed.survey);
}

void writeParams(const SurveyDocument& document, const std::string& path) {
  const std::string& text = document.calibration()->params_json_text;
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

}  // namespace auvmag::workstation::products
