#include <catch2/catch.hpp>

#include "common/time.hpp"

using auvmag::decimalYear;
using auvmag::formatIsoTime;
using auvmag::parseIsoTime;

TEST_CASE("ISO 8601 times parse to Unix seconds") {
  // 2022-10-12T09:00:00Z = 1665565200 (date -u -d 2022-10-12T09:00:00Z +%s).
  REQUIRE(parseIsoTime("2022-10-12T09:00:00Z").value() == 1665565200.0);
  REQUIRE(parseIsoTime("2022-10-12T09:00:00.100Z").value() == Approx(1665565200.1).epsilon(1e-15));
  REQUIRE(parseIsoTime("2022-10-12 09:00:00").value() == 1665565200.0);
  REQUIRE(parseIsoTime("2022-10-12T11:00:00+02:00").value() == 1665565200.0);
  REQUIRE(parseIsoTime("2022-10-12").value() == 1665532800.0);
  REQUIRE(parseIsoTime("1970-01-01T00:00:00Z").value() == 0.0);
  REQUIRE(parseIsoTime("1969-12-31T23:59:59Z").value() == -1.0);
}

TEST_CASE("microseconds survive a round trip") {
  const double t = parseIsoTime("2024-02-29T23:59:59.123456Z").value();
  REQUIRE(formatIsoTime(t, 6) == "2024-02-29T23:59:59.123456Z");
  REQUIRE(formatIsoTime(t, 3) == "2024-02-29T23:59:59.123Z");
  REQUIRE(formatIsoTime(t, 0) == "2024-02-29T23:59:59Z");
  REQUIRE(formatIsoTime(-0.5, 1) == "1969-12-31T23:59:59.5Z");
}

TEST_CASE("impossible or malformed times are refused") {
  for (const char* bad : {"", "2023-02-29", "2022-13-01", "2022-10-12T24:00:00Z",
                          "2022-10-12T09:60", "2022-10-12T09:00:00.Z", "2022/10/12", "1665565200",
                          "2022-10-12T09:00:00Zjunk", "2022-10-1"}) {
    INFO(bad);
    REQUIRE_FALSE(parseIsoTime(bad).has_value());
  }
}

TEST_CASE("decimal year counts the elapsed fraction of the calendar year") {
  REQUIRE(decimalYear(parseIsoTime("2020-01-01T00:00:00Z").value()) == 2020.0);
  // 2020 is a leap year: 2 July 00:00 is day 183 of 366.
  REQUIRE(decimalYear(parseIsoTime("2020-07-02T00:00:00Z").value()) ==
          Approx(2020.5).epsilon(1e-12));
  REQUIRE(decimalYear(parseIsoTime("2019-12-31T23:59:59Z").value()) ==
          Approx(2020.0 - 1.0 / (365.0 * 86400.0)).epsilon(1e-13));
  REQUIRE(decimalYear(parseIsoTime("1900-01-01T00:00:00Z").value()) == 1900.0);
}
