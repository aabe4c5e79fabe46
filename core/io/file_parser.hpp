#pragma once
// Parses one dive-log file (already in memory) into columns, checking every row. Row-level
// problems go to an IssueLog; file-level problems throw InputError.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "common/progress.hpp"
#include "io/csv_tokenizer.hpp"
#include "io/dive_log.hpp"
#include "io/format_spec.hpp"
#include "io/source_lines.hpp"

namespace auvmag::io {

/// Row-level problems of one read: the counts, the first kMaxListedIssues per file, and the
/// strict-mode switch that turns the first one into an InputError.
class IssueLog {
 public:
  explicit IssueLog(bool strict) : strict_(strict) {}

  /// Records that the row at file_index:line was skipped (throws InputError when strict).
  void skip(std::size_t file_index, const std::string& file, std::size_t line, std::size_t column,
            std::string reason);
  std::size_t skipped(std::size_t file_index) const;
  /// The earliest listed issue of that file, or nullptr.
  const RecordIssue* first(std::size_t file_index) const;
  std::size_t total() const { return total_; }
  /// Moves the issues into `report` (file order, at most kMaxListedIssues) and adds one
  /// "N rows skipped: first at …" warning per file with skipped rows.
  void finish(LoadReport& report);

 private:
  struct PerFile {
    std::size_t count = 0;
    std::vector<RecordIssue> listed;
  };
  bool strict_;
  std::size_t total_ = 0;
  std::vector<PerFile> files_;
};

/// Profile names shared by all files of one read, so equal names get equal indices.
class LineNames {
 public:
  std::int32_t index(std::string_view name);
  std::vector<std::string> release() { return std::move(names_); }

 private:
  std::unordered_map<std::string, std::int32_t> index_;
  std::vector<std::string> names_;
  std::string last_;
  std::int32_t last_index_ = -1;
};

/// One file's accepted rows, column by column.
struct ParsedFile {
  std::string name;
  std::size_t index = 0;  ///< position in the list of inputs
  std::size_t header_line = 0;
  std::size_t time_column = 0;    ///< 1-based field index of the time column
  std::string columns_found;      ///< the header's names, for messages
  std::vector<Channel> channels;  ///< present channels other than time, in docs/spec.md §1 order
  /// The channels whose values were read: `channels` that ReadOptions::channels keeps.
  std::vector<Channel> stored;
  std::size_t rows_read = 0;
  std::size_t rows_outside_windows = 0;
  /// Time of the file's first row with a usable time, kept or not (orders a stream's files).
  double first_time_s = 0;
  std::vector<double> time_s;
  std::array<std::vector<double>, kChannelCount> values;  ///< numeric channels
  std::vector<std::int32_t> line;                         ///< index into LineNames
  SourceLines source;                                     ///< source line of each row
  std::vector<std::string> warnings;

  bool has(Channel c) const;
};

/// Byte-level progress over all inputs of one read (an update every ~1 % of the bytes).
class ByteProgress {
 public:
  ByteProgress(const Progress* progress, std::size_t total_bytes, double span)
      : progress_(progress), total_(total_bytes ? total_bytes : 1), span_(span) {}
  /// `bytes` of the current file are done.
  void at(std::size_t bytes) {
    if (progress_ && base_ + bytes >= next_) report(bytes);
  }
  void fileDone(std::size_t file_bytes) {
    base_ += file_bytes;
    at(0);
  }

 private:
  void report(std::size_t bytes);
  const Progress* progress_;
  std::size_t total_;
  double span_;
  std::size_t base_ = 0;
  std::size_t next_ = 0;
};

/// Parses the file `name` read through `lines`; size_bytes (0 if unknown) sizes the columns.
ParsedFile parseLogFile(const std::string& name, LineReader& lines, std::size_t size_bytes,
                        const ReadOptions& options, std::size_t index, const FormatSpec& format,
                        IssueLog& issues, LineNames& names, ByteProgress& progress);

}  // namespace auvmag::io
