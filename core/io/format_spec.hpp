#pragma once
// The layout of a dive-log file: which of the file's columns holds each docs/spec.md §1 channel,
// with what scale and offset, and how fields and decimals are written. The default is the
// docs/spec.md §1 layout; a format file (`--format layout.json`) changes it.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace auvmag::io {

/// The docs/spec.md §1 channels, in §1 order.
enum class Channel : std::size_t {
  time,
  lat,
  lon,
  depth,
  altitude,
  heading,
  pitch,
  roll,
  mag_x,
  mag_y,
  mag_z,
  line,
  temp,
  f_ref
};
inline constexpr std::size_t kChannelCount = 14;

/// docs/spec.md §1 spelling ("mag_x").
std::string_view channelName(Channel channel);
/// The channel spelled `name` (already lower case), if any.
std::optional<Channel> channelFromName(std::string_view name);
inline bool isAngle(Channel c) {
  return c == Channel::heading || c == Channel::pitch || c == Channel::roll;
}
inline bool isMag(Channel c) {
  return c == Channel::mag_x || c == Channel::mag_y || c == Channel::mag_z;
}

enum class TimeFormat { automatic, unix_seconds, iso8601 };

struct ColumnSpec {
  std::string name;  ///< the file's column name, lower case
  double scale = 1;  ///< value = scale * field + offset
  double offset = 0;
};

struct FormatSpec {
  std::array<ColumnSpec, kChannelCount> columns;
  /// 0 = detect from the header (docs/spec.md §1 layout: ',').
  char delimiter = 0;
  char decimal = '.';
  TimeFormat time_format = TimeFormat::automatic;
  /// Where it came from ("" for the docs/spec.md §1 layout), for messages.
  std::string source;

  /// The docs/spec.md §1 layout: every channel under its own name, scale 1, offset 0.
  static FormatSpec spec();
  /// The channel whose column is named `name` (lower case), if any.
  std::optional<Channel> channelForColumn(std::string_view name) const;
};

/// Parses a format file's JSON text. Throws InputError naming `source` with the line and
/// column of a syntax error or of the offending key.
FormatSpec parseFormatSpec(std::string_view json_text, const std::string& source);

}  // namespace auvmag::io
