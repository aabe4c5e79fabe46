// Reads of some channels (ReadOptions::channels) and of some time windows
// (ReadOptions::time_windows) equal the whole read restricted to them, byte for byte.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "io/dive_log.hpp"

using namespace auvmag;
using namespace auvmag::io;
using Catch::Matchers::Contains;

namespace {

// 2022-10-12T09:00:00Z
constexpr double kT0 = 1665565200.0;

// A docs/spec.md §1 log of every channel at 10 Hz, values with 3 decimals as the simulator
// writes them; heading crosses 360° and the profile id changes every 100 rows.
std::string wholeLog(std::size_t rows) {
  std::string text =
      "time,lat,lon,depth,altitude,heading,pitch,roll,mag_x,mag_y,mag_z,line,temp,f_ref\n";
  char row[320];
  for (std::size_t i = 0; i < rows; ++i) {
    const double x = static_cast<double>(i);
    std::snprintf(
        row, sizeof row, "%.3f,%.7f,%.7f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f,L%zu,%.3f,%.3f\n",
        kT0 + 0.1 * x, 43.1 + 1e-6 * x, 5.2 - 2e-6 * x, 20 + 3 * std::sin(x / 40),
        8.25 + std::cos(x / 30), std::fmod(350 + 0.37 * x, 360.0), 2 * std::sin(x / 17),
        -3 * std::cos(x / 23), 21000 + 40 * std::sin(x / 11), -1200 + 13 * std::cos(x / 7),
        42000 - 25 * std::sin(x / 13), i / 100, 13.5 + 1e-3 * x, 47000.123 + std::sin(x / 5));
    text += row;
  }
  return text;
}

// A navigation stream at 1 Hz beside a magnetometer stream at 10 Hz, with a 4 s gap (longer
// than max_gap_s) from 12 s to 16 s.
std::vector<std::string> twoStreams() {
  std::string mag = "time,mag_x,mag_y,mag_z,heading\n";
  std::string nav = "time,lat,lon,depth,line\n";
  char row[200];
  for (int i = 0; i < 300; ++i) {
    std::snprintf(row, sizeof row, "%.3f,%.3f,%.3f,%.3f,%.3f\n", kT0 + 0.1 * i, 20000 + 0.5 * i,
                  -100 + 0.25 * i, 40000 - 0.125 * i, std::fmod(355 + 0.1 * i, 360.0));
    mag += row;
  }
  for (int s = 0; s <= 30; ++s) {
    if (s > 12 && s < 16) continue;
    std::snprintf(row, sizeof row, "%.3f,%.7f,%.7f,%.3f,P%d\n", kT0 + s, 43 + 1e-5 * s * s,
                  5 + 2e-5 * s, 10 + 0.5 * s, s / 10);
    nav += row;
  }
  return {mag, nav};
}

DiveLog read(const std::vector<std::string>& texts, const ReadOptions& options = {}) {
  std::vector<TextInput> inputs;
  for (std::size_t i = 0; i < texts.size(); ++i)
    inputs.push_back({"f" + std::to_string(i) + ".csv", texts[i]});
  return readDiveLogFromBuffers(inputs, options);
}

template <class T>
bool sameBytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

template <class T>
std::vector<T> pick(const std::vector<T>& v, const std::vector<std::size_t>& indices) {
  if (v.empty()) return v;
  std::vector<T> out;
  for (std::size_t i : indices) out.push_back(v[i]);
  return out;
}

// Calls f(name, a's channel, b's channel) for every per-sample channel of two logs.
template <class F>
void forEachChannel(const DiveLog& a, const DiveLog& b, F f) {
  f(Channel::lat, a.lat_deg, b.lat_deg);
  f(Channel::lon, a.lon_deg, b.lon_deg);
  f(Channel::depth, a.depth_m, b.depth_m);
  f(Channel::altitude, a.altitude_m, b.altitude_m);
  f(Channel::heading, a.heading_deg, b.heading_deg);
  f(Channel::pitch, a.pitch_deg, b.pitch_deg);
  f(Channel::roll, a.roll_deg, b.roll_deg);
  f(Channel::mag_x, a.mag_x_nT, b.mag_x_nT);
  f(Channel::mag_y, a.mag_y_nT, b.mag_y_nT);
  f(Channel::mag_z, a.mag_z_nT, b.mag_z_nT);
  f(Channel::line, a.line, b.line);
  f(Channel::temp, a.temp_degC, b.temp_degC);
  f(Channel::f_ref, a.f_ref_nT, b.f_ref_nT);
}

// The samples of `whole` whose time lies in one of the windows.
std::vector<std::size_t> inWindows(const DiveLog& whole, const std::vector<TimeInterval>& windows) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < whole.size(); ++i)
    for (const TimeInterval& w : windows)
      if (whole.time_s[i] >= w.start_s && whole.time_s[i] <= w.end_s) {
        kept.push_back(i);
        break;
      }
  return kept;
}

