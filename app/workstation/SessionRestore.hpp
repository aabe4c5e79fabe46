#pragma once
// A reopened project's products: which of them still belong to it (core project/staleness.hpp
// decides), reloading the current ones from outputs.dir without the analyst running anything,
// the notice that names the stale steps and what to run, and the fit both the Fit action and
// the reload use.

#include <QString>
#include <memory>
#include <vector>

#include "SurveyDocument.hpp"
#include "project/staleness.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::workstation {

/// a − b, sample by sample: the residuals against the reference field.
std::shared_ptr<const std::vector<double>> sampleDifference(const std::vector<double>& a,
                                                            const std::vector<double>& b);

/// The fit job's work: calibrate() on `intervals` with the settings' options, applied to every
/// sample for the plots; stamped with `stamp_sha256`.
std::shared_ptr<CalibrationOutcome> fitCalibrationOutcome(
    const LoadedDive& dive, const project::Project& settings,
    const std::vector<calibration::TimeInterval>& intervals, const std::string& stamp_sha256,
    const Progress& progress);

struct RestoredProducts {
  std::shared_ptr<CalibrationOutcome> calibration;
  std::shared_ptr<ProcessOutcome> processed;
  std::shared_ptr<gridding::Grid> grid;
};

/// The levelling (when the project has it: anomaly_lev added to the survey) and the crossover
/// tables of a processed survey, with the levelling warnings: what the processing job and
/// Open compute after processed.csv. Throws what pipeline::level throws.
void levelAndCompare(ProcessOutcome& outcome, const project::Project& project,
                     const Progress* progress);

/// The products of the current steps of `status`: the calibration refitted on the project's
/// FoMs (params.json holds no per-sample evidence) with the parameters params.json holds,
/// processed.csv read back with its crossovers recomputed, the grid read from its GeoTIFF.
/// A step is reloaded only when the one it is made from is. Throws what the readers throw.
RestoredProducts restoreProducts(const LoadedDive& dive, const project::Project& project,
                                 const project::ProjectStamps& stamps,
                                 const std::vector<project::StepStatus>& status,
                                 const Progress& progress);

/// "Reloaded from out/: calibration, processing, grid" and, for each step that is not current,
/// why and what to run ("calibration settings changed since params.json: fit again"); empty
/// when outputs.dir holds no recorded product.
QString stalenessNotice(const project::Project& project,
                        const std::vector<project::StepStatus>& status);

}  // namespace auvmag::workstation
