#include "io/dive_log.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <sstream>

#include "common/error.hpp"
#include "common/statistics.hpp"
#include "common/time.hpp"
#include "io/csv_tokenizer.hpp"
#include "io/file_parser.hpp"
#include "io/format_spec.hpp"
#include "io/resample.hpp"

namespace auvmag::io {
namespace {

using ChannelMember = std::vector<double> DiveLog::*;

// The DiveLog member of each numeric channel (nullptr for time and line).
constexpr std::array<ChannelMember, kChannelCount> kMembers = {nullptr,
                                                               &DiveLog::lat_deg,
                                                               &DiveLog::lon_deg,
                                                               &DiveLog::depth_m,
                                                               &DiveLog::altitude_m,
                                                               &DiveLog::heading_deg,
                                                               &DiveLog::pitch_deg,
                                                               &DiveLog::roll_deg,
                                                               &DiveLog::mag_x_nT,
                                                               &DiveLog::mag_y_nT,
                                                               &DiveLog::mag_z_nT,
                                                               nullptr,
                                                               &DiveLog::temp_degC,
                                                               &DiveLog::f_ref_nT};

constexpr double kReadShare = 0.9;  // of the progress bar; resampling takes the rest

/// Files with the same columns, concatenated in time order.
struct Stream {
  std::vector<ParsedFile*> files;
  std::vector<Channel> channels;
  std::vector<Channel> stored;  ///< the channels read (ParsedFile::stored)
  std::vector<double> time_s;
  std::array<std::vector<double>, kChannelCount> values;
  std::vector<std::int32_t> line;
  SourceLines source;

