#include "io/source_lines.hpp"

#include <algorithm>

namespace auvmag::io {

void SourceLines::pushRun(std::uint16_t file, std::uint32_t line, std::size_t count) {
  if (count == 0) return;
  const bool continues = !runs_.empty() && runs_.back().file == file &&
                         runs_.back().line + (size_ - runs_.back().first) == line;
  if (!continues) runs_.push_back({size_, line, file});
  size_ += count;
}

void SourceLines::append(const SourceLines& other, std::size_t from) {
  for (std::size_t r = 0; r < other.runs_.size(); ++r) {
    const Run& run = other.runs_[r];
    const std::size_t end = r + 1 < other.runs_.size() ? other.runs_[r + 1].first : other.size_;
    const std::size_t begin = std::max(run.first, from);
    if (begin >= end) continue;
    pushRun(run.file, static_cast<std::uint32_t>(run.line + (begin - run.first)), end - begin);
  }
}

const SourceLines::Run& SourceLines::runOf(std::size_t i) const {
  const auto it = std::upper_bound(runs_.begin(), runs_.end(), i,
                                   [](std::size_t s, const Run& r) { return s < r.first; });
  return *(it - 1);
}

std::uint32_t SourceLines::line(std::size_t i) const {
  const Run& run = runOf(i);
  return static_cast<std::uint32_t>(run.line + (i - run.first));
}

}  // namespace auvmag::io
