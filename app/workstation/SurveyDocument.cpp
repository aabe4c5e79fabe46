#include "SurveyDocument.hpp"

#include <QUndoCommand>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"
#include "common/time.hpp"
#include "pipeline/grid.hpp"

namespace auvmag::workstation {
namespace {

QString clockText(double t_s) { return QString::fromStdString(formatIsoTime(t_s).substr(11, 8)); }

QString intervalText(const calibration::TimeInterval& interval) {
  return QStringLiteral("%1–%2").arg(clockText(interval.start_s), clockText(interval.end_s));
}

}  // namespace

// Every FoM edit swaps the whole list: lists are short (a handful of manoeuvres) and a
// before/after pair makes each command trivially correct to undo.
class SurveyDocument::FomCommand : public QUndoCommand {
 public:
  FomCommand(SurveyDocument* document, std::vector<FomEntry> before, std::vector<FomEntry> after,
             const QString& text)
      : QUndoCommand(text),
        document_(document),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void redo() override { document_->replaceFoms(after_); }
  void undo() override { document_->replaceFoms(before_); }

 private:
  SurveyDocument* document_;
  std::vector<FomEntry> before_, after_;
};

gridding::Grid gridOf(const ProcessOutcome& outcome, const project::Project& settings,
                      const Progress* progress) {
  const auto& survey = outcome.processed.survey;
  return pipeline::microLevelGrid(survey, pipeline::grid(survey, settings.grid, progress),
                                  settings.levelling);
}

SurveyDocument::SurveyDocument(QObject* parent) : QObject(parent) {
  connect(&undo_, &QUndoStack::cleanChanged, this, [this] { emit modifiedChanged(isModified()); });
}

SurveyDocument::~SurveyDocument() {
  // The commands point back at this document: drop them before the members they use go.
  undo_.clear();
}

std::shared_ptr<const io::DiveLog> SurveyDocument::log() const {
  if (!dive_) return nullptr;
  return std::shared_ptr<const io::DiveLog>(dive_, &dive_->log);
}

void SurveyDocument::setDive(std::shared_ptr<const LoadedDive> dive, bool keep_foms) {
  dive_ = std::move(dive);
  calibration_.reset();
  processed_.reset();
  grid_.reset();
  setTargetDetection(nullptr);
  if (!keep_foms) {
    undo_.clear();
    foms_.clear();
    next_fom_id_ = 1;
  } else {
    // Quality needs the samples: recompute it for the FoMs the project brought.
    for (FomEntry& f : foms_) f = makeEntry(f.id, f.interval, f.origin, f.used);
  }
  if (dive_) {
    settings_.logs = dive_->paths;
    settings_.read.format = dive_->format;
    settings_.calibration.reference = dive_->reference;
  }
  emit diveChanged();
  emit fomsChanged();
  emit calibrationChanged();
  emit processedChanged();
  emit gridChanged();
}

FomEntry SurveyDocument::makeEntry(int id, const calibration::TimeInterval& interval,
                                   widgets::FomOrigin origin, bool used) const {
  FomEntry e;
  e.id = id;
  e.interval = interval;
  e.used = used;
  e.origin = origin;
  if (dive_) {
    try {
      e.quality = dive_->field_offset
                      ? calibration::assessFom(dive_->log, interval, *dive_->field_offset)
                      : calibration::assessFom(dive_->log, interval);
      e.has_quality = true;
    } catch (const Error&) {
      e.has_quality = false;  // outside the dive: shown without quality, refused by the fit
    }
  }
  return e;
}

calibration::TimeInterval SurveyDocument::clipped(calibration::TimeInterval interval) const {
  if (interval.end_s < interval.start_s) std::swap(interval.start_s, interval.end_s);
  // To the millisecond, as project.json and the CLI's --fom write them, so a saved and
  // reopened FoM, or the same interval given to `auvmag calibrate`, holds the same samples.
  interval.start_s = std::round(interval.start_s * 1000.0) / 1000.0;
  interval.end_s = std::round(interval.end_s * 1000.0) / 1000.0;
  if (dive_ && !dive_->log.time_s.empty()) {
    interval.start_s = std::max(interval.start_s, dive_->log.time_s.front());
    interval.end_s = std::min(interval.end_s, dive_->log.time_s.back());
  }
  return interval;
}

const FomEntry* SurveyDocument::overlappingFom(const calibration::TimeInterval& interval) const {
  for (const FomEntry& f : foms_)
    if (calibration::sharedSeconds(f.interval, interval) > 0) return &f;
  return nullptr;
}

bool SurveyDocument::addFoms(const std::vector<calibration::TimeInterval>& intervals,
                             widgets::FomOrigin origin, bool used, QString* refusal) {
  const auto refuse = [refusal](const QString& why) {
    if (refusal) *refusal = why;
    return false;
  };
  if (intervals.empty()) return refuse(tr("No interval to add"));
  std::vector<FomEntry> added;
  int id = next_fom_id_;
  for (const calibration::TimeInterval& given : intervals) {
    const calibration::TimeInterval interval = clipped(given);
    if (const FomEntry* other = overlappingFom(interval)) {
      return refuse(tr("%1 overlaps FoM %2 (%3): not added. Overlapping FoMs would count the "
                       "shared samples twice; remove FoM %2 first to replace it.")
                        .arg(intervalText(interval))
                        .arg(other->id)
                        .arg(intervalText(other->interval)));
    }
    for (const FomEntry& e : added) {
      if (calibration::sharedSeconds(e.interval, interval) > 0)
        return refuse(tr("%1 and %2 overlap: neither is added")
                          .arg(intervalText(e.interval), intervalText(interval)));
    }
    FomEntry entry = makeEntry(id++, interval, origin, used);
    if (dive_ && !entry.has_quality)
      return refuse(tr("No samples in %1: not added").arg(intervalText(interval)));
    added.push_back(std::move(entry));
  }
  next_fom_id_ = id;
  std::vector<FomEntry> after = foms_;
  after.insert(after.end(), added.begin(), added.end());
  std::stable_sort(after.begin(), after.end(), [](const FomEntry& a, const FomEntry& b) {
    return a.interval.start_s < b.interval.start_s;
  });
  undo_.push(new FomCommand(this, foms_, std::move(after),
                            added.size() == 1
                                ? tr("Add FoM %1").arg(added.front().id)
                                : tr("Add %n FoM(s)", nullptr, static_cast<int>(added.size()))));
  return true;
}

void SurveyDocument::removeFom(int index) {
  if (index < 0 || index >= static_cast<int>(foms_.size())) return;
  std::vector<FomEntry> after = foms_;
  after.erase(after.begin() + index);
  const int id = foms_[index].id;
  undo_.push(new FomCommand(this, foms_, std::move(after), tr("Remove FoM %1").arg(id)));
}

void SurveyDocument::setFomUsed(int index, bool used) {
  if (index < 0 || index >= static_cast<int>(foms_.size()) || foms_[index].used == used) return;
  std::vector<FomEntry> after = foms_;
  after[index].used = used;
  undo_.push(new FomCommand(
      this, foms_, std::move(after),
      used ? tr("Use FoM %1").arg(foms_[index].id) : tr("Leave out FoM %1").arg(foms_[index].id)));
}

std::vector<calibration::TimeInterval> SurveyDocument::usedFoms() const {
  std::vector<calibration::TimeInterval> out;
  for (const FomEntry& f : foms_)
    if (f.used) out.push_back(f.interval);
  return out;
}

void SurveyDocument::replaceFoms(std::vector<FomEntry> foms) {
  foms_ = std::move(foms);
  emit fomsChanged();
}

void SurveyDocument::setSettings(const project::Project& settings) {
  const std::vector<std::string> logs = settings_.logs;
  const std::string format = settings_.read.format;
  settings_ = settings;
  settings_.logs = logs;
  settings_.read.format = format;
  settings_.calibration.foms.clear();
  settings_.unused_foms.clear();
  settings_.fom_ids.clear();
  settings_.unused_fom_ids.clear();
  markModified();
  emit settingsChanged();
  emit cleaningChanged();
}

project::Project SurveyDocument::toProject() const {
  project::Project p = settings_;
  p.calibration.foms.clear();
  p.unused_foms.clear();
  p.fom_ids.clear();
  p.unused_fom_ids.clear();
  p.calibration.detect_foms = false;
  for (const FomEntry& f : foms_) {
    (f.used ? p.calibration.foms : p.unused_foms).push_back(f.interval);
    (f.used ? p.fom_ids : p.unused_fom_ids).push_back(f.id);
  }
  return p;
}

void SurveyDocument::applyProject(const project::Project& project) {
  settings_ = project;
  settings_.calibration.foms.clear();
  settings_.unused_foms.clear();
  settings_.fom_ids.clear();
  settings_.unused_fom_ids.clear();
  settings_.calibration.detect_foms = false;
  undo_.clear();
  foms_.clear();
  // readProject numbers every FoM; a Project built in code may not, and is numbered in order.
  const auto take = [this](const std::vector<calibration::TimeInterval>& intervals,
                           const std::vector<int>& ids, bool used) {
    for (std::size_t i = 0; i < intervals.size(); ++i) {
      const int id = ids.size() == intervals.size() ? ids[i] : 0;
      foms_.push_back(makeEntry(id, intervals[i], widgets::FomOrigin::Project, used));
    }
  };
  take(project.calibration.foms, project.fom_ids, true);
  take(project.unused_foms, project.unused_fom_ids, false);
  std::stable_sort(foms_.begin(), foms_.end(), [](const FomEntry& a, const FomEntry& b) {
    return a.interval.start_s < b.interval.start_s;
  });
  next_fom_id_ = 1;
  for (const FomEntry& f : foms_) next_fom_id_ = std::max(next_fom_id_, f.id + 1);
  for (FomEntry& f : foms_)
    if (f.id == 0) f.id = next_fom_id_++;
  project_path_ = QString::fromStdString(project.path);
  settings_modified_ = false;
  emit settingsChanged();
  emit cleaningChanged();
  emit fomsChanged();
  emit modifiedChanged(false);
}

bool SurveyDocument::isModified() const { return settings_modified_ || !undo_.isClean(); }

void SurveyDocument::setUnmodified() {
  settings_modified_ = false;
  undo_.setClean();
  emit modifiedChanged(false);
}

void SurveyDocument::markModified() {
  const bool was = isModified();
  settings_modified_ = true;
  if (!was) emit modifiedChanged(true);
}

void SurveyDocument::setCalibration(std::shared_ptr<const CalibrationOutcome> outcome) {
  calibration_ = std::move(outcome);
  processed_.reset();
  grid_.reset();
  emit calibrationChanged();
  emit processedChanged();
  emit gridChanged();
}

void SurveyDocument::setProcessed(std::shared_ptr<const ProcessOutcome> outcome) {
  processed_ = std::move(outcome);
  // The targets' sample indices point into the survey they were detected on.
  if (target_outcome_ && target_outcome_->processed != processed_) setTargetDetection(nullptr);
  emit processedChanged();
}

void SurveyDocument::setGrid(std::shared_ptr<const gridding::Grid> grid, const QString& field,
                             const std::string& stamp_sha256) {
  grid_ = std::move(grid);
  grid_field_ = field;
  grid_stamp_sha256_ = stamp_sha256;
  emit gridChanged();
}

project::ProjectStamps SurveyDocument::stamps() const {
  return project::stampProject(toProject(), dive_ ? dive_->digests : project::FileDigests{});
}

std::vector<project::Step> SurveyDocument::currentSteps() const {
  using project::Step;
  const project::ProjectStamps now = stamps();
  const auto current = [&](Step step, const std::string& stamp) {
    return !stamp.empty() && stamp == now.of(step).sha256;
  };
  std::vector<Step> out;
  if (calibration_ && current(Step::Calibration, calibration_->stamp_sha256))
    out.push_back(Step::Calibration);
  if (processed_ && current(Step::Processing, processed_->stamp_sha256))
    out.push_back(Step::Processing);
  if (processed_ && current(Step::Crossovers, processed_->crossovers_stamp_sha256))
    out.push_back(Step::Crossovers);
  if (grid_ && current(Step::Grid, grid_stamp_sha256_)) out.push_back(Step::Grid);
  if (target_outcome_ && !target_outcome_->stamp_sha256.empty()) {
    project::Project at_detection = toProject();
    at_detection.target_detection.reviews = target_outcome_->stamped_reviews;
    const std::string stamp =
        project::stampProject(at_detection, dive_ ? dive_->digests : project::FileDigests{})
            .of(Step::Targets)
            .sha256;
    if (stamp == target_outcome_->stamp_sha256) out.push_back(Step::Targets);
  }
  return out;
}

}  // namespace auvmag::workstation
