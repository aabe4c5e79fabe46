#pragma once
// The one exception family of auvmag's core. Every message is meant for the user: it says what
// is wrong and, for input files, where (file, line, column), so it can be printed as it is.

#include <cstddef>
#include <stdexcept>
#include <string>

namespace auvmag {

/// Any failure the user can act on (bad input, bad option, impossible request).
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

/// Malformed input at a known place. line and column are 1-based; 0 means "not applicable".
class InputError : public Error {
 public:
  InputError(std::string file, std::size_t line, std::size_t column, const std::string& what);

  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }
  std::size_t column() const { return column_; }
  /// The message without the location prefix.
  const std::string& reason() const { return reason_; }

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string reason_;
};

/// A request that contradicts itself, found before any work: an output that is an input, two
/// outputs with one name. The CLI exits with status 2, as for a usage error of the options.
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(message) {}
};

/// Thrown by long-running core functions when their cancel flag was raised.
class Cancelled : public Error {
 public:
  Cancelled() : Error("cancelled") {}
};

/// "file:line:col" (omitting parts that are 0), the prefix used in every located message.
std::string formatLocation(const std::string& file, std::size_t line, std::size_t column);

}  // namespace auvmag