std::string profile(const DiveLog& log, std::size_t i) {
  return log.line[i] < 0 ? "" : log.line_names[static_cast<std::size_t>(log.line[i])];
}

void requireRestriction(const DiveLog& whole, const DiveLog& part,
                        const std::vector<TimeInterval>& windows) {
  const std::vector<std::size_t> kept = inWindows(whole, windows);
  REQUIRE(!kept.empty());
  REQUIRE(part.size() == kept.size());
  CHECK(sameBytes(part.time_s, pick(whole.time_s, kept)));
  forEachChannel(whole, part, [&](Channel c, const auto& a, const auto& b) {
    INFO(channelName(c));
    if (c != Channel::line) CHECK(sameBytes(b, pick(a, kept)));
  });
  // A windowed read names only the profiles of its rows: the same names, other indices.
  REQUIRE(part.line.size() == (whole.line.empty() ? 0 : kept.size()));
  for (std::size_t k = 0; k < part.line.size(); ++k) {
    if (profile(part, k) == profile(whole, kept[k])) continue;
    FAIL_CHECK("sample " << k << " on " << profile(part, k));
  }
  for (std::size_t k = 0; k < kept.size(); ++k) {
    if (part.sourcePlace(k) == whole.sourcePlace(kept[k])) continue;
    FAIL_CHECK("sample " << k << " from " << part.sourcePlace(k));
  }
}

}  // namespace

TEST_CASE("A read of some channels equals the whole read's channels; the others stay empty") {
  const std::vector<std::string> texts = {wholeLog(2000)};
  const DiveLog whole = read(texts);
  ReadOptions options;
  options.channels = channelSet({Channel::lat, Channel::lon, Channel::depth, Channel::mag_x,
                                 Channel::mag_y, Channel::mag_z, Channel::line});
  const DiveLog part = read(texts, options);
  REQUIRE(whole.size() == 2000);
  CHECK(sameBytes(part.time_s, whole.time_s));
  int stored = 0;
  forEachChannel(whole, part, [&](Channel c, const auto& a, const auto& b) {
    INFO(channelName(c));
    REQUIRE(a.size() == 2000);
    if (options.channels[static_cast<std::size_t>(c)]) {
      ++stored;
      CHECK(sameBytes(b, a));
    } else {
      CHECK(b.empty());
      CHECK(b.capacity() == 0);
    }
  });
  CHECK(stored == 7);
  CHECK(part.line_names == whole.line_names);
  CHECK(part.sourcePlace(1234) == "f0.csv:1236");
  CHECK(part.report.rows_read == 2000);
  CHECK(part.report.channels_in_files.all());
  // The summary still names every column of the file.
  CHECK(summarize(part).columns == summarize(whole).columns);
  CHECK(part.channelNames().size() == 1 + 7);

  // Without the magnetometer channels the stream holding them still gives the sample times.
  options.channels = channelSet({Channel::depth});
  const DiveLog depth_only = read(texts, options);
  CHECK(sameBytes(depth_only.time_s, whole.time_s));
  CHECK(sameBytes(depth_only.depth_m, whole.depth_m));
  CHECK(depth_only.mag_x_nT.empty());
}

