#include "ProjectSession.hpp"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSettings>
#include <QStandardPaths>
#include <exception>

#include "SurveyDocument.hpp"
#include "project/project.hpp"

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
  const QString base = QFileInfo(path).absolutePath();
  if (p.outputs.dir.empty())
    p.outputs.dir = QDir(base).filePath(QStringLiteral("out")).toStdString();
  project::writeProject(p, path.toStdString());
  document_->setProjectPath(QFileInfo(path).absoluteFilePath());
  document_->setUnmodified();
  removeAutosave();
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
  if (p.outputs.dir.empty()) {
    const QString base = document_->projectPath().isEmpty()
                             ? QFileInfo(QString::fromStdString(p.logs.front())).absolutePath()
                             : QFileInfo(document_->projectPath()).absolutePath();
    p.outputs.dir = QDir(base).filePath(QStringLiteral("out")).toStdString();
  }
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
