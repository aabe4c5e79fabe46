#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <exception>

#include "MainWindow.hpp"
#include "MainWindowShared.hpp"
#include "ProjectSession.hpp"
#include "io/targets.hpp"
#include "map/TrackMapView.hpp"
#include "processing/ProcessOptionsWidget.hpp"
#include "project/project.hpp"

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
  p.processing.options = process_options_->processOptions();
  p.grid = process_options_->gridSettings();
  p.calibration.strategy =
      calibration::parseStrategy(strategy_combo_->currentData().toString().toStdString());
  document_->setSettings(p);
}

}  // namespace auvmag::workstation