TEST_CASE("A read of some channels checks the others as a whole read does") {
  std::string text = wholeLog(500);
  const std::size_t at = text.find("\n", text.find("\n") + 1) + 1;   // start of the 2nd data row
  const std::size_t comma = text.find(',', text.find(',', at) + 1);  // after lat
  text.insert(comma + 1, "x");                                       // lon "x5.19…"
  CHECK(read({text}).report.rows_skipped == 1);
  ReadOptions options;
  options.channels = channelSet({Channel::mag_x, Channel::mag_y, Channel::mag_z});
  const DiveLog checked = read({text}, options);
  CHECK(checked.size() == 499);
  CHECK(checked.report.rows_skipped == 1);
  CHECK(checked.lon_deg.empty());
}

TEST_CASE("A windowed read equals the whole read restricted to the windows") {
  const std::vector<std::string> texts = {wholeLog(3000)};
  const DiveLog whole = read(texts);
  ReadOptions options;
  // Two windows, one edge on a sample and one between samples; given out of order.
  options.time_windows = {{kT0 + 200.0, kT0 + 230.05}, {kT0 + 12.34, kT0 + 40.0}};
  const DiveLog part = read(texts, options);
  requireRestriction(whole, part, options.time_windows);
  CHECK(part.size() == 277 + 301);
  CHECK(part.report.rows_read == 3000);
  CHECK(part.report.rows_outside_windows == 3000 - part.size());
  CHECK(part.report.rows_skipped == 0);
  CHECK(part.report.warnings.empty());
}

TEST_CASE("A windowed read of two streams interpolates as the whole read, gaps included") {
  const std::vector<std::string> texts = twoStreams();
  const DiveLog whole = read(texts);
  REQUIRE(whole.size() == 300);
  // The second window starts inside the navigation gap; the first ends between fixes.
  for (const std::vector<TimeInterval>& windows :
       {std::vector<TimeInterval>{{kT0 + 2.05, kT0 + 5.55}, {kT0 + 14.0, kT0 + 17.25}},
        std::vector<TimeInterval>{{kT0 + 12.5, kT0 + 13.0}},
        std::vector<TimeInterval>{{kT0 + 0.0, kT0 + 0.0}, {kT0 + 29.85, kT0 + 40.0}}}) {
    ReadOptions options;
    options.time_windows = windows;
    const DiveLog part = read(texts, options);
    requireRestriction(whole, part, windows);
  }
  ReadOptions options;
  options.time_windows = {{kT0 + 14.0, kT0 + 17.25}};
  const DiveLog part = read(texts, options);
  // 14.0 .. 15.9 s lie in the gap: no position, reported as a gap of the navigation stream.
  CHECK(std::isnan(part.lat_deg[0]));
  CHECK(std::isnan(part.depth_m[19]));
  CHECK(part.depth_m[20] == 18.0);
  REQUIRE(part.report.gaps.size() == 1);
  CHECK(part.report.gaps[0].samples == 20);
  CHECK(part.report.gaps[0].channels == "lat,lon,depth,line");
}

