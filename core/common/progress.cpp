#include "common/progress.hpp"

#include "common/error.hpp"

namespace auvmag {

void Progress::update(double fraction, const std::string& stage) const {
  checkCancelled();
  if (callback_) callback_(fraction, stage);
}

void Progress::checkCancelled() const {
  if (isCancelled()) throw Cancelled();
}

Progress stageProgress(const Progress* whole, double from, double to) {
  return Progress([whole, from, to](double f, const std::string& stage) {
    if (whole) whole->update(from + f * (to - from), stage);
  });
}

}  // namespace auvmag
