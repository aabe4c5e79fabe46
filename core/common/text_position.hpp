#pragma once
// Parsers (nlohmann's JSON among them) report byte offsets; users need line and column.

#include <cstddef>
#include <string_view>
#include <vector>

namespace auvmag {

/// 1-based line and column of byte offset `byte` in `text` (clamped to the text's end).
void lineColumnAt(std::string_view text, std::size_t byte, std::size_t& line, std::size_t& column);

/// One blank-separated field of a line and its 1-based column, for messages.
struct TextField {
  std::string_view text;
  std::size_t column = 0;
};

/// The fields of a line separated by spaces and tabs (the igrfNNcoeffs.txt and IAGA-2002
/// tables); views into `line`.
std::vector<TextField> splitWhitespace(std::string_view line);

}  // namespace auvmag
