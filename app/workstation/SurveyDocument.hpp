#pragma once
// What the analyst is working on: the dive, its calibration manoeuvres (every edit undoable),
// the settings that become project.json, and the results of the jobs run on it (fit,
// processing, crossovers, grid). Views observe it through signals; jobs hand results to it on
// the GUI thread.

#include <QObject>
#include <QStringList>
#include <QUndoStack>
#include <memory>
#include <optional>
#include <vector>

#include "calibration/FomListWidget.hpp"
#include "calibration/fom_directions.hpp"
#include "gridding/grid.hpp"
#include "io/dive_log.hpp"
#include "pipeline/calibrate.hpp"
#include "pipeline/crossovers.hpp"
#include "pipeline/process.hpp"
#include "project/project.hpp"

namespace auvmag::workstation {

using FomEntry = widgets::FomRow;

/// A loaded dive with the per-sample fields every view needs.
struct LoadedDive {
  io::DiveLog log;
  std::vector<std::string> paths;
  std::string format;
  std::shared_ptr<const std::vector<double>> tmi_raw_nT;  ///< |H_mes|
  /// Reference total field per sample: IGRF-14 (with position) or the f_ref column; null
  /// when the log has neither.
  std::shared_ptr<const std::vector<double>> reference_nT;
  std::shared_ptr<const std::vector<double>> residual_raw_nT;  ///< tmi_raw − reference, or null
  calibration::Reference reference = calibration::Reference::Igrf;
  /// estimateFieldOffset of the whole log, fitted in the load job of a project with FoMs:
  /// each FoM's quality needs it, and on a day-long dive the fit takes a second of the
  /// window's thread per FoM. Unset otherwise (each FoM added later fits it again).
  std::optional<calibration::FieldOffset> field_offset;
};

/// The calibration step's outcome (what `auvmag calibrate` computes and exports as
/// params.json), with the final fit applied to every sample for the plots.
struct CalibrationOutcome : pipeline::CalibrationOutcome {
  std::shared_ptr<const std::vector<double>> tmi_cal_nT;       ///< the final fit on every sample
  std::shared_ptr<const std::vector<double>> residual_cal_nT;  ///< tmi_cal − reference, or null
};

/// The processing step's outcome (processed.csv and the levelled raw anomaly) and the
/// crossover step's on it.
struct ProcessOutcome : pipeline::ProcessOutcome {
  pipeline::CrossoverOutcome crossovers;  ///< one table per Project::crossovers.fields
};

class SurveyDocument : public QObject {
  Q_OBJECT

 public:
  explicit SurveyDocument(QObject* parent = nullptr);
  ~SurveyDocument() override;

  /// A new dive: results are cleared, FoMs too unless `keep_foms` (a project being opened).
  void setDive(std::shared_ptr<const LoadedDive> dive, bool keep_foms = false);
  const std::shared_ptr<const LoadedDive>& dive() const { return dive_; }
  std::shared_ptr<const io::DiveLog> log() const;

  // Calibration manoeuvres. Every change is one step on undoStack().
  QUndoStack* undoStack() { return &undo_; }
  const std::vector<FomEntry>& foms() const { return foms_; }
  /// Adds intervals (kept in time order) as one undo step. Intervals are clipped to the dive;
  /// returns false and adds nothing when one holds no sample.
  bool addFoms(const std::vector<calibration::TimeInterval>& intervals, const QString& origin,
               bool used = true);
  void removeFom(int index);
  void setFomUsed(int index, bool used);
  std::vector<calibration::TimeInterval> usedFoms() const;

  // Settings (the project file without logs and FoMs).
  const project::Project& settings() const { return settings_; }
  void setSettings(const project::Project& settings);
  const QString& projectPath() const { return project_path_; }
  void setProjectPath(const QString& path) { project_path_ = path; }
  /// The whole state as a Project (logs, FoMs used and unused, settings).
  project::Project toProject() const;
  /// Takes the settings and FoMs of `project` (the dive is loaded separately). Clears undo.
  void applyProject(const project::Project& project);
  QString targetsPath() const { return QString::fromStdString(settings_.targets); }

  bool isModified() const;
  void setUnmodified();

  // Results.
  void setCalibration(std::shared_ptr<const CalibrationOutcome> outcome);
  const std::shared_ptr<const CalibrationOutcome>& calibration() const { return calibration_; }
  void setProcessed(std::shared_ptr<const ProcessOutcome> outcome);
  const std::shared_ptr<const ProcessOutcome>& processed() const { return processed_; }
  void setGrid(std::shared_ptr<const gridding::Grid> grid, const QString& field);
  const std::shared_ptr<const gridding::Grid>& grid() const { return grid_; }
  const QString& gridField() const { return grid_field_; }

 signals:
  void diveChanged();
  void fomsChanged();
  void settingsChanged();
  void calibrationChanged();
  void processedChanged();
  void gridChanged();
  void modifiedChanged(bool modified);

 private:
  class FomCommand;
  void replaceFoms(std::vector<FomEntry> foms);
  FomEntry makeEntry(const calibration::TimeInterval& interval, const QString& origin,
                     bool used) const;
  void markModified();

  std::shared_ptr<const LoadedDive> dive_;
  std::vector<FomEntry> foms_;
  QUndoStack undo_;
  project::Project settings_;
  QString project_path_;
  bool settings_modified_ = false;
  std::shared_ptr<const CalibrationOutcome> calibration_;
  std::shared_ptr<const ProcessOutcome> processed_;
  std::shared_ptr<const gridding::Grid> grid_;
  QString grid_field_;
};

}  // namespace auvmag::workstation
