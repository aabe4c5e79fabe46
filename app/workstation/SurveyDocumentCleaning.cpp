// SurveyDocument's cleaning edits: masks and single-spike decisions, each one undo step.

#include <QUndoCommand>
#include <algorithm>
#include <cmath>

#include "SurveyDocument.hpp"

namespace auvmag::workstation {
namespace {

// Sample times come from the log and go through project.json to the millisecond: a decision
// names the sample whose time is within that of it.
constexpr double kSameSample_s = 1e-3;

std::vector<double>::iterator findTime(std::vector<double>& times, double time_s) {
  return std::find_if(times.begin(), times.end(),
                      [time_s](double t) { return std::abs(t - time_s) < kSameSample_s; });
}

}  // namespace

// As FomCommand: the whole set of masks and decisions before and after (a few dozen entries).
class SurveyDocument::CleaningCommand : public QUndoCommand {
 public:
  CleaningCommand(SurveyDocument* document, CleaningMarks before, CleaningMarks after,
                  const QString& text)
      : QUndoCommand(text),
        document_(document),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void redo() override { document_->replaceCleaningMarks(after_); }
  void undo() override { document_->replaceCleaningMarks(before_); }

 private:
  SurveyDocument* document_;
  CleaningMarks before_, after_;
};

QString SurveyDocument::defaultMaskReason() { return tr("masked by the analyst"); }

SurveyDocument::CleaningMarks SurveyDocument::cleaningMarks() const {
  const cleaning::CleaningSettings& c = cleaning();
  return {c.masks, c.kept_spikes_s, c.added_spikes_s};
}

void SurveyDocument::replaceCleaningMarks(const CleaningMarks& marks) {
  cleaning::CleaningSettings& c = settings_.processing.options.cleaning;
  c.masks = marks.masks;
  c.kept_spikes_s = marks.kept_spikes_s;
  c.added_spikes_s = marks.added_spikes_s;
  emit cleaningChanged();
}

void SurveyDocument::pushCleaning(CleaningMarks after, const QString& text) {
  undo_.push(new CleaningCommand(this, cleaningMarks(), std::move(after), text));
}

void SurveyDocument::addMask(cleaning::Mask mask) {
  if (mask.reason.empty()) mask.reason = defaultMaskReason().toStdString();
  if (mask.kind == cleaning::MaskKind::Time) {
    const calibration::TimeInterval interval = clipped({mask.start_s, mask.end_s});
    mask.start_s = interval.start_s;
    mask.end_s = interval.end_s;
  }
  CleaningMarks after = cleaningMarks();
  after.masks.push_back(std::move(mask));
  const QString text = tr("Add mask %1").arg(after.masks.size());
  pushCleaning(std::move(after), text);
}

void SurveyDocument::removeMask(int index) {
  CleaningMarks after = cleaningMarks();
  if (index < 0 || index >= static_cast<int>(after.masks.size())) return;
  after.masks.erase(after.masks.begin() + index);
  pushCleaning(std::move(after), tr("Remove mask %1").arg(index + 1));
}

void SurveyDocument::setMaskReason(int index, const QString& reason) {
  CleaningMarks after = cleaningMarks();
  if (index < 0 || index >= static_cast<int>(after.masks.size())) return;
  const std::string text = reason.trimmed().isEmpty() ? defaultMaskReason().toStdString()
                                                      : reason.trimmed().toStdString();
  if (after.masks[static_cast<std::size_t>(index)].reason == text) return;
  after.masks[static_cast<std::size_t>(index)].reason = text;
  pushCleaning(std::move(after), tr("Reason of mask %1").arg(index + 1));
}

void SurveyDocument::toggleSpike(double time_s) {
  CleaningMarks after = cleaningMarks();
  if (auto added = findTime(after.added_spikes_s, time_s); added != after.added_spikes_s.end()) {
    after.added_spikes_s.erase(added);
    pushCleaning(std::move(after), tr("Unmark a spike"));
  } else if (auto kept = findTime(after.kept_spikes_s, time_s); kept != after.kept_spikes_s.end()) {
    after.kept_spikes_s.erase(kept);
    pushCleaning(std::move(after), tr("Flag a spike again"));
  } else {
    after.kept_spikes_s.push_back(time_s);
    std::sort(after.kept_spikes_s.begin(), after.kept_spikes_s.end());
    pushCleaning(std::move(after), tr("Keep a spike"));
  }
}

void SurveyDocument::markSpike(double time_s) {
  CleaningMarks after = cleaningMarks();
  if (auto kept = findTime(after.kept_spikes_s, time_s); kept != after.kept_spikes_s.end()) {
    after.kept_spikes_s.erase(kept);
    pushCleaning(std::move(after), tr("Flag a spike again"));
    return;
  }
  if (findTime(after.added_spikes_s, time_s) != after.added_spikes_s.end()) return;
  after.added_spikes_s.push_back(time_s);
  std::sort(after.added_spikes_s.begin(), after.added_spikes_s.end());
  pushCleaning(std::move(after), tr("Mark a spike"));
}

}  // namespace auvmag::workstation
