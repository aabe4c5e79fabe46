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
#include "cleaning/cleaning.hpp"
#include "gridding/grid.hpp"
#include "io/dive_log.hpp"
#include "pipeline/calibrate.hpp"
#include "pipeline/crossovers.hpp"
#include "pipeline/level.hpp"
#include "pipeline/process.hpp"
#include "project/project.hpp"
#include "project/staleness.hpp"
#include "targets/detect.hpp"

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
  /// The logs' and format file's SHA-256, hashed once while loading, for the stamps.
  project::FileDigests digests;
  /// estimateFieldOffset of the whole log, fitted in the load job of a project with FoMs:
  /// each FoM's quality needs it, and on a day-long dive the fit takes a second of the
  /// window's thread per FoM. Unset otherwise (each FoM added later fits it again).
  std::optional<calibration::FieldOffset> field_offset;
};

/// The calibration step's outcome (what `auvmag calibrate` computes and exports as
/// params.json), with the final fit applied to every sample for the plots.
struct CalibrationOutcome : pipeline::CalibrationOutcome {
  std::vector<int> fom_ids;  ///< the number of each FoM in `foms`, for the views' labels
  std::shared_ptr<const std::vector<double>> tmi_cal_nT;       ///< the final fit on every sample
  std::shared_ptr<const std::vector<double>> residual_cal_nT;  ///< tmi_cal − reference, or null
  std::string stamp_sha256;  ///< the calibration step's stamp when fitted (staleness.hpp)
};

/// The processing step's outcome (processed.csv and the levelled raw anomaly) and the
/// crossover step's on it.
struct ProcessOutcome : pipeline::ProcessOutcome {
  /// The cleaning processing ran with: the analyst may have drawn masks since, but the
  /// GeoPackage's masks layer must show those of the processed.csv it goes with.
  cleaning::CleaningSettings cleaning;
  pipeline::CrossoverOutcome crossovers;  ///< one table per Project::crossovers.fields
  /// With Project::levelling.enabled: the corrections (outputs.corrections) and the residual's
  /// crossings; anomaly_lev is in the survey.
  std::optional<pipeline::LevelOutcome> levelling;
  /// Levelling steps that raised the crossover STD, and profiles left unlevelled
  /// (pipeline::levellingWarnings), for the crossover review.
  std::vector<std::string> levelling_warnings;
  /// The processing and crossover steps' stamps when computed; empty when made from a
  /// calibration that was no longer current.
  std::string stamp_sha256, crossovers_stamp_sha256;
};

/// The grid step on a processing outcome (Survey ▸ Grid, and the target detection when there is
/// no grid yet): the project's grid of the survey, micro-levelled when the levelling asks.
gridding::Grid gridOf(const ProcessOutcome& outcome, const project::Project& settings,
                      const Progress* progress);

/// The target detection's outcome (targets::detectTargets), with the survey its sample
/// indices point into and the grid it picked on.
struct TargetOutcome {
  targets::DetectionResult detection;
  std::shared_ptr<const ProcessOutcome> processed;
  std::shared_ptr<const gridding::Grid> grid;
  /// The targets step's stamp when detected on a current grid (empty: not current), with the
  /// reviews it was stamped with: a verdict given since changes targets.csv, not the detection.
  std::string stamp_sha256;
  std::vector<targets::TargetReview> stamped_reviews;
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
  /// The listed FoM sharing time with `interval`, or nullptr.
  const FomEntry* overlappingFom(const calibration::TimeInterval& interval) const;
  /// Adds intervals (kept in time order) as one undo step, each numbered after every FoM
  /// made so far. Intervals are clipped to the dive. Returns false, adds nothing and says why
  /// in `refusal` when one holds no sample or overlaps a listed FoM or another of
  /// `intervals`: overlapping FoMs would weigh their shared samples twice in the joint fit,
  /// and merging would change a FoM the analyst has already judged.
  bool addFoms(const std::vector<calibration::TimeInterval>& intervals, widgets::FomOrigin origin,
               bool used = true, QString* refusal = nullptr);
  void removeFom(int index);
  void setFomUsed(int index, bool used);
  std::vector<calibration::TimeInterval> usedFoms() const;

  // Cleaning (project.json "cleaning", in the processing settings): the masks and the
  // analyst's decisions on single spikes. Every change is one step on undoStack(); the
  // spike filter's and the lag's settings change with the others (setSettings).
  const cleaning::CleaningSettings& cleaning() const {
    return settings_.processing.options.cleaning;
  }
  /// Clipped to the dive for a Time mask (start ≤ end); an empty reason gets the default one.
  void addMask(cleaning::Mask mask);
  void removeMask(int index);
  void setMaskReason(int index, const QString& reason);
  /// A click on a spike marker: a spike the filter found is kept, a kept one is flagged again,
  /// one the analyst marked is unmarked. `time_s` is the sample's time.
  void toggleSpike(double time_s);
  /// The analyst marks a sample the filter left as a spike (undone by toggleSpike).
  void markSpike(double time_s);
  /// "masked by the analyst", in the user's language.
  static QString defaultMaskReason();

