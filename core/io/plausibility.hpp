#pragma once
// What a dive log may plausibly hold (docs/spec.md §1.7): a value outside these ranges is a
// unit error, a sentinel or corruption, never a measurement, and is refused with its place
// rather than processed into a confident wrong answer.

#include <string>

#include "io/format_spec.hpp"

namespace auvmag::io {

/// Closed range [lo, hi] in the channel's unit (after the format file's scale and offset).
struct ValueRange {
  double lo = 0, hi = 0;
  const char* unit = "";
  /// Names the option or fact behind the limit, for the message.
  const char* why = "";
};

/// The plausible range of a numeric channel. The magnetometer components and f_ref are bounded
/// by max_field_nT (ReadOptions::max_field_nT, --max-field): a fluxgate beside a large steel
/// object can legitimately read beyond the default.
ValueRange plausibleRange(Channel channel, double max_field_nT);

/// "depth -5000 m is outside the plausible -100 to 11000 m (the deepest ocean is 10,935 m)".
std::string implausibleMessage(Channel channel, double value, const ValueRange& range);

/// Times from 1900-01-01 (the IGRF's first epoch) to 2100-01-01, Unix seconds.
inline constexpr double kEarliestTime_s = -2208988800.0;
inline constexpr double kLatestTime_s = 4102444800.0;

}  // namespace auvmag::io
