#include <catch2/catch.hpp>
#include <cmath>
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
