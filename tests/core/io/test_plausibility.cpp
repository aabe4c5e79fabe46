// Implausible values are refused with their place (docs/spec.md §1.7), a time column in the
// wrong unit or without a zone is named, and a file that loses more than 1 % of its rows is
// refused instead of processed from what is left.
#include <catch2/catch.hpp>
#include <string>

#include "common/error.hpp"
#include "io/dive_log.hpp"

using namespace auvmag;
using namespace auvmag::io;
using Catch::Matchers::Contains;

namespace {

const char* kHeader = "time,lat,lon,depth,heading,pitch,roll,mag_x,mag_y,mag_z,f_ref\n";

std::string row(int second, const std::string& mag_x = "20000", const std::string& depth = "30",
                const std::string& heading = "90", const std::string& pitch = "2",
                const std::string& roll = "1", const std::string& f_ref = "47000") {
  return "2024-05-01T09:00:" + std::string(second < 10 ? "0" : "") + std::to_string(second) +
         "Z,43.0,5.9," + depth + "," + heading + "," + pitch + "," + roll + "," + mag_x +
         ",1000,40000," + f_ref + "\n";
}

ReadOptions lenient() {
  ReadOptions o;
  o.max_skipped_pct = 100;
  return o;
}

}  // namespace

TEST_CASE("each implausible value skips its row, naming line, column and limit") {
  struct Case {
    std::string bad_row, part;
    std::size_t column;
  };
  for (const Case& c : {
           Case{row(1, "1e308"), "mag_x 1e+308 nT is outside the plausible -1e+06 to 1e+06 nT", 8},
           Case{row(1, "20000", "-5000"), "depth -5000 m is outside the plausible -100 to 11000 m",
                4},
           Case{row(1, "20000", "30", "720"),
                "heading 720 deg is outside the plausible -360 to 360", 5},
           Case{row(1, "20000", "30", "90", "95"),
                "pitch 95 deg is outside the plausible -90 to 90", 6},
           Case{row(1, "20000", "30", "90", "2", "200"), "roll 200 deg is outside", 7},
           Case{row(1, "20000", "30", "90", "2", "1", "-5"), "f_ref -5 nT is outside", 11},
           Case{"1850-01-01T00:00:00Z,43.0,5.9,30,90,2,1,20000,1000,40000,47000\n",
                "is outside 1900-01-01 to 2100-01-01", 1},
       }) {
    INFO(c.bad_row);
    const std::string text = kHeader + row(0) + c.bad_row + row(2) + row(3);
    const DiveLog log = readDiveLogFromBuffers({{"p.csv", text}}, lenient());
    CHECK(log.size() == 3);
    REQUIRE(log.report.skipped.size() == 1);
    CHECK(log.report.skipped[0].line == 3);
    CHECK(log.report.skipped[0].column == c.column);
    CHECK_THAT(log.report.skipped[0].reason, Contains(c.part));
  }
}

TEST_CASE("a larger field limit admits a survey beside a large steel object") {
  const std::string text = kHeader + row(0) + row(1, "1500000") + row(2);
  ReadOptions options = lenient();
  CHECK(readDiveLogFromBuffers({{"p.csv", text}}, options).size() == 2);
  options.max_field_nT = 2e6;
  CHECK(readDiveLogFromBuffers({{"p.csv", text}}, options).size() == 3);
  options.max_field_nT = 0;
  CHECK_THROWS_WITH(readDiveLogFromBuffers({{"p.csv", text}}, options),
                    Contains("largest plausible field must be positive"));
}

TEST_CASE("a magnetometer of 1e308 in every row is refused, not processed into empty columns") {
  std::string text = kHeader;
  for (int s = 0; s < 5; ++s) text += row(s, "1e308");
  CHECK_THROWS_WITH(readDiveLogFromBuffers({{"p.csv", text}}, lenient()),
                    Contains("p.csv:2:8: nothing usable: all 5 data rows were skipped"));
}

TEST_CASE("Unix milliseconds or microseconds in the time column are named at the first row") {
  const std::string ms = "time,mag_x,mag_y,mag_z\n1714554000000,1,2,3\n1714554000100,1,2,3\n";
  try {
    readDiveLogFromBuffers({{"ms.csv", ms}}, {});
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.line() == 2);
    CHECK(e.column() == 1);
    CHECK_THAT(e.reason(), Contains("2024-05-01T09:00:00Z if it were Unix milliseconds"));
    CHECK_THAT(e.reason(), Contains("\"scale\": 0.001"));
  }
  const std::string us = "time,mag_x,mag_y,mag_z\n1714554000000000,1,2,3\n";
  CHECK_THROWS_WITH(readDiveLogFromBuffers({{"us.csv", us}}, {}),
                    Contains("if it were Unix microseconds"));
  // Plain Unix seconds of the same instant are read.
  const std::string s = "time,mag_x,mag_y,mag_z\n1714554000,1,2,3\n1714554000.1,1,2,3\n";
  CHECK(readDiveLogFromBuffers({{"s.csv", s}}, {}).size() == 2);
}

TEST_CASE("ISO times without a zone are read as UTC and said to be") {
  const std::string text =
      "time,mag_x,mag_y,mag_z\n2024-05-01T09:00:00,1,2,3\n"
      "2024-05-01T09:00:01,1,2,3\n";
  const DiveLog log = readDiveLogFromBuffers({{"z.csv", text}}, {});
  bool says = false;
  for (const auto& w : log.report.warnings) {
    says |= w.find("z.csv:2:1: time \"2024-05-01T09:00:00\" names no zone") != std::string::npos;
  }
  CHECK(says);
  for (const char* zoned :
       {"2024-05-01T09:00:00Z", "2024-05-01T11:00:00+02:00", "2024-05-01T04:00:00-0500"}) {
    const std::string t = std::string("time,mag_x,mag_y,mag_z\n") + zoned + ",1,2,3\n";
    for (const auto& w : readDiveLogFromBuffers({{"z.csv", t}}, {}).report.warnings) {
      CHECK(w.find("names no zone") == std::string::npos);
    }
  }
}

TEST_CASE("more than 1 % of rows skipped refuses the file; the option raises the share") {
  std::string text = kHeader;
  for (int s = 0; s < 10; ++s) text += s == 4 ? row(s, "abc") : row(s);
  try {
    readDiveLogFromBuffers({{"many.csv", text}}, {});
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.line() == 6);
    CHECK(e.column() == 8);
    CHECK_THAT(e.reason(), Contains("1 of 10 data rows (10 %) were skipped, more than the 1 % "
                                    "allowed (--max-skipped); the first: non-numeric value"));
  }
  ReadOptions options;
  options.max_skipped_pct = 10;
  CHECK(readDiveLogFromBuffers({{"many.csv", text}}, options).size() == 9);
  options.max_skipped_pct = 9.9;
  CHECK_THROWS(readDiveLogFromBuffers({{"many.csv", text}}, options));
  options.max_skipped_pct = 101;
  CHECK_THROWS_WITH(readDiveLogFromBuffers({{"many.csv", text}}, options),
                    Contains("must be 0 to 100 %"));
}
