#pragma once
// Line and field splitting for delimited text held in memory. Fields are views into the
// buffer: no per-field allocation, so a 100 MB log splits at memory speed.

#include <cstddef>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace auvmag::io {

/// Longest line accepted (bytes, without the line ending). Longer lines are refused, so a
/// corrupt file with no newlines cannot make the reader build one giant record.
inline constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;

/// One physical line, without its "\n" or "\r\n". The text is valid until the next call of
/// LineReader::next().
struct TextLine {
  std::string_view text;
  std::size_t number = 0;    ///< 1-based line number
  bool has_newline = false;  ///< false only for a last line that ends at end of input
  /// The line is longer than kMaxLineBytes; text holds only its first kMaxLineBytes bytes.
  bool too_long = false;
};

/// Walks text line by line, either all in memory or streamed from a file in large blocks (so a
/// log of any size is read with a fixed buffer). A UTF-8 byte order mark at the start is
/// skipped.
class LineReader {
 public:
  /// Lines of `buffer`, which must outlive the reader.
  explicit LineReader(std::string_view buffer);
  /// Lines of `file` (opened in binary mode, owned by the caller); `name` is for messages.
  LineReader(std::FILE* file, std::string name);

  /// The next line, or nullopt at end of input. Throws InputError on a read error.
  std::optional<TextLine> next();
  /// Bytes consumed so far (for progress).
  std::size_t position() const { return dropped_ + pos_; }

 private:
  bool refill();

  std::FILE* file_ = nullptr;
  std::string name_;
  std::unique_ptr<char[]> block_;
  std::string_view data_;
  std::size_t pos_ = 0;
  std::size_t dropped_ = 0;  ///< bytes moved out of the block by earlier refills
  std::size_t line_ = 0;
  bool eof_ = true;
  bool started_ = false;
};

/// One field of a record: the text with surrounding whitespace and one pair of quotes removed.
struct Field {
  std::string_view text;
  bool quoted = false;
  /// True when the quoted text holds a doubled quote ("") that unquote() must collapse.
  bool has_escaped_quote = false;
};

/// Splits `line` at `delimiter` (quote-aware: a delimiter inside "..." does not split) into
/// `fields`, which is cleared first and reused so that no allocation happens per record.
void splitFields(std::string_view line, char delimiter, std::vector<Field>& fields);

/// The field's text with "" collapsed to ".
std::string unquote(const Field& field);

/// Counts how often each candidate delimiter (',', ';', '\t') appears outside quotes and
/// returns the most frequent one; ',' when none appears (a single-column file).
char detectDelimiter(std::string_view header_line);

/// Offset of the first byte in `text` that is not valid UTF-8 or is a NUL byte, if any.
std::optional<std::size_t> findInvalidText(std::string_view text);

/// `text` as one CSV cell: as it is, or quoted with its quotes doubled when it holds a comma,
/// a quote or a line break.
std::string csvCell(const std::string& text);

/// Trims ASCII spaces and tabs at both ends.
std::string_view trim(std::string_view text);

/// ASCII lower case.
std::string toLower(std::string_view text);

/// The whole of `text` as a decimal number (a leading '+' allowed, as in exported tables);
/// false for empty text, trailing characters or a number out of range.
bool parseWholeNumber(std::string_view text, double& out);

}  // namespace auvmag::io
