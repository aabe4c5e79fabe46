#include "common/time.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>

namespace auvmag {
namespace {

// Howard Hinnant's days_from_civil: exact for the whole proleptic Gregorian calendar.
std::int64_t daysFromCivil(std::int64_t y, unsigned m, unsigned d) {
  y -= m <= 2;
  const std::int64_t era = (y >= 0 ? y : y - 399) / 400;
  const unsigned yoe = static_cast<unsigned>(y - era * 400);
  const unsigned doy = (153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1;
  const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
  return era * 146097 + static_cast<std::int64_t>(doe) - 719468;
}

void civilFromDays(std::int64_t z, int& y, unsigned& m, unsigned& d) {
  z += 719468;
  const std::int64_t era = (z >= 0 ? z : z - 146096) / 146097;
  const unsigned doe = static_cast<unsigned>(z - era * 146097);
  const unsigned yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
  const unsigned doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
  const unsigned mp = (5 * doy + 2) / 153;
  d = doy - (153 * mp + 2) / 5 + 1;
  m = mp < 10 ? mp + 3 : mp - 9;
  y = static_cast<int>(static_cast<std::int64_t>(yoe) + era * 400 + (m <= 2));
}

bool isLeap(int y) { return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0; }

unsigned daysInMonth(int y, unsigned m) {
  static constexpr unsigned kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && isLeap(y) ? 29 : kDays[m - 1];
}

// Reads exactly n decimal digits at s[pos]; advances pos.
bool digits(std::string_view s, std::size_t& pos, int n, int& out) {
  if (pos + n > s.size()) return false;
  int v = 0;
  for (int i = 0; i < n; ++i) {
    const char c = s[pos + i];
    if (c < '0' || c > '9') return false;
    v = v * 10 + (c - '0');
  }
  out = v;
  pos += n;
  return true;
}

bool expect(std::string_view s, std::size_t& pos, char c) {
  if (pos < s.size() && s[pos] == c) {
    ++pos;
    return true;
  }
  return false;
}

}  // namespace

double unixFromCivil(int year, int month, int day) {
  return static_cast<double>(daysFromCivil(year, month, day)) * 86400.0;
}

std::optional<double> parseIsoTime(std::string_view s) {
  std::size_t pos = 0;
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!digits(s, pos, 4, year) || !expect(s, pos, '-') || !digits(s, pos, 2, month) ||
      !expect(s, pos, '-') || !digits(s, pos, 2, day))
    return std::nullopt;
  if (month < 1 || month > 12 || day < 1 || day > static_cast<int>(daysInMonth(year, month)))
    return std::nullopt;
  double fraction = 0.0;
  int offset_s = 0;
  if (pos < s.size()) {
    if (s[pos] != 'T' && s[pos] != 't' && s[pos] != ' ') return std::nullopt;
    ++pos;
    if (!digits(s, pos, 2, hour) || !expect(s, pos, ':') || !digits(s, pos, 2, minute))
      return std::nullopt;
    if (expect(s, pos, ':')) {
      if (!digits(s, pos, 2, second)) return std::nullopt;
      if (pos < s.size() && (s[pos] == '.' || s[pos] == ',')) {
        ++pos;
        double scale = 0.1;
        const std::size_t start = pos;
        while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') {
          fraction += (s[pos] - '0') * scale;
          scale *= 0.1;
          ++pos;
        }
        if (pos == start) return std::nullopt;
      }
    }
    if (hour > 23 || minute > 59 || second > 59) return std::nullopt;
    if (pos < s.size()) {
      if (s[pos] == 'Z' || s[pos] == 'z') {
        ++pos;
      } else if (s[pos] == '+' || s[pos] == '-') {
        const int sign = s[pos] == '-' ? -1 : 1;
        ++pos;
        int oh = 0, om = 0;
        if (!digits(s, pos, 2, oh)) return std::nullopt;
        expect(s, pos, ':');
        if (!digits(s, pos, 2, om) || oh > 23 || om > 59) return std::nullopt;
        offset_s = sign * (oh * 3600 + om * 60);
      }
    }
  }
  if (pos != s.size()) return std::nullopt;
  const double whole = static_cast<double>(daysFromCivil(year, month, day) * 86400 + hour * 3600 +
                                           minute * 60 + second - offset_s);
  return whole + fraction;
}

std::string formatIsoTime(double unix_s, int fraction_digits) {
  if (fraction_digits < 0) fraction_digits = 0;
  if (fraction_digits > 6) fraction_digits = 6;
  std::int64_t scale = 1;
  for (int i = 0; i < fraction_digits; ++i) scale *= 10;
  const auto ticks = static_cast<std::int64_t>(std::llround(unix_s * static_cast<double>(scale)));
  std::int64_t secs = ticks / scale;
  std::int64_t frac = ticks % scale;
  if (frac < 0) {
    frac += scale;
    secs -= 1;
  }
  std::int64_t days = secs / 86400;
  std::int64_t sod = secs % 86400;
  if (sod < 0) {
    sod += 86400;
    days -= 1;
  }
  int y = 0;
  unsigned m = 0, d = 0;
  civilFromDays(days, y, m, d);
  char buf[64];
  if (fraction_digits == 0) {
    std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02d:%02d:%02dZ", y, m, d,
                  static_cast<int>(sod / 3600), static_cast<int>(sod / 60 % 60),
                  static_cast<int>(sod % 60));
  } else {
    std::snprintf(buf, sizeof buf, "%04d-%02u-%02uT%02d:%02d:%02d.%0*lldZ", y, m, d,
                  static_cast<int>(sod / 3600), static_cast<int>(sod / 60 % 60),
                  static_cast<int>(sod % 60), fraction_digits, static_cast<long long>(frac));
  }
  return buf;
}

double decimalYear(double unix_s) {
  const auto days = static_cast<std::int64_t>(std::floor(unix_s / 86400.0));
  int y = 0;
  unsigned m = 0, d = 0;
  civilFromDays(days, y, m, d);
  const double start = unixFromCivil(y, 1, 1);
  const double end = unixFromCivil(y + 1, 1, 1);
  return y + (unix_s - start) / (end - start);
}

bool hasTimeZone(std::string_view text) {
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  if (text.empty()) return false;
  if (text.back() == 'Z' || text.back() == 'z') return true;
  // "±hh:mm" or "±hhmm" after the clock: the sign sits 5 or 6 characters from the end, past
  // the date's own '-' signs (position 10 at the earliest).
  for (std::size_t back : {6, 5, 3}) {
    if (text.size() <= back + 10) continue;
    const char sign = text[text.size() - back];
    if (sign == '+' || sign == '-') return true;
  }
  return false;
}

double unixFromDecimalYear(double decimal_year) {
  const double year = std::floor(decimal_year);
  const double start = unixFromCivil(static_cast<int>(year), 1, 1);
  const double end = unixFromCivil(static_cast<int>(year) + 1, 1, 1);
  return start + (decimal_year - year) * (end - start);
}

}  // namespace auvmag