  const ParsedFile& first() const { return *files.front(); }
  bool hasMag() const { return std::any_of(channels.begin(), channels.end(), isMag); }
  std::string channelList() const {
    std::string s;
    for (Channel c : channels) s += (s.empty() ? "" : ",") + std::string(channelName(c));
    return s;
  }
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

FilePtr openFile(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, 0, "cannot read: is a directory, not a file");
  FilePtr f(std::fopen(path.c_str(), "rb"));
  if (!f) throw InputError(path, 0, 0, std::string("cannot open: ") + std::strerror(errno));
  return f;
}

std::string readSmallFile(const std::string& path) {
  const FilePtr f = openFile(path);
  std::string text;
  char chunk[65536];
  std::size_t n = 0;
  while ((n = std::fread(chunk, 1, sizeof chunk, f.get())) > 0) text.append(chunk, n);
  if (std::ferror(f.get())) throw InputError(path, 0, 0, "cannot read: I/O error");
  return text;
}

FormatSpec loadFormat(const ReadOptions& options, const TextInput* format) {
  if (format) return parseFormatSpec(format->text, format->name);
  if (options.format.empty()) return FormatSpec::spec();
  const std::string text = readSmallFile(options.format);
  return parseFormatSpec(text, options.format);
}

void appendOrDropOverlap(Stream& s, ParsedFile& f, IssueLog& issues) {
  std::size_t first_kept = 0;
  if (!s.time_s.empty()) {
    const double last = s.time_s.back();
    while (first_kept < f.time_s.size() && f.time_s[first_kept] <= last) {
      issues.skip(f.index, f.name, f.source.line(first_kept), f.time_column,
                  "timestamp " + formatIsoTime(f.time_s[first_kept], 6) +
                      " not after the end of the previous file of the same stream (" +
                      s.files[s.files.size() - 2]->name + ", " + formatIsoTime(last, 6) + ")");
      ++first_kept;
    }
  }
  auto append = [first_kept](auto& to, auto& from) {
    if (to.empty() && first_kept == 0) {
      to = std::move(from);
    } else {
      to.insert(to.end(), from.begin() + static_cast<std::ptrdiff_t>(first_kept), from.end());
    }
    from.clear();
    from.shrink_to_fit();
  };
  append(s.time_s, f.time_s);
  s.source.append(f.source, first_kept);
  f.source = {};
  for (Channel c : f.stored) {
    if (c == Channel::line)
      append(s.line, f.line);
    else
      append(s.values[static_cast<std::size_t>(c)], f.values[static_cast<std::size_t>(c)]);
  }
}

std::vector<Stream> groupStreams(std::vector<ParsedFile>& files, IssueLog& issues) {
  std::vector<Stream> streams;
  for (ParsedFile& f : files) {
    auto it = std::find_if(streams.begin(), streams.end(),
                           [&](const Stream& s) { return s.channels == f.channels; });
    if (it == streams.end()) {
      streams.push_back({});
      it = streams.end() - 1;
      it->channels = f.channels;
      it->stored = f.stored;
    }
    it->files.push_back(&f);
  }
  for (Stream& s : streams) {
    // A windowed read may keep no row of a file: its first usable time orders it then.
    auto start = [](const ParsedFile* f) {
      return f->time_s.empty() ? f->first_time_s : f->time_s.front();
    };
    std::stable_sort(s.files.begin(), s.files.end(),
                     [&](const ParsedFile* a, const ParsedFile* b) { return start(a) < start(b); });
    std::vector<ParsedFile*> order = s.files;
    s.files.clear();
    for (ParsedFile* f : order) {
      s.files.push_back(f);
      appendOrDropOverlap(s, *f, issues);
    }
  }
  return streams;
}

Stream& magnetometerStream(std::vector<Stream>& streams) {
  Stream* mag = nullptr;
  for (Stream& s : streams) {
    if (!s.hasMag()) continue;
    if (mag)
      throw InputError(s.first().name, s.first().header_line, 0,
                       "ambiguous: magnetometer columns in two different streams (" +
                           mag->first().name + ": " + mag->first().columns_found + " and " +
                           s.first().name + ": " + s.first().columns_found +
                           "); give one magnetometer stream");
    mag = &s;
  }
  if (!mag) {
    const ParsedFile& f = streams.front().first();
    throw InputError(f.name, f.header_line, 0,
                     "missing required columns mag_x, mag_y, mag_z (in no file); columns found: " +
                         f.columns_found);
  }
  for (Channel c : {Channel::mag_x, Channel::mag_y, Channel::mag_z}) {
    if (std::find(mag->channels.begin(), mag->channels.end(), c) == mag->channels.end())
      throw InputError(mag->first().name, mag->first().header_line, 0,
                       "missing required column " + std::string(channelName(c)) +
                           "; columns found: " + mag->first().columns_found);
  }
  return *mag;
}

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

void reportGaps(const Stream& s, const std::vector<Bracket>& brackets,
                const std::vector<double>& time_s, double max_gap_s, LoadReport& report) {
  const std::vector<IndexRun> runs = missingRuns(brackets);
  constexpr std::size_t kWarned = 10;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    StreamGap g;
    g.file = s.first().name;
    g.channels = s.channelList();
    g.start_s = time_s[runs[r].first];
    g.end_s = time_s[runs[r].last];
    g.samples = runs[r].last - runs[r].first + 1;
    if (r < kWarned) {
      const bool outside =
          s.time_s.empty() || g.start_s < s.time_s.front() || g.end_s > s.time_s.back();
      std::string why = s.time_s.empty()
                            ? "no row within " + seconds(max_gap_s) + " s of the time windows"
                        : outside ? "outside its time span " + formatIsoTime(s.time_s.front()) +
                                        " to " + formatIsoTime(s.time_s.back())
                                  : "in a gap longer than " + seconds(max_gap_s) + " s";
      report.warnings.push_back(g.file + " (" + g.channels + "): no value for " +
                                std::to_string(g.samples) + " samples from " +
                                formatIsoTime(g.start_s) + " to " + formatIsoTime(g.end_s) + " (" +
                                why + ")");
    } else if (r == kWarned) {
      report.warnings.push_back(g.file + " (" + g.channels +
                                "): " + std::to_string(runs.size() - kWarned) + " more gaps");
    }
    report.gaps.push_back(std::move(g));
  }
}

void validate(const ReadOptions& options) {
  if (!(options.max_gap_s > 0)) throw Error("the maximum gap must be a positive number of seconds");
  if (!(options.max_field_nT > 0)) throw Error("the largest plausible field must be positive (nT)");
  if (!(options.max_skipped_pct >= 0 && options.max_skipped_pct <= 100)) {
    throw Error("the share of rows that may be skipped must be 0 to 100 %");
  }
  for (const TimeInterval& w : options.time_windows)
    if (!(std::isfinite(w.start_s) && std::isfinite(w.end_s) && w.start_s <= w.end_s))
      throw Error("a time window to read must have a start before its end (Unix seconds)");
}

// A file that loses more than a few rows is not the file the user thinks it is (another
// layout, a unit error, corruption): refused, not processed from what is left.
void refuseManySkipped(const std::vector<ParsedFile>& files, const ReadOptions& options,
                       const IssueLog& issues) {
  for (const ParsedFile& f : files) {
    const std::size_t skipped = issues.skipped(f.index);
    // Rows outside the time windows were not examined.
    const std::size_t examined = f.rows_read - f.rows_outside_windows;
    if (examined == 0 || skipped == 0) continue;
    const double pct = 100.0 * double(skipped) / double(examined);
    if (pct <= options.max_skipped_pct) continue;
    const RecordIssue& first = *issues.first(f.index);
    std::ostringstream s;
    s.precision(3);
    s << skipped << " of " << examined << " data rows (" << pct
      << " %) were skipped, more than the " << options.max_skipped_pct
      << " % allowed (--max-skipped); the first: " << first.reason;
    throw InputError(f.name, first.line, first.column, s.str());
  }
}

std::string windowsText(const std::vector<TimeInterval>& windows) {
  std::string text;
  for (const TimeInterval& w : windows)
    text += (text.empty() ? "" : ", ") + formatIsoTime(w.start_s) + " to " + formatIsoTime(w.end_s);
  return text;
}

void refuseEmptyWindows(const Stream& mag, const ReadOptions& options) {
  if (!mag.time_s.empty()) return;
  std::string files;
  for (const ParsedFile* f : mag.files) files += (files.empty() ? "" : ", ") + f->name;
  throw Error("no magnetometer sample of " + files + " lies in the time windows read (" +
              windowsText(options.time_windows) + "); check the windows against the log's times");
}

DiveLog assemble(std::vector<ParsedFile>& files, const ReadOptions& options, IssueLog& issues,
                 LineNames& names, const Progress* progress) {
  refuseManySkipped(files, options, issues);
  DiveLog log;
  LoadReport& report = log.report;
  for (const ParsedFile& f : files) {
    report.files.push_back(f.name);
    report.rows_read += f.rows_read;
    report.rows_outside_windows += f.rows_outside_windows;
    report.channels_in_files.set(static_cast<std::size_t>(Channel::time));
    for (Channel c : f.channels) report.channels_in_files.set(static_cast<std::size_t>(c));
    report.warnings.insert(report.warnings.end(), f.warnings.begin(), f.warnings.end());
  }
  std::vector<Stream> streams = groupStreams(files, issues);
  Stream& mag = magnetometerStream(streams);
  refuseEmptyWindows(mag, options);
  if (progress) progress->update(kReadShare, "resampling dive log");

  std::array<const Stream*, kChannelCount> source{};
  log.time_s = std::move(mag.time_s);
  log.source = std::move(mag.source);
  auto take = [&](Stream& s, Channel c, const std::vector<Bracket>* brackets) {
    const auto i = static_cast<std::size_t>(c);
    if (source[i]) {
      report.warnings.push_back("column " + std::string(channelName(c)) + " is in " +
                                source[i]->first().name + " and " + s.first().name + ": using " +
                                source[i]->first().name);
      return;
    }
    source[i] = &s;
    if (c == Channel::line) {
      log.line = brackets ? interpolateStep(s.line, *brackets, -1) : std::move(s.line);
      return;
    }
    std::vector<double>& out = log.*kMembers[i];
    if (!brackets)
      out = std::move(s.values[i]);
    else if (isAngle(c))
      out = interpolateAngle(s.values[i], *brackets, c == Channel::heading);
    else
      out = interpolateLinear(s.values[i], *brackets);
  };
  for (Channel c : mag.stored) take(mag, c, nullptr);
  for (Stream& s : streams) {
    if (&s == &mag || s.stored.empty()) continue;
    const std::vector<Bracket> brackets = bracketTimes(s.time_s, log.time_s, options.max_gap_s);
    for (Channel c : s.stored) take(s, c, &brackets);
    reportGaps(s, brackets, log.time_s, options.max_gap_s, report);
    if (progress) progress->checkCancelled();
  }
  for (double& h : log.heading_deg)
    if (std::isfinite(h)) h = wrap360(h);
  log.line_names = names.release();
  issues.finish(report);
  if (progress) progress->update(1.0, "dive log read");
  return log;
}

}  // namespace

