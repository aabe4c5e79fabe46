#pragma once
// The project file behind the window's document: saving it, and the autosave copy written
// while there are unsaved changes and kept until a save or a clean exit, so that a crash loses
// at most one interval of work.

#include <QObject>
#include <QString>
#include <QTimer>

#include "project/project.hpp"

namespace auvmag::workstation {

class SurveyDocument;

class ProjectSession : public QObject {
  Q_OBJECT

 public:
  ProjectSession(SurveyDocument* document, int autosave_interval_ms, QObject* parent = nullptr);

  /// Writes the document as the project `path` (outputs to out/ beside it unless the project
  /// says otherwise) and makes it the document's saved project; then the products of every
  /// step the document holds current that outputs.dir does not already hold, and run.json
  /// recording them (core project/staleness.hpp), so a reopened project reloads them.
  /// Throws when it cannot.
  void save(const QString& path);

  /// The project's products: its outputs, or the names `auvmag run` uses in out/ beside the
  /// project file (beside the first log for a dive not saved yet; `project_path` when given).
  project::Project::Outputs outputs(const QString& project_path = {}) const;

  QString autosavePath() const;
  bool hasAutosave() const;
  /// Writes the autosave copy of a document with a dive; autosaveFailed() when it cannot.
  void autosave();
  /// The project the autosave copy was made from; empty for a dive not saved yet.
  QString autosavedProjectPath() const;
  void removeAutosave();

 signals:
  void autosaveFailed(const QString& message);

 private:
  void writeCurrentProducts(const project::Project& project);

  SurveyDocument* document_;
  QTimer timer_;
};

}  // namespace auvmag::workstation
