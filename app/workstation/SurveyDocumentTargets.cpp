// SurveyDocument's targets: the last detection and the analyst's verdicts on it, each verdict
// one undo step over the project's reviews.

#include <QUndoCommand>
#include <algorithm>
#include <cmath>

#include "SurveyDocument.hpp"

namespace auvmag::workstation {
namespace {

// How far a review lies from a target: from its position, or for a linear feature from the
// nearest vertex of its trace, as applyReviews matches them.
double distanceTo(const targets::Target& t, const targets::TargetReview& r) {
  double d = std::hypot(r.easting_m - t.easting_m, r.northing_m - t.northing_m);
  for (const auto& p : t.trace_m)
    d = std::min(d, std::hypot(r.easting_m - p[0], r.northing_m - p[1]));
  return d;
}

}  // namespace

// As CleaningCommand: the whole list of reviews before and after (one per reviewed target).
class SurveyDocument::ReviewCommand : public QUndoCommand {
 public:
  ReviewCommand(SurveyDocument* document, std::vector<targets::TargetReview> before,
                std::vector<targets::TargetReview> after, const QString& text)
      : QUndoCommand(text),
        document_(document),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void redo() override { document_->replaceReviews(after_); }
  void undo() override { document_->replaceReviews(before_); }

 private:
  SurveyDocument* document_;
  std::vector<targets::TargetReview> before_, after_;
};

void SurveyDocument::setTargetDetection(std::shared_ptr<const TargetOutcome> outcome) {
  target_outcome_ = std::move(outcome);
  replaceReviews(settings_.target_detection.reviews);
}

void SurveyDocument::replaceReviews(const std::vector<targets::TargetReview>& reviews) {
  settings_.target_detection.reviews = reviews;
  targets_ = target_outcome_ ? target_outcome_->detection.targets : std::vector<targets::Target>{};
  unmatched_reviews_ =
      targets_.empty()
          ? reviews
          : targets::applyReviews(targets_, reviews, settings_.target_detection.review_tolerance_m);
  emit targetsChanged();
}

const targets::Target* SurveyDocument::target(int id) const {
  const auto it = std::find_if(targets_.begin(), targets_.end(),
                               [id](const targets::Target& t) { return t.id == id; });
  return it == targets_.end() ? nullptr : &*it;
}

std::vector<targets::TargetReview> SurveyDocument::reviewsWith(const targets::Target& t,
                                                               targets::Review review,
                                                               const std::string& comment) const {
  const double tolerance_m = settings_.target_detection.review_tolerance_m;
  std::vector<targets::TargetReview> reviews;
  for (const targets::TargetReview& r : settings_.target_detection.reviews)
    if (distanceTo(t, r) > tolerance_m) reviews.push_back(r);
  // Taking back the verdict and the comment leaves nothing to keep.
  if (review != targets::Review::Unreviewed || !comment.empty())
    reviews.push_back({t.easting_m, t.northing_m, review, comment});
  return reviews;
}

void SurveyDocument::setTargetReview(int id, targets::Review review) {
  const targets::Target* t = target(id);
  if (!t || t->review == review) return;
  const QString text = review == targets::Review::Accepted ? tr("Accept target %1").arg(id)
                       : review == targets::Review::Rejected
                           ? tr("Reject target %1").arg(id)
                           : tr("Clear the verdict on target %1").arg(id);
  undo_.push(new ReviewCommand(this, settings_.target_detection.reviews,
                               reviewsWith(*t, review, t->comment), text));
}

void SurveyDocument::setTargetComment(int id, const QString& comment) {
  const targets::Target* t = target(id);
  const std::string text = comment.trimmed().toStdString();
  if (!t || t->comment == text) return;
  undo_.push(new ReviewCommand(this, settings_.target_detection.reviews,
                               reviewsWith(*t, t->review, text),
                               tr("Comment on target %1").arg(id)));
}

}  // namespace auvmag::workstation
