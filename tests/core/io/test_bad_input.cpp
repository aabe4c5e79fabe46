// Every bad-input case of the issue: file-level refusals with file, line and column, and
// row-level skips that are counted and located. The files are reused by the CLI tests.
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/error.hpp"
#include "io/dive_log.hpp"
#include "test_output.hpp"

using namespace auvmag;
using namespace auvmag::io;
using Catch::Matchers::Contains;

namespace {

const std::string kBad = std::string(AUVMAG_TEST_DATA_DIR) + "/io/bad/";

struct Where {
  std::size_t line, column;
};

// Reads `file` expecting an InputError at `where` whose message contains `part`.
void expectRefused(const std::string& file, Where where, const std::string& part,
                   const ReadOptions& options = {}) {
  INFO(file);
  try {
    readDiveLog({kBad + file}, options);
    FAIL("no exception");
  } catch (const InputError& e) {
    INFO(e.what());
    CHECK(e.file() == kBad + file);
    CHECK(e.line() == where.line);
    CHECK(e.column() == where.column);
    CHECK_THAT(e.reason(), Contains(part));
    CHECK_THAT(std::string(e.what()), Contains(kBad + file + ":" + std::to_string(where.line)));
  }
}

// Reads `file` expecting `skipped` rows skipped, the first at `where`, with `part` in reason.
DiveLog expectSkipped(const std::string& file, std::size_t kept, std::size_t skipped, Where where,
                      const std::string& part) {
  INFO(file);
  // These files are a few rows with one bad: far above the share a real log may lose.
  ReadOptions lenient;
  lenient.max_skipped_pct = 100;
  DiveLog log = readDiveLog({kBad + file}, lenient);
  CHECK(log.size() == kept);
  CHECK(log.report.rows_skipped == skipped);
  CHECK(log.report.rows_read == kept + skipped);
  REQUIRE(log.report.skipped.size() == skipped);
  const RecordIssue& first = log.report.skipped.front();
  CHECK(first.file == kBad + file);
  CHECK(first.line == where.line);
  CHECK(first.column == where.column);
  CHECK_THAT(first.reason, Contains(part));
  const std::string summary = std::to_string(skipped) + (skipped == 1 ? " row" : " rows") +
                              " skipped: first at " + kBad + file + ":" +
                              std::to_string(where.line) + ":" + std::to_string(where.column) +
                              " (" + first.reason + ")";
  bool found = false;
  for (const auto& w : log.report.warnings) found = found || w == summary;
  CHECK(found);

  // Strict mode refuses the same row.
  ReadOptions strict;
  strict.strict = true;
  expectRefused(file, where, part, strict);
  return log;
}

}  // namespace

TEST_CASE("File not found") {
  try {
    readDiveLog({kBad + "does_not_exist.csv"});
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.file() == kBad + "does_not_exist.csv");
    CHECK_THAT(e.reason(), Contains("cannot open") && Contains("No such file"));
  }
  CHECK_THROWS_AS(readDiveLog({kBad}), InputError);  // a directory
}

TEST_CASE("File-level refusals name line and column") {
  expectRefused("empty.csv", {1, 1}, "empty file");
  expectRefused("only_comments.csv", {1, 0}, "only comments");
  expectRefused("header_only.csv", {1, 0}, "header only");
  expectRefused("missing_column.csv", {1, 0},
                "missing required column mag_z; columns found: time, mag_x, mag_y");
  expectRefused("missing_time_column.csv", {1, 0},
                "missing required column time; columns found: t, mag_x, mag_y, mag_z");
  expectRefused("duplicate_column.csv", {1, 5}, "appears twice (columns 2 and 5)");
  expectRefused("binary_garbage.bin", {1, 1}, "binary content (byte 0x89 is not UTF-8 text)");
  expectRefused("invalid_utf8_header.csv", {1, 16}, "byte 0xFF is not UTF-8");
  expectRefused("nul_in_data.csv", {3, 28}, "NUL byte");
  expectRefused("all_rows_skipped.csv", {2, 5}, "all 2 data rows were skipped");
  expectRefused("semicolon_decimal_comma.csv", {2, 2},
                "--format layout.json with {\"delimiter\": \";\", \"decimal\": \",\"}");
}

