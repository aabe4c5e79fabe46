#pragma once
// Parsers (nlohmann's JSON among them) report byte offsets; users need line and column.

#include <cstddef>
#include <string_view>

namespace auvmag {

/// 1-based line and column of byte offset `byte` in `text` (clamped to the text's end).
void lineColumnAt(std::string_view text, std::size_t byte, std::size_t& line, std::size_t& column);

}  // namespace auvmag
