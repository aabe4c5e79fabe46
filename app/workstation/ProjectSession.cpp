#include "ProjectSession.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <exception>

#include "SurveyDocument.hpp"
#include "SurveyProducts.hpp"
#include "project/manifest.hpp"
#include "project/project.hpp"
#include "project/staleness.hpp"

namespace auvmag::workstation {
namespace {

const QString kAutosaveProjectKey = QStringLiteral("autosave/projectPath");

}  // namespace

ProjectSession::ProjectSession(SurveyDocument* document, int autosave_interval_ms, QObject* parent)
    : QObject(parent), document_(document) {
  timer_.setInterval(autosave_interval_ms);
  connect(&timer_, &QTimer::timeout, this, [this] {
    if (document_->isModified()) autosave();
  });
  timer_.start();
}

void ProjectSession::save(const QString& path) {
  project::Project p = document_->toProject();
  p.path = path.toStdString();
  p.outputs = outputs(path);
  project::writeProject(p, path.toStdString());
  document_->setProjectPath(QFileInfo(path).absoluteFilePath());
  document_->setOutputs(p.outputs);
  document_->setUnmodified();
  removeAutosave();
  writeCurrentProducts(p);
}

project::Project::Outputs ProjectSession::outputs(const QString& project_path) const {
  const project::Project::Outputs& own = document_->settings().outputs;
  if (!own.dir.empty()) return own;
  const QString project = project_path.isEmpty() ? document_->projectPath() : project_path;
  QString base;
  if (!project.isEmpty())
    base = QFileInfo(project).absolutePath();
  else if (document_->dive() && !document_->dive()->paths.empty())
    base = QFileInfo(QString::fromStdString(document_->dive()->paths.front())).absolutePath();
  else
    base = QDir::currentPath();
  return project::standardOutputs(QDir(base).filePath(QStringLiteral("out")).toStdString());
}

void ProjectSession::writeCurrentProducts(const project::Project& p) {
  const std::vector<project::Step> current = document_->currentSteps();
  if (current.empty()) return;
  const project::ProjectStamps stamps = document_->stamps();
  std::vector<project::StepStatus> there;
  try {
    there = project::assessProducts(p, stamps, project::readRecordedSteps(p));
  } catch (const std::exception&) {
    // A run.json that cannot be read vouches for nothing: it is replaced.
    there = project::assessProducts(p, stamps, {});
  }
  std::vector<project::Step> written;
  for (const project::Step step : current) {
    // The file there is this very product (same stamp): no 100 MB rewrite at every save.
    if (there[static_cast<std::size_t>(step)].current()) continue;
    products::writeStepProducts(*document_, p, step);
    written.push_back(step);
  }
  if (!written.empty()) project::recordProducts(p, stamps, written);
}

QString ProjectSession::autosavePath() const {
  return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation))
      .filePath(QStringLiteral("autosave/project.json"));
}

bool ProjectSession::hasAutosave() const { return QFile::exists(autosavePath()); }

void ProjectSession::autosave() {
  if (!document_->dive()) return;
  const QString path = autosavePath();
  QDir().mkpath(QFileInfo(path).absolutePath());
  project::Project p = document_->toProject();
  p.path = path.toStdString();
  // The copy's relative outputs must land where the project's would, not in the autosave folder.
  p.outputs = outputs();
  try {
    project::writeProject(p, path.toStdString());
    QSettings().setValue(kAutosaveProjectKey, document_->projectPath());
  } catch (const std::exception& e) {
    emit autosaveFailed(QString::fromUtf8(e.what()));
  }
}

QString ProjectSession::autosavedProjectPath() const {
  return QSettings().value(kAutosaveProjectKey).toString();
}

void ProjectSession::removeAutosave() { QFile::remove(autosavePath()); }

}  // namespace auvmag::workstation