  // Settings (the project file without logs and FoMs).
  const project::Project& settings() const { return settings_; }
  void setSettings(const project::Project& settings);
  const QString& projectPath() const { return project_path_; }
  void setProjectPath(const QString& path) { project_path_ = path; }
  /// The products' paths the saved project file now names (no change to the work itself).
  void setOutputs(const project::Project::Outputs& outputs) { settings_.outputs = outputs; }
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
  /// `stamp_sha256`: the grid step's stamp when computed (empty: not current).
  void setGrid(std::shared_ptr<const gridding::Grid> grid, const QString& field,
               const std::string& stamp_sha256 = {});
  const std::shared_ptr<const gridding::Grid>& grid() const { return grid_; }
  const QString& gridField() const { return grid_field_; }

  // Targets (the Targets dock): the last detection, and the analyst's verdicts on it, kept in
  // the settings (project.json target_detection.reviews, by position) so that a detection
  // after reopening gets them back. Every verdict is one step on undoStack().
  /// Applies the settings' reviews to the outcome's targets; nullptr clears them.
  void setTargetDetection(std::shared_ptr<const TargetOutcome> outcome);
  const std::shared_ptr<const TargetOutcome>& targetDetection() const { return target_outcome_; }
  /// The detection's targets, in its order, with the verdicts applied.
  const std::vector<targets::Target>& targets() const { return targets_; }
  /// The target numbered `id`, or nullptr.
  const targets::Target* target(int id) const;
  void setTargetReview(int id, targets::Review review);
  void setTargetComment(int id, const QString& comment);
  /// The saved reviews no target of the last detection is within review_tolerance_m of.
  const std::vector<targets::TargetReview>& unmatchedReviews() const { return unmatched_reviews_; }

  /// The stamps of toProject() as it is now (the dive's files hashed at load).
  project::ProjectStamps stamps() const;
  /// The steps whose result the document holds, made from the settings as they are now.
  std::vector<project::Step> currentSteps() const;

 signals:
  void diveChanged();
  void fomsChanged();
  void settingsChanged();
  /// The masks or the spike decisions changed (also on undo and with new settings).
  void cleaningChanged();
  void calibrationChanged();
  void processedChanged();
  void gridChanged();
  /// The detection or a verdict changed (also on undo).
  void targetsChanged();
  void modifiedChanged(bool modified);

 private:
  class FomCommand;
  class CleaningCommand;
  class ReviewCommand;
  void replaceReviews(const std::vector<targets::TargetReview>& reviews);
  /// The reviews with the one of target `t` (any within the tolerance of it) replaced.
  std::vector<targets::TargetReview> reviewsWith(const targets::Target& t, targets::Review review,
                                                 const std::string& comment) const;
  /// The parts of the cleaning settings the undo steps swap.
  struct CleaningMarks {
    std::vector<cleaning::Mask> masks;
    std::vector<double> kept_spikes_s, added_spikes_s;
  };
  CleaningMarks cleaningMarks() const;
  void replaceCleaningMarks(const CleaningMarks& marks);
  void pushCleaning(CleaningMarks after, const QString& text);
  void replaceFoms(std::vector<FomEntry> foms);
  FomEntry makeEntry(int id, const calibration::TimeInterval& interval, widgets::FomOrigin origin,
                     bool used) const;
  calibration::TimeInterval clipped(calibration::TimeInterval interval) const;
  void markModified();

  std::shared_ptr<const LoadedDive> dive_;
  std::vector<FomEntry> foms_;
  /// The next FoM's number: it only grows, so an undone FoM's number is not given again.
  int next_fom_id_ = 1;
  QUndoStack undo_;
  project::Project settings_;
  QString project_path_;
  bool settings_modified_ = false;
  std::shared_ptr<const CalibrationOutcome> calibration_;
  std::shared_ptr<const ProcessOutcome> processed_;
  std::shared_ptr<const gridding::Grid> grid_;
  QString grid_field_;
  std::string grid_stamp_sha256_;
  std::shared_ptr<const TargetOutcome> target_outcome_;
  std::vector<targets::Target> targets_;
  std::vector<targets::TargetReview> unmatched_reviews_;
};

}  // namespace auvmag::workstation
