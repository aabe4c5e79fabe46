#include "common/format.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>

namespace auvmag {
namespace {

constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
constexpr std::uint64_t kPow10Int[] = {1,      10,      100,      1000,      10000,
                                       100000, 1000000, 10000000, 100000000, 1000000000};

// |v|·10^decimals rounded in double arithmetic: to_chars' exact rounding costs most of a large
// writer's time. The product is within a relative 2⁻⁵³ of the exact one, so unless it lies that
// near a tie (or beyond 2⁵³, where it is no longer exact to the unit) its rounding is the exact
// value's and the digits are "%.Nf"'s; false otherwise, and to_chars decides.
bool appendFixedFast(std::string& out, double v, int decimals) {
  if (decimals < 0 || decimals > 9) return false;
  const double scaled = std::abs(v) * kPow10[decimals];
  if (!(scaled < 0x1p52)) return false;
  const double below = std::floor(scaled);
  const double fraction = scaled - below;  // exact: both are doubles of the same binade or less
  if (!(std::abs(fraction - 0.5) > scaled * 0x1p-51)) return false;
  const auto units = static_cast<std::uint64_t>(fraction > 0.5 ? below + 1 : below);
  const std::uint64_t whole = units / kPow10Int[decimals];
  std::uint64_t part = units % kPow10Int[decimals];
  char buf[32];
  char* p = buf;
  if (std::signbit(v)) *p++ = '-';
  p = std::to_chars(p, buf + sizeof buf, whole).ptr;
  if (decimals > 0) {
    *p++ = '.';
    for (int k = decimals - 1; k >= 0; --k, part /= 10) p[k] = static_cast<char>('0' + part % 10);
    p += decimals;
  }
  out.append(buf, p);
  return true;
}

}  // namespace

void appendFixed(std::string& out, double v, int decimals, std::string_view missing) {
  if (!std::isfinite(v)) {
    out += missing;
    return;
  }
  if (appendFixedFast(out, v, decimals)) return;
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
