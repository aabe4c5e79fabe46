#include <QComboBox>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <exception>

#include "MainWindow.hpp"
#include "MainWindowShared.hpp"
#include "ProjectSession.hpp"
#include "SessionRestore.hpp"
#include "common/progress.hpp"
#include "io/targets.hpp"
#include "map/TrackMapView.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "project/campaign.hpp"
#include "project/project.hpp"
#include "project/staleness.hpp"
#include "targets/TargetReviewWidget.hpp"
#include "targets/TargetSettingsBox.hpp"

namespace auvmag::workstation {

void MainWindow::openDialog(bool ask_for_format) {
  QSettings settings;
  const QString dir = settings.value(kLastDirKey).toString();
  const QStringList paths = QFileDialog::getOpenFileNames(
      this, tr("Open Dive Log"), dir, tr("CSV files (*.csv *.txt);;All files (*)"));
  if (paths.isEmpty()) return;
  settings.setValue(kLastDirKey, QFileInfo(paths.front()).absolutePath());
  QString format;
  if (ask_for_format) {
    format = QFileDialog::getOpenFileName(this, tr("Open Format File"),
                                          QFileInfo(paths.front()).absolutePath(),
                                          tr("Format files (*.json);;All files (*)"));
    if (format.isEmpty()) return;
  }
  openFiles(paths, format);
}

void MainWindow::openFiles(const QStringList& paths, const QString& format) {
  if (paths.isEmpty() || !maybeSave()) return;
  loadDive(paths, format, nullptr);
}

bool MainWindow::openProject(const QString& path) {
  if (project::isCampaignFile(path.toStdString())) return openCampaign(path);
  if (!maybeSave()) return false;
  std::shared_ptr<const project::Project> project;
  try {
    project = std::make_shared<const project::Project>(project::readProject(path.toStdString()));
  } catch (const std::exception& e) {
    showError(tr("Open Project"), tr("The project could not be read."),
              QString::fromUtf8(e.what()));
    return false;
  }
  QSettings().setValue(kLastDirKey, QFileInfo(path).absolutePath());
  loadDive(toQStringList(project->logs), QString::fromStdString(project->read.format), project);
  return true;
}

bool MainWindow::saveProject(const QString& path) {
  try {
    session_->save(path);
  } catch (const std::exception& e) {
    showError(tr("Save Project"), tr("The project could not be saved."),
              QString::fromUtf8(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
  updateTitle();
  return true;
}

bool MainWindow::maybeSave() {
  if (!interactive_ || !document_->isModified() || !document_->dive()) return true;
  const auto answer = QMessageBox::question(
      this, tr("Unsaved Changes"), tr("The project has unsaved changes. Save them first?"),
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
  if (answer == QMessageBox::Cancel) return false;
  if (answer == QMessageBox::Discard) return true;
  QString path = document_->projectPath();
  if (path.isEmpty())
    path =
        QFileDialog::getSaveFileName(this, tr("Save Project"), QString(), tr("Projects (*.json)"));
  return !path.isEmpty() && saveProject(path);
}

QString MainWindow::autosavePath() const { return session_->autosavePath(); }

void MainWindow::autosaveNow() { session_->autosave(); }

bool MainWindow::hasRecoverableAutosave() const { return session_->hasAutosave(); }

QString MainWindow::recoveryQuestion() const {
  const QString original = session_->autosavedProjectPath();
  QString whose = QFileInfo(original).fileName();
  if (original.isEmpty()) {
    QString log;
    try {
      const project::Project p = project::readProject(autosavePath().toStdString());
      log = QFileInfo(QString::fromStdString(p.logs.front())).fileName();
    } catch (const std::exception&) {
      log = tr("(unreadable)");
    }
    whose = tr("the unsaved dive %1").arg(log);
  }
  const QDateTime when = QFileInfo(autosavePath()).lastModified();
  return tr("The last session ended unexpectedly. Its unsaved work on %1 was autosaved at %2. "
            "Recover it?")
      .arg(whose, QLocale().toString(when, QLocale::ShortFormat));
}

bool MainWindow::recoverAutosave() {
  if (!hasRecoverableAutosave()) return false;
  const QString original = session_->autosavedProjectPath();
  const bool was_interactive = interactive_;
  interactive_ = false;
  const bool ok = openProject(autosavePath());
  interactive_ = was_interactive;
  if (!ok) return false;
  // Once loaded, the recovered state belongs to the original project, and is unsaved.
  connect(
      this, &MainWindow::logLoaded, this,
      [this, original] {
        document_->setProjectPath(original);
        document_->setSettings(document_->settings());
        updateTitle();
      },
      Qt::SingleShotConnection);
  return true;
}

void MainWindow::restoreSession() {
  const auto dive = document_->dive();
  project::Project p = document_->toProject();
  p.outputs = session_->outputs();
  products_notice_.clear();
  const project::ProjectStamps stamps = document_->stamps();
  std::vector<project::StepStatus> status;
  try {
    status = project::assessProducts(p, stamps, project::readRecordedSteps(p));
  } catch (const std::exception& e) {
    products_notice_ = tr("The products in %1 are not reloaded: %2")
                           .arg(QString::fromStdString(p.outputs.dir), QString::fromUtf8(e.what()));
    statusBar()->showMessage(products_notice_, 20000);
    emit productsRestored();
    return;
  }
  auto restored = std::make_shared<RestoredProducts>();
  const auto finish = [this, restored, notice = stalenessNotice(p, status),
                       grid_stamp = stamps.of(project::Step::Grid).sha256,
                       field = QString::fromStdString(p.grid.field)] {
    if (restored->calibration) {
      for (const FomEntry& f : document_->foms())
        if (f.used) restored->calibration->fom_ids.push_back(f.id);
      document_->setCalibration(restored->calibration);
    }
    if (restored->processed) document_->setProcessed(restored->processed);
    if (restored->grid) document_->setGrid(restored->grid, field, grid_stamp);
    products_notice_ = notice;
    if (!notice.isEmpty()) statusBar()->showMessage(notice, 20000);
    emit productsRestored();
  };
  if (!dive || !status.front().current()) {
    finish();
    return;
  }
  startJob(
      tr("Reloading the products"),
      [dive, p, stamps, status, restored](const Progress& progress) {
        *restored = restoreProducts(*dive, p, stamps, status, progress);
      },
      finish);
}

QString MainWindow::proposedProductPath(const std::string& product_path) const {
  const QString path = QString::fromStdString(product_path);
  QDir().mkpath(QFileInfo(path).absolutePath());
  return path;
}

bool MainWindow::loadTargets(const QString& path) {
  try {
    const std::vector<io::Target> targets = io::readTargetsCsv(path.toStdString());
    targets_ = targets;
    map_->setTargets(targets);
    markSideViewsStale();
    project::Project p = document_->settings();
    if (p.targets != QFileInfo(path).absoluteFilePath().toStdString()) {
      p.targets = QFileInfo(path).absoluteFilePath().toStdString();
      document_->setSettings(p);
    }
    statusBar()->showMessage(tr("%n target(s) from %1", nullptr, static_cast<int>(targets.size()))
                                 .arg(QFileInfo(path).fileName()),
                             5000);
    return true;
  } catch (const std::exception& e) {
    showError(tr("Load Targets"), tr("The targets could not be read."),
              QString::fromUtf8(e.what()));
    return false;
  }
}

void MainWindow::pushSettings() {
  if (filling_settings_) return;
  project::Project p = document_->settings();
  // The widget holds the spike filter and the lag; the masks and decisions are the document's.
  const cleaning::CleaningSettings drawn = p.processing.options.cleaning;
  p.processing.options = process_options_->processOptions();
  p.processing.options.cleaning.masks = drawn.masks;
  p.processing.options.cleaning.kept_spikes_s = drawn.kept_spikes_s;
  p.processing.options.cleaning.added_spikes_s = drawn.added_spikes_s;
  p.grid = process_options_->gridSettings();
  p.levelling = process_options_->levellingSettings();
  p.target_detection.options = target_view_->settingsBox()->options();
  p.calibration.strategy =
      calibration::parseStrategy(strategy_combo_->currentData().toString().toStdString());
  document_->setSettings(p);
}

}  // namespace auvmag::workstation
