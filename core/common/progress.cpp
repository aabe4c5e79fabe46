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

}  // namespace auvmag
