#include <QComboBox>
#include <QFileInfo>
#include <QLabel>
#include <QProgressBar>
#include <QPushButton>
#include <QStatusBar>
#include <algorithm>
#include <cmath>
#include <future>
#include <optional>
#include <utility>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "MainWindow.hpp"
#include "MainWindowShared.hpp"
#include "SessionRestore.hpp"
#include "calibration/fom_detect.hpp"
#include "calibration/fom_directions.hpp"
#include "common/progress.hpp"
#include "pipeline/calibrate.hpp"
#include "pipeline/crossovers.hpp"
#include "pipeline/grid.hpp"
#include "pipeline/level.hpp"
#include "pipeline/process.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "render/FitWords.hpp"
#include "targets/TargetReviewWidget.hpp"
#include "targets/TargetSettingsBox.hpp"

namespace auvmag::workstation {

void MainWindow::startJob(const QString& description, widgets::Job::Work work,
                          std::function<void()> on_success) {
  if (job_) {
    disconnect(job_.get(), nullptr, this, nullptr);
    job_.reset();  // cancels and waits for the worker
  }
  job_ = std::make_unique<widgets::Job>(std::move(work));
  connect(job_.get(), &widgets::Job::progress, this, [this](double fraction, const QString& text) {
    progress_bar_->setValue(static_cast<int>(fraction * 1000));
    status_stage_->setText(text);
  });
  connect(job_.get(), &widgets::Job::succeeded, this, [this, on_success = std::move(on_success)] {
    setBusy(false);
    on_success();
#ifdef __GLIBC__
    // A job's transient buffers (a 100 MB file being parsed) leave freed pages in the worker's
    // malloc arena; hand them back so the window holds only what it shows.
    malloc_trim(0);
#endif
  });
  connect(job_.get(), &widgets::Job::failed, this, [this, description](const QString& message) {
    setBusy(false);
    statusBar()->showMessage(tr("%1 failed").arg(description), 8000);
    showError(description, tr("%1 failed.").arg(description), message);
  });
  connect(job_.get(), &widgets::Job::cancelled, this, [this, description] {
    setBusy(false);
    statusBar()->showMessage(tr("%1 cancelled").arg(description), 5000);
  });
  // Started first: setBusy's updateActions tells a running job by its thread.
  job_->start();
  setBusy(true);
  status_stage_->setText(tr("%1…").arg(description));
}

void MainWindow::setBusy(bool busy) {
  progress_bar_->setVisible(busy);
  cancel_button_->setVisible(busy);
  cancel_button_->setEnabled(busy);
  progress_bar_->setValue(0);
  if (!busy) status_stage_->clear();
  updateActions();
}

void MainWindow::loadDive(const QStringList& paths, const QString& format,
                          std::shared_ptr<const project::Project> project) {
  std::vector<std::string> files;
  for (const QString& p : paths) files.push_back(QFileInfo(p).absoluteFilePath().toStdString());
  io::ReadOptions options = project ? project->read : io::ReadOptions{};
  options.format =
      format.isEmpty() ? std::string() : QFileInfo(format).absoluteFilePath().toStdString();
  auto dive = std::make_shared<LoadedDive>();
  const bool has_foms =
      project && (!project->calibration.foms.empty() || !project->unused_foms.empty());
  startJob(
      tr("Loading %1").arg(displayNames(paths)),
      [files, options, dive, has_foms](const Progress& progress) {
        // On the second core while the first parses: the stamps need the files' digests.
        project::Project inputs;
        inputs.logs = files;
        inputs.read.format = options.format;
        auto digests = std::async(std::launch::async, project::hashInputFiles, inputs);
        const Progress read = stageProgress(&progress, 0, 0.7);
        dive->log = io::readDiveLog(files, options, &read);
        dive->paths = files;
        dive->format = options.format;
        const io::DiveLog& log = dive->log;
        progress.update(0.7, "total field");
        auto raw = std::make_shared<std::vector<double>>(log.size());
        for (std::size_t i = 0; i < log.size(); ++i)
          (*raw)[i] =
              std::sqrt(log.mag_x_nT[i] * log.mag_x_nT[i] + log.mag_y_nT[i] * log.mag_y_nT[i] +
                        log.mag_z_nT[i] * log.mag_z_nT[i]);
        dive->tmi_raw_nT = raw;
        // A project's FoMs are assessed as soon as it is shown, and each needs the whole log's
        // field offset, a fit of its own: on a core of its own while the IGRF shares the others.
        std::future<calibration::FieldOffset> offset;
        if (has_foms)
          offset = std::async(std::launch::async,
                              [&log] { return calibration::estimateFieldOffset(log); });
        progress.update(0.75, "IGRF-14 at every sample");
        if (log.hasPosition() && !log.depth_m.empty()) {
          dive->reference_nT = std::make_shared<std::vector<double>>(processing::igrfTotal(log));
          dive->reference = calibration::Reference::Igrf;
        } else if (!log.f_ref_nT.empty()) {
          dive->reference_nT = std::make_shared<std::vector<double>>(log.f_ref_nT);
          dive->reference = calibration::Reference::Column;
        }
        if (dive->reference_nT) dive->residual_raw_nT = sampleDifference(*raw, *dive->reference_nT);
        dive->digests = digests.get();
        if (offset.valid()) dive->field_offset = offset.get();
      },
      [this, paths, format, dive, project] {
        if (project) {
          document_->applyProject(*project);
          filling_settings_ = true;
          process_options_->setProcessOptions(project->processing.options);
          process_options_->setLevellingSettings(project->levelling);
          process_options_->setGridSettings(project->grid);
          target_view_->settingsBox()->setOptions(project->target_detection.options);
          strategy_combo_->setCurrentIndex(
              project->calibration.strategy == calibration::Strategy::Best ? 1 : 0);
          filling_settings_ = false;
        } else {
          document_->setProjectPath(QString());
          pushSettings();
        }
        document_->setDive(dive, project != nullptr);
        if (project && !project->targets.empty())
          loadTargets(QString::fromStdString(project->targets));
        document_->setUnmodified();
        rememberRecent(paths, format);
        const std::size_t warnings = dive->log.report.warnings.size();
        statusBar()->showMessage(
            warnings == 0 ? tr("Loaded %1").arg(displayNames(paths))
                          : tr("Loaded %1 with %n warning(s)", nullptr, static_cast<int>(warnings))
                                .arg(displayNames(paths)),
            8000);
        emit logLoaded();
        // Queued: this runs inside the load job's signal, and a new job replaces that one.
        if (project)
          QMetaObject::invokeMethod(this, &MainWindow::restoreSession, Qt::QueuedConnection);
      });
}

void MainWindow::detectFoms() {
  const auto dive = document_->dive();
  if (!dive) return;
  auto found = std::make_shared<std::vector<calibration::FomQuality>>();
  startJob(
      tr("Detecting FoMs"),
      [dive, found](const Progress& progress) {
        *found = calibration::detectFoms(dive->log, {}, &progress);
      },
      [this, found] {
        std::vector<calibration::TimeInterval> listed, intervals;
        for (const FomEntry& f : document_->foms()) listed.push_back(f.interval);
        // A candidate overlapping a listed FoM is that FoM again, or part of it.
        for (const auto& q : *found) {
          if (calibration::overlapsAny(q.interval, listed)) continue;
          intervals.push_back(q.interval);
          listed.push_back(q.interval);
        }
        if (!intervals.empty()) document_->addFoms(intervals, widgets::FomOrigin::Detected);
        QString message = tr("%n FoM candidate(s) found", nullptr, static_cast<int>(found->size()));
        const int overlapping = static_cast<int>(found->size() - intervals.size());
        if (overlapping > 0)
          message += tr("; %n overlapping a listed FoM left out", nullptr, overlapping);
        statusBar()->showMessage(message, 8000);
        emit fomsDetected(static_cast<int>(intervals.size()));
      });
}

void MainWindow::fitCalibration() {
  const auto dive = document_->dive();
  const auto intervals = document_->usedFoms();
  std::vector<int> ids;
  for (const FomEntry& f : document_->foms())
    if (f.used) ids.push_back(f.id);
  if (!dive || intervals.empty()) {
    statusBar()->showMessage(tr("Tick at least one FoM to fit"), 5000);
    return;
  }
  const project::Project settings = document_->settings();
  const std::string stamp = document_->stamps().of(project::Step::Calibration).sha256;
  auto outcome = std::make_shared<std::shared_ptr<CalibrationOutcome>>();
  startJob(
      tr("Fitting the calibration"),
      [dive, intervals, ids, settings, stamp, outcome](const Progress& progress) {
        *outcome = fitCalibrationOutcome(*dive, settings, intervals, stamp, progress);
        (*outcome)->fom_ids = ids;
      },
      [this, outcome] {
        document_->setCalibration(*outcome);
        const auto& stats = (*outcome)->result.final_stats;
        if (!stats.empty()) {
          statusBar()->showMessage(
              tr("Calibrated (quality %1): STD of F − reference on FoM %2 %3 → %4 nT")
                  .arg(widgets::verdictWord((*outcome)->result.final_fit.quality.verdict))
                  .arg((*outcome)->fom_ids.front())
                  .arg(stats.front().std_raw_nT, 0, 'f', 2)
                  .arg(stats.front().std_cal_nT, 0, 'f', 2),
              10000);
        }
        emit calibrationFinished();
      });
}

void MainWindow::processSurvey() {
  const auto dive = document_->dive();
  const auto cal = document_->calibration();
  if (!dive || !cal) {
    statusBar()->showMessage(tr("Fit the calibration first"), 5000);
    return;
  }
  const project::Project settings = document_->settings();
  auto outcome = std::make_shared<ProcessOutcome>();
  // Stamped only when made from the calibration the settings now give (staleness.hpp).
  const project::ProjectStamps stamps = document_->stamps();
  if (cal->stamp_sha256 == stamps.of(project::Step::Calibration).sha256) {
    outcome->stamp_sha256 = stamps.of(project::Step::Processing).sha256;
    outcome->crossovers_stamp_sha256 = stamps.of(project::Step::Crossovers).sha256;
  }
  startJob(
      tr("Processing the survey"),
      [dive, cal, settings, outcome](const Progress& progress) {
        const Progress process = stageProgress(&progress, 0, 0.8);
        const std::string stamp = outcome->stamp_sha256,
                          crossovers_stamp = outcome->crossovers_stamp_sha256;
        static_cast<pipeline::ProcessOutcome&>(*outcome) =
            pipeline::process(dive->log, cal->params, settings.processing, &process);
        outcome->cleaning = settings.processing.options.cleaning;
        const Progress crossovers = stageProgress(&progress, 0.8, 1.0);
        levelAndCompare(*outcome, settings, &crossovers);
        outcome->stamp_sha256 = stamp;
        outcome->crossovers_stamp_sha256 = crossovers_stamp;
      },
      [this, outcome] {
        document_->setProcessed(outcome);
        statusBar()->showMessage(
            tr("Processed: %1 profiles").arg(outcome->processed.report.profiles), 8000);
        emit processingFinished();
      });
}

void MainWindow::computeGrid() {
  const auto processed = document_->processed();
  if (!processed) {
    statusBar()->showMessage(tr("Process the survey first"), 5000);
    return;
  }
  const project::Project settings = document_->settings();
  auto grid = std::make_shared<gridding::Grid>();
  const project::ProjectStamps stamps = document_->stamps();
  const std::string stamp = processed->stamp_sha256 == stamps.of(project::Step::Processing).sha256
                                ? stamps.of(project::Step::Grid).sha256
                                : std::string();
  startJob(
      tr("Gridding %1").arg(QString::fromStdString(settings.grid.field)),
      [processed, settings, grid](const Progress& progress) {
        *grid = gridOf(*processed, settings, &progress);
      },
      [this, grid, stamp, field = QString::fromStdString(settings.grid.field)] {
        document_->setGrid(grid, field, stamp);
        statusBar()->showMessage(tr("Grid: %1 × %2 cells of %3 m, EPSG:%4")
                                     .arg(grid->cols)
                                     .arg(grid->rows)
                                     .arg(grid->cell_m)
                                     .arg(grid->epsg()),
                                 8000);
        emit gridFinished();
      });
}

}  // namespace auvmag::workstation