std::vector<std::string> DiveLog::channelNames() const {
  std::vector<std::string> names = {"time"};
  for (std::size_t i = 1; i < kChannelCount; ++i) {
    const bool present = i == static_cast<std::size_t>(Channel::line)
                             ? !line.empty()
                             : !(this->*kMembers[i]).empty();
    if (present) names.emplace_back(channelName(static_cast<Channel>(i)));
  }
  return names;
}

DiveLog readDiveLogFromBuffers(const std::vector<TextInput>& inputs, const ReadOptions& options,
                               const Progress* progress, const TextInput* format) {
  if (inputs.empty()) throw Error("no dive-log file given");
  validate(options);
  const FormatSpec spec = loadFormat(options, format);
  std::size_t total = 0;
  for (const TextInput& in : inputs) total += in.text.size();
  ByteProgress bytes(progress, total, kReadShare);
  IssueLog issues(options.strict);
  LineNames names;
  std::vector<ParsedFile> files;
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    LineReader lines(inputs[i].text);
    files.push_back(parseLogFile(inputs[i].name, lines, inputs[i].text.size(), options, i, spec,
                                 issues, names, bytes));
    bytes.fileDone(inputs[i].text.size());
  }
  return assemble(files, options, issues, names, progress);
}

DiveLog readDiveLog(const std::vector<std::string>& paths, const ReadOptions& options,
                    const Progress* progress) {
  if (paths.empty()) throw Error("no dive-log file given");
  validate(options);
  const FormatSpec spec = loadFormat(options, nullptr);
  std::size_t total = 0;
  std::vector<std::size_t> sizes;
  for (const std::string& p : paths) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(p, ec);
    sizes.push_back(ec ? 0 : static_cast<std::size_t>(size));
    total += sizes.back();
  }
  ByteProgress bytes(progress, total, kReadShare);
  IssueLog issues(options.strict);
  LineNames names;
  std::vector<ParsedFile> files;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    // Streamed in blocks: memory holds the parsed columns, not the text.
    const FilePtr f = openFile(paths[i]);
    LineReader lines(f.get(), paths[i]);
    files.push_back(
        parseLogFile(paths[i], lines, sizes[i], options, i, spec, issues, names, bytes));
    bytes.fileDone(lines.position());
  }
  return assemble(files, options, issues, names, progress);
}

