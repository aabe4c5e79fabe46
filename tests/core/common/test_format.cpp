#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>

#include "common/format.hpp"

using auvmag::appendFixed;
using auvmag::formatFixed;

TEST_CASE("formatFixed prints fixed decimals as %.Nf does and a placeholder for no value") {
  REQUIRE(formatFixed(48123.4567, 3) == "48123.457");
  REQUIRE(formatFixed(-43.123456789, 8) == "-43.12345679");
  REQUIRE(formatFixed(2.0, 0) == "2");
  REQUIRE(formatFixed(0.125, 2) == "0.12");  // an exact tie rounds to even, as printf does
  REQUIRE(formatFixed(-0.001, 2) == "-0.00");
  REQUIRE(formatFixed(1e20, 1) == "100000000000000000000.0");
  REQUIRE(formatFixed(std::numeric_limits<double>::max(), 0).size() == 309);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  REQUIRE(formatFixed(nan, 3).empty());
  REQUIRE(formatFixed(nan, 3, "-") == "-");
  REQUIRE(formatFixed(std::numeric_limits<double>::infinity(), 1, "—") == "—");
}

TEST_CASE("appendFixed extends a row in place, leaving an empty cell for NaN") {
  std::string row = "a,";
  appendFixed(row, 1.5, 3);
  row += ',';
  appendFixed(row, std::nan(""), 3);
  row += ',';
  appendFixed(row, -7.25, 1, "x");
  REQUIRE(row == "a,1.500,,-7.2");
}

TEST_CASE("formatFixed gives %.Nf's digits at and beside decimal ties, at every magnitude") {
  // The fast path rounds |v|·10^N in double arithmetic; near a tie, or past 2^52, printf's
  // exact rounding decides. Checked against snprintf on values of 10^-8 to 10^15, on exact
  // decimal ties (k/2000 with 3 decimals) and on their neighbours one ulp away.
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return state >> 11;
  };
  std::size_t differ = 0;
  char expect[400];
  auto check = [&](double v, int decimals) {
    std::snprintf(expect, sizeof expect, "%.*f", decimals, v);
    if (formatFixed(v, decimals) != expect) ++differ;
  };
  for (int i = 0; i < 200000; ++i) {
    const double unit = static_cast<double>(next()) * 0x1p-53 * 2 - 1;
    check(unit * std::pow(10.0, static_cast<int>(next() % 24) - 8), static_cast<int>(next() % 10));
    const double tie = std::round(unit * 1e6) / 2000.0;
    for (const double v : {tie, std::nextafter(tie, 1e9), std::nextafter(tie, -1e9)}) check(v, 3);
  }
  for (const double v : {4503599627370496.5, 4.5e15, 9.1e15, 0.0005, 1.0005, -0.0, 5e-324})
    for (int decimals = 0; decimals <= 9; ++decimals) check(v, decimals);
  CHECK(differ == 0);
  CHECK(formatFixed(-0.0, 3) == "-0.000");
  CHECK(formatFixed(2.5, 0) == "2");
  CHECK(formatFixed(43.05, 8) == "43.05000000");
}
