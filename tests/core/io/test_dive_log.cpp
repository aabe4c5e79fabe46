// Reading docs/spec.md §1 dive logs: values, times, layout variants, multi-file streams, format
// files.
#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "common/time.hpp"
#include "common/units.hpp"
#include "io/dive_log.hpp"

using namespace auvmag;
using namespace auvmag::io;
using Catch::Matchers::Contains;

namespace {

const std::string kData = std::string(AUVMAG_TEST_DATA_DIR) + "/io/";
// 2022-10-12T09:00:00Z
constexpr double kT0 = 1665565200.0;

DiveLog readText(const std::string& text, const ReadOptions& options = {}) {
  return readDiveLogFromBuffers({{"mem.csv", text}}, options);
}

bool hasWarning(const DiveLog& log, const std::string& part) {
  for (const auto& w : log.report.warnings)
    if (w.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE(
    "docs/spec.md §1 layout variants: BOM, comments, CRLF, quotes, case, spaces, extra column") {
  const DiveLog log = readDiveLog({kData + "spec_variants.csv"});
  REQUIRE(log.size() == 3);
  // Microseconds survive: 0.100250 s after the first sample.
  CHECK(std::llround((log.time_s[1] - kT0) * 1e6) == 100250);
  CHECK(log.time_s[0] == kT0);
  CHECK(log.lat_deg[1] == Approx(43.500001).epsilon(1e-12));
  CHECK(log.lon_deg[2] == Approx(5.250004).epsilon(1e-12));
  CHECK(log.depth_m[1] == 12.6);
  CHECK(log.altitude_m[2] == 30.2);
  CHECK(log.mag_x_nT[0] == 20000.5);
  CHECK(log.mag_y_nT[0] == -1000.25);
  CHECK(log.mag_z_nT[0] == 40000.125);
  CHECK(log.temp_degC[1] == 12.1);
  CHECK(log.f_ref_nT[2] == 45002.0);
  // heading -5 is normalised into [0, 360)
  CHECK(log.heading_deg[2] == Approx(355.0));
  CHECK(log.pitch_deg[1] == 1.5);
  CHECK(log.roll_deg[2] == -3.0);
  REQUIRE(log.line.size() == 3);
  CHECK(log.line[0] == 0);
  CHECK(log.line[1] == 0);
  CHECK(log.line[2] == -1);
  REQUIRE(log.line_names == std::vector<std::string>{"L1"});
  CHECK(log.report.rows_read == 3);
  CHECK(log.report.rows_skipped == 0);
  CHECK(hasWarning(log, "ignored unknown columns: sound_speed"));
  CHECK(log.channelNames() == std::vector<std::string>{"time", "lat", "lon", "depth", "altitude",
                                                       "heading", "pitch", "roll", "mag_x", "mag_y",
                                                       "mag_z", "line", "temp", "f_ref"});
}

TEST_CASE("Unix-second times keep sub-millisecond resolution") {
  const DiveLog log =
      readText("time,mag_x,mag_y,mag_z\n1665565200.000125,1,2,3\n1665565200.000250,4,5,6\n");
  REQUIRE(log.size() == 2);
  CHECK(std::llround((log.time_s[0] - kT0) * 1e6) == 125);
  CHECK(std::llround((log.time_s[1] - kT0) * 1e6) == 250);
  CHECK(log.mag_z_nT[1] == 6);
  CHECK(!log.hasPosition());
}

TEST_CASE("Time format is detected per file") {
  const DiveLog log = readDiveLogFromBuffers(
      {{"mag.csv",
        "time,mag_x,mag_y,mag_z\n2022-10-12T09:00:00Z,1,2,3\n2022-10-12T09:00:01Z,1,2,3\n"},
       {"nav.csv", "time,depth\n1665565200,10\n1665565201,20\n"}});
  REQUIRE(log.size() == 2);
  CHECK(log.depth_m[0] == 10);
  CHECK(log.depth_m[1] == 20);
}

TEST_CASE("Position-free magnav log loads 1000 samples with f_ref") {
  const DiveLog log = readDiveLog({std::string(AUVMAG_TEST_DATA_DIR) + "/magnav/sgl_flux_a.csv"});
  REQUIRE(log.size() == 1000);
  CHECK(!log.hasPosition());
  REQUIRE(log.f_ref_nT.size() == 1000);
  CHECK(log.f_ref_nT[0] == 50518.445);
  CHECK(log.mag_x_nT[0] == -38915.713);
  CHECK(log.mag_z_nT[2] == -18116.637);
  CHECK(log.time_s[0] == parseIsoTime("2020-06-29T16:00:00.000Z").value());
  CHECK(log.report.rows_skipped == 0);
  const LogSummary s = summarize(log);
  CHECK(s.samples == 1000);
  CHECK(s.rate_Hz == Approx(10.0).epsilon(1e-6));
  CHECK(s.end_s - s.start_s == Approx(99.9).epsilon(1e-9));
  CHECK(!s.has_bbox);
  CHECK(s.columns == std::vector<std::string>{"time", "mag_x", "mag_y", "mag_z", "f_ref"});
}

TEST_CASE("Multi-file: streams, interpolation, angles, labels and gaps") {
  // nav_b is given before nav_a: the stream is sorted by first time.
  const DiveLog log = readDiveLog({kData + "multi/mag.csv", kData + "multi/nav_b.csv",
                                   kData + "multi/nav_a.csv", kData + "multi/attitude.csv"});
  REQUIRE(log.size() == 100);
  CHECK(log.report.rows_read == 100 + 3 + 5 + 11);
  CHECK(log.report.rows_skipped == 0);
  CHECK(log.mag_x_nT[5] == 20005);

  // Linear midpoint: lat 43.000 at 0 s and 43.001 at 1 s -> 43.0005 at 0.5 s.
  CHECK(log.lat_deg[5] == Approx(43.0005).epsilon(1e-12));
  CHECK(log.lon_deg[5] == Approx(5.001).epsilon(1e-12));
  CHECK(log.depth_m[15] == Approx(11.5));
  // Exactly on a nav sample at the edge of the gap.
  CHECK(log.depth_m[40] == Approx(14.0));
  CHECK(log.depth_m[80] == Approx(18.0));
  // 4 s -> 8 s is a gap longer than 2 s: 4.1 .. 7.9 s have no value.
  CHECK(std::isnan(log.depth_m[41]));
  CHECK(std::isnan(log.lat_deg[79]));
  CHECK(log.depth_m[85] == Approx(18.5));

  // Heading 350° at 0 s, 10° at 1 s: 0° at 0.5 s, not 180°.
  CHECK(log.heading_deg[5] == Approx(0.0).margin(1e-9));
  // 0.2 s: unit vectors (cos, sin) of −10° and +10° weighted 0.8/0.2.
  const double ten = auvmag::degToRad(10.0);
  const double expected = 360.0 + auvmag::radToDeg(std::atan2(-0.6 * std::sin(ten), std::cos(ten)));
  // (Times near 1.7e9 s carry 0.24 µs of rounding: the weight is 0.2 to ~1e-6.)
  CHECK(log.heading_deg[2] == Approx(expected).margin(1e-4));
  CHECK(log.heading_deg[35] == Approx(0.0).margin(1e-9));
  for (double h : log.heading_deg)
    if (!std::isnan(h)) CHECK((h >= 0 && h < 360));
  CHECK(log.pitch_deg[5] == Approx(0.5).epsilon(1e-9));
  CHECK(log.roll_deg[15] == Approx(-1.5).epsilon(1e-9));
  // Attitude ends at 9.5 s: 9.6 .. 9.9 s are outside its span.
  CHECK(log.heading_deg[95] == Approx(70.0));
  CHECK(std::isnan(log.heading_deg[96]));
  CHECK(std::isnan(log.heading_deg[99]));

  // Labels: the previous record's value; empty in gaps.
  REQUIRE(log.line_names == std::vector<std::string>{"L2", "L1"});
  CHECK(log.line[0] == 1);
  CHECK(log.line[25] == 1);   // 2.5 s: L1 from the 2 s record
  CHECK(log.line[35] == -1);  // 3.5 s: empty id
  CHECK(log.line[50] == -1);  // in the gap
  CHECK(log.line[85] == 0);   // L2

  // The gaps, with their spans.
  REQUIRE(log.report.gaps.size() == 2);
  const StreamGap& nav = log.report.gaps[0];
  CHECK(nav.file == kData + "multi/nav_a.csv");
  CHECK(nav.channels == "lat,lon,depth,line");
  CHECK(nav.samples == 39);
  CHECK(nav.start_s == Approx(kT0 + 4.1).epsilon(1e-15));
  CHECK(nav.end_s == Approx(kT0 + 7.9).epsilon(1e-15));
  const StreamGap& att = log.report.gaps[1];
  CHECK(att.channels == "heading,pitch,roll");
  CHECK(att.samples == 4);
  CHECK(att.start_s == Approx(kT0 + 9.6).epsilon(1e-15));
  CHECK(hasWarning(
      log, "no value for 39 samples from 2022-10-12T09:00:04.100Z to 2022-10-12T09:00:07.900Z"));
  CHECK(hasWarning(log, "outside its time span"));

  const LogSummary s = summarize(log);
  CHECK(s.has_bbox);
  CHECK(s.lat_min_deg == Approx(43.0));
  // The box is over the samples: the last one, 9.9 s, lies between the nav fixes at 9 and 10 s.
  CHECK(s.lat_max_deg == Approx(43.0099).margin(1e-9));
  CHECK(s.lon_max_deg == Approx(5.0198).margin(1e-9));
  CHECK(s.depth_min_m == Approx(10.0));
  CHECK(s.depth_max_m == Approx(19.9).margin(1e-6));
  CHECK(s.gaps.empty());
}

TEST_CASE("A longer max_gap_s bridges the navigation gap") {
  ReadOptions options;
  options.max_gap_s = 5;
  const DiveLog log = readDiveLog(
      {kData + "multi/mag.csv", kData + "multi/nav_a.csv", kData + "multi/nav_b.csv"}, options);
  // 6 s lies halfway between 4 s (depth 14) and 8 s (depth 18).
  CHECK(log.depth_m[60] == Approx(16.0));
  CHECK(log.report.gaps.empty());
}

TEST_CASE("Files of one stream that overlap: rows not after the previous file are skipped") {
  const DiveLog log =
      readDiveLogFromBuffers({{"a.csv", "time,mag_x,mag_y,mag_z\n1,1,1,1\n2,2,2,2\n3,3,3,3\n"},
                              {"b.csv", "time,mag_x,mag_y,mag_z\n2.5,9,9,9\n3,9,9,9\n4,4,4,4\n"}});
  // The stream is a then b (first times 1 s, 2.5 s); b's rows at or before a's end (3 s) go.
  REQUIRE(log.size() == 4);
  CHECK(log.time_s == std::vector<double>{1, 2, 3, 4});
  CHECK(log.report.rows_read == 6);
  CHECK(log.report.rows_skipped == 2);
  REQUIRE(log.report.skipped.size() == 2);
  CHECK(log.report.skipped[0].file == "b.csv");
  CHECK(log.report.skipped[0].line == 2);
  CHECK(log.report.skipped[0].column == 1);
  CHECK(log.report.skipped[1].line == 3);
}

TEST_CASE("Two streams with magnetometer columns are ambiguous") {
  try {
    readDiveLogFromBuffers({{"a.csv", "time,mag_x,mag_y,mag_z\n1,1,1,1\n"},
                            {"b.csv", "time,mag_x,mag_y,mag_z,depth\n1,1,1,1,1\n"}});
    FAIL("no exception");
  } catch (const InputError& e) {
    CHECK(e.file() == "b.csv");
    CHECK(e.line() == 1);
    CHECK_THAT(e.reason(), Contains("ambiguous"));
  }
}

TEST_CASE("Format file: names, scale, offset, decimal comma, unix ms") {
  ReadOptions options;
  options.format = kData + "foreign_format.json";
  const DiveLog log = readDiveLog({kData + "foreign.csv"}, options);
  REQUIRE(log.size() == 2);
  CHECK(log.time_s[0] == Approx(kT0 + 0.0005).epsilon(1e-15));
  CHECK(std::llround((log.time_s[1] - kT0) * 1e6) == 100500);
  CHECK(log.mag_x_nT[0] == Approx(20500.0));        // 20,5 µT × 1000
  CHECK(log.mag_y_nT[0] == Approx(-1250.0 + 5.0));  // −1,25 µT × 1000 + 5
  CHECK(log.mag_z_nT[1] == Approx(40.25));          // plain name: no scale
  CHECK(log.depth_m[1] == Approx(12.75));
  CHECK(log.report.rows_skipped == 0);
}

TEST_CASE(
    "Format file given as text, and a renamed channel no longer answers to its docs/spec.md §1 "
    "name") {
  const TextInput format{"layout.json", R"({"columns": {"mag_x": "Bx"}, "time": "t"})"};
  const DiveLog log = readDiveLogFromBuffers(
      {{"m.csv", "t,Bx,mag_y,mag_z,mag_x\n10,1.5,2,3,99\n11,2.5,2,3,99\n"}}, {}, nullptr, &format);
  REQUIRE(log.size() == 2);
  CHECK(log.time_s[1] == 11);
  CHECK(log.mag_x_nT[1] == 2.5);
  CHECK(hasWarning(log, "ignored unknown columns: mag_x"));
}

TEST_CASE("Semicolon- and tab-separated files are read with a warning") {
  const DiveLog semi = readDiveLog({kData + "bad/semicolon.csv"});
  REQUIRE(semi.size() == 2);
  CHECK(semi.mag_y_nT[1] == 1001.25);
  CHECK(hasWarning(semi, "delimiter ';' detected"));
  const DiveLog tab = readDiveLog({kData + "bad/tab.csv"});
  REQUIRE(tab.size() == 2);
  CHECK(tab.mag_z_nT[0] == 40000.75);
  CHECK(tab.time_s[1] == Approx(kT0 + 0.1).epsilon(1e-15));
  CHECK(hasWarning(tab, "delimiter tab detected"));
}

TEST_CASE("Progress reaches 1 and cancellation stops the read") {
  std::string text = "time,mag_x,mag_y,mag_z\n";
  for (int i = 0; i < 5000; ++i) text += std::to_string(i) + ",1,2,3\n";
  std::vector<double> fractions;
  Progress progress([&](double f, const std::string&) { fractions.push_back(f); });
  const DiveLog log = readDiveLogFromBuffers({{"p.csv", text}}, {}, &progress);
  CHECK(log.size() == 5000);
  REQUIRE(fractions.size() >= 50);
  CHECK(fractions.size() <= 200);
  CHECK(fractions.back() == 1.0);
  for (std::size_t i = 1; i < fractions.size(); ++i) CHECK(fractions[i] >= fractions[i - 1]);

  Progress cancelling([&](double f, const std::string&) {
    if (f > 0.3) cancelling.cancel();
  });
  CHECK_THROWS_AS(readDiveLogFromBuffers({{"p.csv", text}}, {}, &cancelling), Cancelled);
}

TEST_CASE("summarize: median rate, time gaps, bounding box ignoring NaN") {
  DiveLog log;
  log.time_s = {0, 0.5, 1.0, 1.5, 5.0, 5.5};
  log.lat_deg = {10, std::nan(""), 11, 12, 9, 10};
  log.lon_deg = {20, 30, std::nan(""), 21, 22, 19};
  log.depth_m = {std::nan(""), 5, 6, 7, 8, 4};
  log.mag_x_nT = log.mag_y_nT = log.mag_z_nT = std::vector<double>(6, 1.0);
  const LogSummary s = summarize(log, 2.0);
  CHECK(s.samples == 6);
  CHECK(s.rate_Hz == Approx(2.0));
  REQUIRE(s.gaps.size() == 1);
  CHECK(s.gaps[0].first == 1.5);
  CHECK(s.gaps[0].second == 5.0);
  CHECK(s.has_bbox);
  CHECK(s.lat_min_deg == 9);
  CHECK(s.lat_max_deg == 12);  // lat 11 has no lon: still the max is 12
  CHECK(s.lon_min_deg == 19);
  CHECK(s.lon_max_deg == 22);  // lon 30 has no lat
  CHECK(s.depth_min_m == 4);
  CHECK(s.depth_max_m == 8);
  CHECK(s.columns ==
        std::vector<std::string>{"time", "lat", "lon", "depth", "mag_x", "mag_y", "mag_z"});
}

TEST_CASE("each sample knows the file and line it was read from, across files and overlaps") {
  ReadOptions lenient;
  lenient.max_skipped_pct = 100;
  // b.csv starts with a row inside a.csv's span: dropped, so b's first sample is its line 3.
  const DiveLog log = readDiveLogFromBuffers(
      {{"b.csv", "time,mag_x,mag_y,mag_z\n2.5,1,1,1\n4,4,4,4\n5,5,5,5\n"},
       {"a.csv", "# comment\ntime,mag_x,mag_y,mag_z\n1,1,1,1\n\n2,2,2,2\n3,3,3,3\n"}},
      lenient);
  REQUIRE(log.size() == 5);
  CHECK(log.sourcePlace(0) == "a.csv:3");
  CHECK(log.sourcePlace(1) == "a.csv:5");
  CHECK(log.sourcePlace(2) == "a.csv:6");
  CHECK(log.sourcePlace(3) == "b.csv:3");
  CHECK(log.sourcePlace(4) == "b.csv:4");
  CHECK(log.sourcePlace(5).empty());
}

TEST_CASE("the source lines of a long log are a few runs, not one entry per sample") {
  std::string text = "time,mag_x,mag_y,mag_z\n";
  for (int i = 1; i <= 100000; ++i) {
    text += std::to_string(i) + (i == 40000 ? ",x,1,1\n" : ",1,1,1\n");
    if (i == 70000) text += "\n";
  }
  const DiveLog log = readDiveLogFromBuffers({{"long.csv", text}});
  REQUIRE(log.size() == 99999);
  // Lines 2…40000, the bad row, 40002…70001, the blank line, 70003…: three runs.
  CHECK(log.source.runs() == 3);
  CHECK(log.sourcePlace(0) == "long.csv:2");
  CHECK(log.sourcePlace(39997) == "long.csv:39999");
  CHECK(log.sourcePlace(39998) == "long.csv:40000");
  CHECK(log.sourcePlace(39999) == "long.csv:40002");
  CHECK(log.sourcePlace(69998) == "long.csv:70001");
  CHECK(log.sourcePlace(69999) == "long.csv:70003");
  CHECK(log.sourcePlace(99998) == "long.csv:100002");
}
