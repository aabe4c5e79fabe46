#include "SessionRestore.hpp"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStringList>
#include <fstream>
#include <future>
#include <sstream>

#include "common/progress.hpp"
#include "export/geotiff.hpp"
#include "pipeline/calibrate.hpp"
#include "pipeline/crossovers.hpp"
#include "pipeline/level.hpp"
#include "pipeline/process.hpp"

namespace auvmag::workstation {
namespace {

using project::Freshness;
using project::Step;

QString tr(const char* text) { return QCoreApplication::translate("SessionRestore", text); }

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

QString stepWord(Step step) {
  switch (step) {
    case Step::Calibration:
      return tr("calibration");
    case Step::Processing:
      return tr("processing");
    case Step::Crossovers:
      return tr("crossovers");
    case Step::Grid:
      return tr("grid");
    case Step::Targets:
      return tr("targets");
  }
  return {};
}

// The workstation's action that makes the step again (crossovers come with processing).
QString rerunWords(Step step) {
  switch (step) {
    case Step::Calibration:
      return tr("fit again");
    case Step::Processing:
    case Step::Crossovers:
      return tr("process again");
    case Step::Grid:
      return tr("grid again");
    case Step::Targets:
      return tr("detect again");
  }
  return {};
}

QString staleReason(const project::StepStatus& s, const QString& upstream) {
  const QString product = s.products.empty()
                              ? stepWord(s.step)
                              : QFileInfo(QString::fromStdString(s.products.front())).fileName();
  switch (s.freshness) {
    case Freshness::Current:
      return {};
    case Freshness::NotRecorded:
      return tr("no %1 recorded: %2").arg(product, rerunWords(s.step));
    case Freshness::ProductMissing:
      return tr("%1 is missing: %2").arg(product, rerunWords(s.step));
    case Freshness::InputsChanged:
      return tr("the dive log changed since %1: %2").arg(product, rerunWords(s.step));
    case Freshness::SettingsChanged:
      return tr("%1 settings changed since %2: %3")
          .arg(stepWord(s.step), product, rerunWords(s.step));
    case Freshness::UpstreamStale:
      return tr("%1 was made from a stale %2: %3").arg(product, upstream, rerunWords(s.step));
  }
  return {};
}

}  // namespace

std::shared_ptr<const std::vector<double>> sampleDifference(const std::vector<double>& a,
                                                            const std::vector<double>& b) {
  auto out = std::make_shared<std::vector<double>>(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) (*out)[i] = a[i] - b[i];
  return out;
}

std::shared_ptr<CalibrationOutcome> fitCalibrationOutcome(
    const LoadedDive& dive, const project::Project& settings,
    const std::vector<calibration::TimeInterval>& intervals, const std::string& stamp_sha256,
    const Progress& progress) {
  auto outcome = std::make_shared<CalibrationOutcome>();
  pipeline::CalibrationSettings step = settings.calibration;
  step.foms = intervals;
  step.detect_foms = false;
  static_cast<pipeline::CalibrationOutcome&>(*outcome) =
      pipeline::calibrate(dive.log, step, &progress);
  progress.update(1, "applying the calibration");
  std::vector<double> raw, cal;
  processing::applyCalibration(dive.log, outcome->result.final_fit.params, raw, cal);
  outcome->tmi_cal_nT = std::make_shared<const std::vector<double>>(std::move(cal));
  if (dive.reference_nT)
    outcome->residual_cal_nT = sampleDifference(*outcome->tmi_cal_nT, *dive.reference_nT);
  outcome->stamp_sha256 = stamp_sha256;
  return outcome;
}

void levelAndCompare(ProcessOutcome& outcome, const project::Project& project,
                     const Progress* progress) {
  outcome.levelling.reset();
  if (project.levelling.enabled)
    outcome.levelling = pipeline::level(outcome.processed.survey, project.levelling);
  outcome.crossovers = pipeline::analyseCrossovers(
      outcome.processed.survey, pipeline::withLevelledField(project.crossovers, project.levelling),
      progress);
  outcome.levelling_warnings.clear();
  if (outcome.levelling) outcome.levelling_warnings = outcome.levelling->result.warnings;
  const pipeline::LevelOutcome* levelled = outcome.levelling ? &*outcome.levelling : nullptr;
  for (std::string& w : pipeline::levellingWarnings(outcome.crossovers, levelled))
    outcome.levelling_warnings.push_back(std::move(w));
}

RestoredProducts restoreProducts(const LoadedDive& dive, const project::Project& project,
                                 const project::ProjectStamps& stamps,
                                 const std::vector<project::StepStatus>& status,
                                 const Progress& progress) {
  const auto current = [&](Step step) { return status[static_cast<std::size_t>(step)].current(); };
  RestoredProducts out;
  if (!current(Step::Calibration)) return out;
  // The refit (the FoMs' samples only) on the second core while processed.csv is read; it
  // reports nothing but stops on Cancel.
  const Progress quiet([&progress](double, const std::string&) { progress.checkCancelled(); });
  auto fit = std::async(std::launch::async, [&] {
    return fitCalibrationOutcome(dive, project, project.calibration.foms,
                                 stamps.of(Step::Calibration).sha256, quiet);
  });
  if (current(Step::Processing)) {
    progress.update(0.05, "reading processed.csv");
    out.processed = std::make_shared<ProcessOutcome>();
    static_cast<pipeline::ProcessOutcome&>(*out.processed) =
        pipeline::reloadProcessed(project.outputs.processed, project.processing);
    out.processed->cleaning = project.processing.options.cleaning;
    out.processed->stamp_sha256 = stamps.of(Step::Processing).sha256;
    const Progress crossovers = stageProgress(&progress, 0.6, 0.8);
    levelAndCompare(*out.processed, project, &crossovers);
    // Computed now from the settings as they are: current whatever run.json said of them.
    out.processed->crossovers_stamp_sha256 = stamps.of(Step::Crossovers).sha256;
    if (current(Step::Grid) && !project.outputs.grid.empty()) {
      progress.update(0.8, "reading the grid");
      out.grid = std::make_shared<gridding::Grid>(exporting::readGeoTiff(project.outputs.grid));
    }
  }
  out.calibration = fit.get();
  // Processing used what the file holds; so do the reloaded products.
  out.calibration->params_json_text = readText(project.outputs.params);
  out.calibration->params =
      calibration::parseParamsJson(out.calibration->params_json_text, project.outputs.params);
  return out;
}

QString stalenessNotice(const project::Project& project,
                        const std::vector<project::StepStatus>& status) {
  bool any_recorded = false;
  for (const auto& s : status) any_recorded = any_recorded || s.freshness != Freshness::NotRecorded;
  if (!any_recorded) return {};
  QStringList reloaded, stale;
  for (const auto& s : status) {
    // The workstation computes crossovers with processing: they follow it. The targets step
    // is the target review's to tell.
    if (s.step == Step::Crossovers || s.step == Step::Targets) continue;
    const QString upstream =
        stepWord(s.step == Step::Processing ? Step::Calibration : Step::Processing);
    if (s.current())
      reloaded << stepWord(s.step);
    else
      stale << staleReason(s, upstream);
  }
  const QString dir = QDir::toNativeSeparators(
      QFileInfo(QString::fromStdString(project.outputs.dir)).fileName() + QLatin1Char('/'));
  QString notice = reloaded.isEmpty()
                       ? tr("Nothing reloaded from %1").arg(dir)
                       : tr("Reloaded from %1: %2").arg(dir, reloaded.join(QStringLiteral(", ")));
  if (!stale.isEmpty()) notice += QStringLiteral("; ") + stale.join(QStringLiteral("; "));
  return notice;
}

}  // namespace auvmag::workstation
