#pragma once
// UTC time handling. Times are carried as seconds since 1970-01-01T00:00:00Z in a double
// (resolution about 0.25 µs for present-day dates, enough for the µs of docs/spec.md §1). Leap
// seconds are ignored, as in POSIX time and in every dive log we read.

#include <optional>
#include <string>
#include <string_view>

namespace auvmag {

/// A closed time interval [start_s, end_s] (Unix seconds, UTC).
struct TimeInterval {
  double start_s = 0;
  double end_s = 0;
};

/// Parses ISO 8601 UTC: "YYYY-MM-DD", "YYYY-MM-DDThh:mm", "YYYY-MM-DDThh:mm:ss[.f…]" with an
/// optional "Z" or "±hh:mm" offset ('T' may be a space). Returns nullopt when the text is not
/// such a time or names an impossible date (2023-02-30, 25:00).
std::optional<double> parseIsoTime(std::string_view text);
/// Whether an ISO 8601 time names its zone ("Z" or "±hh:mm" at the end); parseIsoTime reads
/// one without as UTC, which a log in local time makes hours wrong.
bool hasTimeZone(std::string_view text);

/// "2022-10-12T09:00:00.100000Z" with `fraction_digits` decimals (0–6).
std::string formatIsoTime(double unix_s, int fraction_digits = 3);

/// Calendar year plus the elapsed fraction of that year (e.g. 2020-07-02T00:00Z → 2020.5):
/// the time argument of the IGRF.
double decimalYear(double unix_s);

/// The inverse of decimalYear (2020.5 → 2020-07-02T00:00Z), to print a decimal year as a time.
double unixFromDecimalYear(double decimal_year);

/// Seconds since the epoch at 00:00 UTC on the given proleptic Gregorian date.
double unixFromCivil(int year, int month, int day);

}  // namespace auvmag