TEST_CASE("A windowed read checks a row outside the windows only by its time") {
  std::vector<std::string> lines = {"time,mag_x,mag_y,mag_z"};
  for (int i = 0; i < 400; ++i)
    lines.push_back(std::to_string(static_cast<long long>(kT0) + i) + ",1,2,3");
  lines[11] = std::to_string(static_cast<long long>(kT0) + 10) + ",1,abc,3";    // line 12
  lines[301] = std::to_string(static_cast<long long>(kT0) + 300) + ",1,2";      // line 302
  lines[351] = std::to_string(static_cast<long long>(kT0) + 350) + ",1,2,xyz";  // line 352
  std::string text;
  for (const std::string& l : lines) text += l + "\n";

  ReadOptions whole_options;
  whole_options.strict = true;
  REQUIRE_THROWS_WITH(read({text}, whole_options), Contains("f0.csv:12:3"));

  ReadOptions options;
  options.max_skipped_pct = 100;  // 1 of the 21 rows in the window
  options.time_windows = {{kT0 + 340, kT0 + 360}};
  const DiveLog log = read({text}, options);
  CHECK(log.size() == 20);
  CHECK(log.report.rows_read == 400);
  CHECK(log.report.rows_skipped == 1);
  CHECK(log.report.rows_outside_windows == 379);
  REQUIRE(log.report.skipped.size() == 1);
  CHECK(log.report.skipped[0].line == 352);
  CHECK(log.report.skipped[0].column == 4);
  REQUIRE(log.report.warnings.size() == 1);
  CHECK_THAT(log.report.warnings[0], Contains("first at f0.csv:352:4"));

  // Strict: the bad row far from the window does not stop the read; the one inside does.
  options.strict = true;
  options.time_windows = {{kT0 + 100, kT0 + 200}};
  CHECK(read({text}, options).size() == 101);
  options.time_windows = {{kT0 + 340, kT0 + 360}};
  REQUIRE_THROWS_WITH(read({text}, options), Contains("f0.csv:352:4"));
}

TEST_CASE("A windowed read still checks the time of every row and refuses an empty window") {
  std::string text = "time,mag_x,mag_y,mag_z\n";
  for (int i : {0, 1, 2, 3, 2, 5, 6, 7, 8, 9})
    text += std::to_string(static_cast<long long>(kT0) + i) + ",1,2,3\n";
  ReadOptions options;
  options.max_skipped_pct = 100;  // 1 of the 4 rows whose time is not outside the window
  options.time_windows = {{kT0 + 7, kT0 + 9}};
  const DiveLog log = read({text}, options);
  CHECK(log.size() == 3);
  REQUIRE(log.report.rows_skipped == 1);
  CHECK(log.report.skipped[0].line == 6);
  CHECK_THAT(log.report.skipped[0].reason, Contains("timestamp goes backwards"));

  options.time_windows = {{kT0 + 100, kT0 + 200}};
  REQUIRE_THROWS_WITH(read({text}, options),
                      Contains("no magnetometer sample of f0.csv lies in the time windows"));
  options.time_windows = {{kT0 + 5, kT0 + 4}};
  REQUIRE_THROWS_WITH(read({text}, options), Contains("start before its end"));
}

TEST_CASE("A loaded log holds its samples and nothing more: bytes a sample by channel set") {
  constexpr std::size_t kRows = 20000;
  const std::vector<std::string> texts = {wholeLog(kRows)};
  auto bytesPerSample = [&](const ChannelSet& set) {
    ReadOptions options;
    options.channels = set;
    const DiveLog log = read(texts, options);
    REQUIRE(log.size() == kRows);
    return static_cast<double>(log.heldBytes()) / static_cast<double>(kRows);
  };
  // Every channel: 13 doubles (time and 12 values) and the profile id. The source lines are one
  // run and the 200 profile names a few bytes a sample.
  const double names = 200.0 * (sizeof(std::string) + 15) / kRows;
  CHECK(bytesPerSample(allChannels()) == Approx(13 * 8 + 4 + names).margin(0.5));
  // process's set: time, lat, lon, depth, altitude, mag_x/y/z and line, all double but line.
  // (With depth and altitude as float it would be 60; not done here, see the branch's report.)
  CHECK(bytesPerSample(channelSet({Channel::lat, Channel::lon, Channel::depth, Channel::altitude,
                                   Channel::mag_x, Channel::mag_y, Channel::mag_z,
                                   Channel::line})) == Approx(8 * 8 + 4 + names).margin(0.5));
  // info's set: time, lat, lon, depth.
  CHECK(bytesPerSample(channelSet({Channel::lat, Channel::lon, Channel::depth})) ==
        Approx(4 * 8).margin(0.5));
}
