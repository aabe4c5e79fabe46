#include "SurveyDocument.hpp"

#include <QUndoCommand>
#include <algorithm>
#include <cmath>

#include "common/error.hpp"

namespace auvmag::workstation {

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
  if (!keep_foms) {
    undo_.clear();
    foms_.clear();
  } else {
    // Quality needs the samples: recompute it for the FoMs the project brought.
    for (FomEntry& f : foms_) f = makeEntry(f.interval, f.origin, f.used);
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

FomEntry SurveyDocument::makeEntry(const calibration::TimeInterval& interval, const QString& origin,
                                   bool used) const {
  FomEntry e;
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

bool SurveyDocument::addFoms(const std::vector<calibration::TimeInterval>& intervals,
                             const QString& origin, bool used) {
  if (intervals.empty()) return false;
  std::vector<FomEntry> after = foms_;
  for (calibration::TimeInterval interval : intervals) {
    if (interval.end_s < interval.start_s) std::swap(interval.start_s, interval.end_s);
    // To the millisecond, as project.json and the CLI's --fom write them, so a saved and
    // reopened FoM, or the same interval given to `auvmag calibrate`, holds the same samples.
    interval.start_s = std::round(interval.start_s * 1000.0) / 1000.0;
    interval.end_s = std::round(interval.end_s * 1000.0) / 1000.0;
    if (dive_ && !dive_->log.time_s.empty()) {
      interval.start_s = std::max(interval.start_s, dive_->log.time_s.front());
      interval.end_s = std::min(interval.end_s, dive_->log.time_s.back());
    }
    FomEntry entry = makeEntry(interval, origin, used);
    if (dive_ && !entry.has_quality) return false;
    after.push_back(std::move(entry));
  }
  std::stable_sort(after.begin(), after.end(), [](const FomEntry& a, const FomEntry& b) {
    return a.interval.start_s < b.interval.start_s;
  });
  undo_.push(new FomCommand(
      this, foms_, std::move(after),
      intervals.size() == 1 ? tr("Add FoM")
                            : tr("Add %n FoM(s)", nullptr, static_cast<int>(intervals.size()))));
  return true;
}

void SurveyDocument::removeFom(int index) {
  if (index < 0 || index >= static_cast<int>(foms_.size())) return;
  std::vector<FomEntry> after = foms_;
  after.erase(after.begin() + index);
  undo_.push(new FomCommand(this, foms_, std::move(after), tr("Remove FoM %1").arg(index + 1)));
}

void SurveyDocument::setFomUsed(int index, bool used) {
  if (index < 0 || index >= static_cast<int>(foms_.size()) || foms_[index].used == used) return;
  std::vector<FomEntry> after = foms_;
  after[index].used = used;
  undo_.push(new FomCommand(
      this, foms_, std::move(after),
      used ? tr("Use FoM %1").arg(index + 1) : tr("Leave out FoM %1").arg(index + 1)));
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
  markModified();
  emit settingsChanged();
}

project::Project SurveyDocument::toProject() const {
  project::Project p = settings_;
  p.calibration.foms.clear();
  p.unused_foms.clear();
  p.calibration.detect_foms = false;
  for (const FomEntry& f : foms_)
    (f.used ? p.calibration.foms : p.unused_foms).push_back(f.interval);
  return p;
}

void SurveyDocument::applyProject(const project::Project& project) {
  settings_ = project;
  settings_.calibration.foms.clear();
  settings_.unused_foms.clear();
  settings_.calibration.detect_foms = false;
  undo_.clear();
  foms_.clear();
  for (const auto& f : project.calibration.foms) foms_.push_back(makeEntry(f, tr("project"), true));
  for (const auto& f : project.unused_foms) foms_.push_back(makeEntry(f, tr("project"), false));
  std::stable_sort(foms_.begin(), foms_.end(), [](const FomEntry& a, const FomEntry& b) {
    return a.interval.start_s < b.interval.start_s;
  });
  project_path_ = QString::fromStdString(project.path);
  settings_modified_ = false;
  emit settingsChanged();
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
  emit processedChanged();
}

void SurveyDocument::setGrid(std::shared_ptr<const gridding::Grid> grid, const QString& field) {
  grid_ = std::move(grid);
  grid_field_ = field;
  emit gridChanged();
}

}  // namespace auvmag::workstation
