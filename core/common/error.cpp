#include "common/error.hpp"

namespace auvmag {

std::string formatLocation(const std::string& file, std::size_t line, std::size_t column) {
  std::string s = file;
  if (line > 0) {
    s += ":" + std::to_string(line);
    if (column > 0) s += ":" + std::to_string(column);
  }
  return s;
}

InputError::InputError(std::string file, std::size_t line, std::size_t column,
                       const std::string& what)
    : Error(formatLocation(file, line, column) + ": " + what),
      file_(std::move(file)),
      line_(line),
      column_(column),
      reason_(what) {}

}  // namespace auvmag
