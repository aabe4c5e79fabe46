#include "common/format.hpp"

#include <charconv>
#include <cmath>

namespace auvmag {

void appendFixed(std::string& out, double v, int decimals, std::string_view missing) {
  if (!std::isfinite(v)) {
    out += missing;
    return;
  }
  // The longest fixed text of a double: 309 integer digits, sign, point and 17 decimals.
  char buf[336];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  out.append(buf, r.ptr);
}

std::string formatFixed(double v, int decimals, std::string_view missing) {
  std::string text;
  appendFixed(text, v, decimals, missing);
  return text;
}

}  // namespace auvmag
