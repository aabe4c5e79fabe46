#pragma once
// The products the workstation exports from the document's results, written by the core
// writers `auvmag run` uses for the same products, so a failed write leaves no file. Each
// needs its step's result in the document and throws what the writer throws.

#include <string>

#include "project/staleness.hpp"

namespace auvmag::workstation {

class SurveyDocument;

namespace products {

/// The grid, its band named after the gridded field.
void writeGeoTiff(const SurveyDocument& document, const std::string& path);
/// The tracks and the crossovers of the grid's field, in the grid's UTM zone once there is one.
void writeGeoPackage(const SurveyDocument& document, const std::string& path);
void writeProcessedCsv(const SurveyDocument& document, const std::string& path);
/// The calibration's params.json as the fit produced it.
void writeParams(const SurveyDocument& document, const std::string& path);

/// The products of `step` under the names `project`'s outputs give them (project/run.cpp's
/// set: params.json; processed.csv; crossovers.csv of the grid's field and
/// crossovers_summary.json; the GeoTIFF and the GeoPackage; targets.csv with the verdicts),
/// its folder made first.
void writeStepProducts(const SurveyDocument& document, const project::Project& project,
                       project::Step step);

}  // namespace products
}  // namespace auvmag::workstation
