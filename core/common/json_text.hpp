#pragma once
// Parsing a JSON file's text with a message that names the file, line and column, and writing
// a number that may be NaN. Templates over the JSON type (nlohmann::json or ordered_json) so that
// core/common needs no JSON library.

#include <cmath>
#include <string>
#include <string_view>

#include "common/error.hpp"
#include "common/text_position.hpp"

namespace auvmag {

/// Byte offset of the first key that repeats a key of the same object in valid JSON text
/// (`key` set to it), or std::string_view::npos.
std::size_t duplicateKeyAt(std::string_view text, std::string& key);

/// Json::parse(text); a syntax error, a number the parser cannot hold, or a key given twice in
/// one object (the parser would silently keep the last) becomes InputError.
template <class Json>
Json parseJsonText(const std::string& text, const std::string& file) {
  try {
    Json j = Json::parse(text);
    std::string key;
    const std::size_t at = duplicateKeyAt(text, key);
    if (at != std::string_view::npos) {
      std::size_t line = 0, column = 0;
      lineColumnAt(text, at, line, column);
      throw InputError(file, line, column,
                       "key \"" + key + "\" is given twice in one object: keep one");
    }
    return j;
  } catch (const typename Json::parse_error& e) {
    std::size_t line = 0, column = 0;
    lineColumnAt(text, e.byte > 0 ? e.byte - 1 : 0, line, column);
    throw InputError(file, line, column, "not valid JSON");
  } catch (const typename Json::exception& e) {
    throw InputError(file, 0, 0, std::string("not valid JSON: ") + e.what());
  }
}

/// `v` as a JSON number, or null when it is NaN or infinite: JSON has no NaN.
template <class Json>
Json jsonNumber(double v) {
  return std::isfinite(v) ? Json(v) : Json(nullptr);
}

}  // namespace auvmag