TEST_CASE("A 5 MB line is refused, naming the line, without reading it as a record") {
  const std::string path =
      (auvmag::testing::freshOutputDir("io_long_line") / "long_line.csv").string();
  {
    std::ofstream out(path, std::ios::binary);
    out << "time,mag_x,mag_y,mag_z\n2022-10-12T09:00:00Z,1,2,3\n";
    out << "2022-10-12T09:00:01Z," << std::string(5'000'000, '7') << ",2,3\n";
  }
  try {
    readDiveLog({path});
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.line() == 3);
    CHECK(e.column() == 1048577);
    CHECK_THAT(e.reason(), Contains("line is longer than the 1048576 bytes allowed"));
  }
  // A file that is one long line: the header itself.
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(2'000'000, 'x');
  }
  try {
    readDiveLog({path});
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.line() == 1);
    CHECK(e.column() == 1048577);
    CHECK_THAT(e.reason(), Contains("longer than"));
  }
  std::filesystem::remove(path);
}

TEST_CASE("Row-level problems are skipped, counted and located") {
  expectSkipped("non_numeric.csv", 2, 1, {3, 5}, "non-numeric value \"abc\" for mag_x");
  expectSkipped("wrong_field_count.csv", 2, 1, {3, 7}, "wrong number of fields: 6 instead of 7");
  expectSkipped("truncated_last_line.csv", 2, 1, {4, 4},
                "truncated last line: 3 of 7 fields and no newline at end of file");
  expectSkipped("duplicate_time.csv", 3, 1, {4, 1},
                "duplicated timestamp 2022-10-12T09:00:00.100000Z (line 3)");
  expectSkipped("backwards_time.csv", 3, 1, {4, 1},
                "timestamp goes backwards: 2022-10-12T09:00:00.100000Z after "
                "2022-10-12T09:00:00.200000Z (line 3)");
  expectSkipped("latitude_out_of_range.csv", 2, 1, {3, 2},
                "lat 95 deg is outside the plausible -90 to 90 deg (latitude)");
  expectSkipped("longitude_out_of_range.csv", 2, 1, {3, 3},
                "lon 400 deg is outside the plausible -360 to 360 deg (longitude)");
  const DiveLog nan =
      expectSkipped("nan_value.csv", 2, 2, {3, 6}, "\"nan\" for mag_y is not a finite number");
  CHECK(nan.report.skipped[1].line == 4);
  CHECK(nan.report.skipped[1].column == 7);
  CHECK_THAT(nan.report.skipped[1].reason, Contains("\"inf\" for mag_z"));
}

TEST_CASE("Skipped rows keep the values of the rows around them") {
  ReadOptions lenient;
  lenient.max_skipped_pct = 100;
  const DiveLog log = readDiveLog({kBad + "non_numeric.csv"}, lenient);
  REQUIRE(log.size() == 2);
  CHECK(log.mag_x_nT == std::vector<double>{20000, 20000});
  CHECK(log.time_s[1] - log.time_s[0] == Approx(0.2).margin(1e-6));
}

TEST_CASE("Bad format files name the format file, line, column and key") {
  auto refused = [](const std::string& format, Where where, const std::string& part) {
    INFO(format);
    ReadOptions options;
    options.format = kBad + format;
    try {
      readDiveLog({kBad + "semicolon.csv"}, options);
      FAIL("no exception");
    } catch (const InputError& e) {
      INFO(e.what());
      CHECK(e.file() == kBad + format);
      CHECK(e.line() == where.line);
      CHECK(e.column() == where.column);
      CHECK_THAT(e.reason(), Contains(part));
    }
  };
  refused("format_syntax_error.json", {4, 3}, "not valid JSON");
  refused("format_unknown_key.json", {3, 3}, "key \"delimeter\": unknown key");
  refused("format_unknown_channel.json", {4, 5}, "key \"mag_q\": not a docs/spec.md §1 channel");
  refused("format_bad_scale.json", {3, 29}, "key \"scale\": expected a number");
  refused("does_not_exist.json", {0, 0}, "cannot open");
}

// Found by tests/fuzz: nlohmann throws out_of_range (not parse_error) for this while parsing.
TEST_CASE("A number too large for a double in a format file is located") {
  const TextInput format{"layout.json",
                         "{\n  \"columns\": {\"mag_x\": {\"name\": \"Bx\", \"scale\": 1E99999}}}"};
  try {
    readDiveLogFromBuffers({{"m.csv", "time,Bx,mag_y,mag_z\n1,2,3,4\n"}}, {}, nullptr, &format);
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.file() == "layout.json");
    CHECK(e.line() == 2);
    CHECK(e.column() == 48);
    CHECK_THAT(e.reason(), Contains("number overflow"));
  }
}