// Sizes, not capacities: the parser reserves generously, and the address space reserved and
// never written takes no memory (shrinking to fit would copy every channel and raise the peak).
std::size_t DiveLog::heldBytes() const {
  std::size_t bytes = time_s.size() * sizeof(double) + line.size() * sizeof(std::int32_t);
  for (const ChannelMember m : kMembers)
    if (m) bytes += (this->*m).size() * sizeof(double);
  for (const std::string& name : line_names) bytes += sizeof(std::string) + name.capacity();
  return bytes + source.heldBytes();
}

std::string DiveLog::sourcePlace(std::size_t i) const {
  if (i >= source.size() || source.file(i) >= report.files.size()) return "";
  return formatLocation(report.files[source.file(i)], source.line(i), 0);
}

LogSummary summarize(const DiveLog& log, double max_gap_s) {
  LogSummary s;
  s.samples = log.size();
  // A read of some channels still names every column the files have.
  if (log.report.channels_in_files.any()) {
    for (std::size_t i = 0; i < kChannelCount; ++i)
      if (log.report.channels_in_files[i]) s.columns.emplace_back(channelName(Channel(i)));
  } else {
    s.columns = log.channelNames();
  }
  if (log.time_s.empty()) return s;
  s.start_s = log.time_s.front();
  s.end_s = log.time_s.back();
  std::vector<double> dt;
  dt.reserve(log.size());
  for (std::size_t i = 1; i < log.size(); ++i) {
    const double d = log.time_s[i] - log.time_s[i - 1];
    dt.push_back(d);
    if (d > max_gap_s) s.gaps.emplace_back(log.time_s[i - 1], log.time_s[i]);
  }
  const double interval_s = median(std::move(dt));
  if (interval_s > 0) s.rate_Hz = 1.0 / interval_s;
  auto range = [](const std::vector<double>& v, double& lo, double& hi) {
    lo = std::numeric_limits<double>::infinity();
    hi = -lo;
    for (double x : v)
      if (std::isfinite(x)) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    return lo <= hi;
  };
  if (log.hasPosition()) {
    bool lat_ok = false, lon_ok = false;
    double lat_lo = 0, lat_hi = 0, lon_lo = 0, lon_hi = 0;
    // Only samples with both coordinates define the box.
    lat_lo = lon_lo = std::numeric_limits<double>::infinity();
    lat_hi = lon_hi = -lat_lo;
    for (std::size_t i = 0; i < log.size(); ++i) {
      if (!std::isfinite(log.lat_deg[i]) || !std::isfinite(log.lon_deg[i])) continue;
      lat_lo = std::min(lat_lo, log.lat_deg[i]);
      lat_hi = std::max(lat_hi, log.lat_deg[i]);
      lon_lo = std::min(lon_lo, log.lon_deg[i]);
      lon_hi = std::max(lon_hi, log.lon_deg[i]);
      lat_ok = lon_ok = true;
    }
    if (lat_ok && lon_ok) {
      s.has_bbox = true;
      s.lat_min_deg = lat_lo;
      s.lat_max_deg = lat_hi;
      s.lon_min_deg = lon_lo;
      s.lon_max_deg = lon_hi;
    }
  }
  double d_lo = 0, d_hi = 0;
  if (range(log.depth_m, d_lo, d_hi)) {
    s.depth_min_m = d_lo;
    s.depth_max_m = d_hi;
  }
  return s;
}

}  // namespace auvmag::io
