#pragma once
// Where each sample of a dive log was read (file and line), for messages that name the row.
// Kept as runs of consecutive lines: a log of millions of rows is a handful of runs (one per
// file, one more per skipped row), not six bytes a sample.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace auvmag::io {

class SourceLines {
 public:
  /// The next sample was read from `line` of file `file`.
  void push(std::uint16_t file, std::uint32_t line) { pushRun(file, line, 1); }
  /// `count` next samples were read from lines line, line + 1, … of file `file`.
  void pushRun(std::uint16_t file, std::uint32_t line, std::size_t count);
  /// Samples from..size() of `other`, appended in order.
  void append(const SourceLines& other, std::size_t from = 0);

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// File index and 1-based line of sample i (< size()).
  std::uint16_t file(std::size_t i) const { return runOf(i).file; }
  std::uint32_t line(std::size_t i) const;
  std::size_t runs() const { return runs_.size(); }
  std::size_t heldBytes() const { return runs_.capacity() * sizeof(Run); }

 private:
  struct Run {
    std::size_t first = 0;  ///< first sample of the run
    std::uint32_t line = 0;
    std::uint16_t file = 0;
  };
  const Run& runOf(std::size_t i) const;
  std::vector<Run> runs_;
  std::size_t size_ = 0;
};

}  // namespace auvmag::io
