#include "io/file_parser.hpp"

#include <fast_float/fast_float.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <optional>
#include <tuple>

#include "common/error.hpp"
#include "common/time.hpp"
#include "io/csv_tokenizer.hpp"
#include "io/plausibility.hpp"

namespace auvmag::io {

// ---- IssueLog ------------------------------------------------------------------------------

void IssueLog::skip(std::size_t file_index, const std::string& file, std::size_t line,
                    std::size_t column, std::string reason) {
  if (strict_) throw InputError(file, line, column, reason + " (strict mode)");
  if (files_.size() <= file_index) files_.resize(file_index + 1);
  PerFile& f = files_[file_index];
  ++f.count;
  ++total_;
  if (f.listed.size() < LoadReport::kMaxListedIssues)
    f.listed.push_back({file, line, column, std::move(reason)});
}

const RecordIssue* IssueLog::first(std::size_t file_index) const {
  if (file_index >= files_.size() || files_[file_index].listed.empty()) return nullptr;
  return &*std::min_element(
      files_[file_index].listed.begin(), files_[file_index].listed.end(),
      [](const RecordIssue& a, const RecordIssue& b) { return a.line < b.line; });
}

std::size_t IssueLog::skipped(std::size_t file_index) const {
  return file_index < files_.size() ? files_[file_index].count : 0;
}

void IssueLog::finish(LoadReport& report) {
  for (PerFile& f : files_) {
    if (f.count == 0) continue;
    std::sort(f.listed.begin(), f.listed.end(),
              [](const RecordIssue& a, const RecordIssue& b) { return a.line < b.line; });
    const RecordIssue& first = f.listed.front();
    report.warnings.push_back(
        std::to_string(f.count) + (f.count == 1 ? " row" : " rows") + " skipped: first at " +
        formatLocation(first.file, first.line, first.column) + " (" + first.reason + ")");
    for (RecordIssue& issue : f.listed) {
      if (report.skipped.size() == LoadReport::kMaxListedIssues) break;
      report.skipped.push_back(std::move(issue));
    }
  }
  report.rows_skipped += total_;
}

// ---- LineNames -----------------------------------------------------------------------------

std::int32_t LineNames::index(std::string_view name) {
  if (name.empty()) return -1;
  // Profile ids change rarely from row to row: avoid the hash lookup for repeats.
  if (last_index_ >= 0 && name == last_) return last_index_;
  last_.assign(name);
  auto [it, inserted] = index_.try_emplace(last_, static_cast<std::int32_t>(names_.size()));
  if (inserted) names_.push_back(last_);
  last_index_ = it->second;
  return last_index_;
}

bool ParsedFile::has(Channel c) const {
  return std::find(channels.begin(), channels.end(), c) != channels.end();
}

void ByteProgress::report(std::size_t bytes) {
  const std::size_t done = base_ + bytes;
  // min: a file may have grown since its size was taken (or had no size, like a pipe).
  progress_->update(span_ * std::min(1.0, static_cast<double>(done) / static_cast<double>(total_)),
                    "reading dive log");
  next_ = done + total_ / 100 + 1;
}

namespace {

// ---- field parsing -------------------------------------------------------------------------

bool parseNumber(std::string_view text, char decimal, double& out) {
  const char* first = text.data();
  const char* last = first + text.size();
  // fast_float, like from_chars, refuses a leading '+'.
  if (first < last && *first == '+') ++first;
  if (first == last) return false;
  const auto r = fast_float::from_chars_advanced(
      first, last, out, fast_float::parse_options(fast_float::chars_format::general, decimal));
  return r.ec == std::errc() && r.ptr == last;
}

bool looksLikeDecimalComma(std::string_view text) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  const std::size_t int_start = i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  if (i == int_start || i >= text.size() || text[i] != ',') return false;
  const std::size_t frac_start = ++i;
  while (i < text.size() && text[i] >= '0' && text[i] <= '9') ++i;
  return i > frac_start && i == text.size();
}

std::string quoted(std::string_view text) {
  constexpr std::size_t kShown = 40;
  std::string s = "\"";
  s.append(text.substr(0, kShown));
  if (text.size() > kShown) s += "…";
  return s + "\"";
}

std::string delimiterName(char d) {
  switch (d) {
    case '\t':
      return "tab";
    case ';':
      return "';'";
    case ',':
      return "','";
    default:
      return std::string("'") + d + "'";
  }
}

[[noreturn]] void refuseBinary(const std::string& file, const TextLine& line, std::size_t at) {
  const auto byte = static_cast<unsigned char>(line.text[at]);
  static const char* kHex = "0123456789ABCDEF";
  const std::string hex = {kHex[byte >> 4], kHex[byte & 15]};
  throw InputError(
      file, line.number, at + 1,
      byte == 0 ? "binary content (NUL byte): not a CSV text file"
                : "binary content (byte 0x" + hex + " is not UTF-8 text): not a CSV text file");
}

[[noreturn]] void refuseLongLine(const std::string& file, const TextLine& line) {
  throw InputError(file, line.number, kMaxLineBytes + 1,
                   "line is longer than the " + std::to_string(kMaxLineBytes) +
                       " bytes allowed (not a dive log, or corrupt)");
}

struct Column {
  int channel = -1;  ///< Channel index, -1 = ignored
};

enum class RowFate { keep, skip, outside_windows };

class FileParser {
 public:
  FileParser(const std::string& name, LineReader& lines, std::size_t size_bytes,
             const ReadOptions& options, std::size_t index, const FormatSpec& format,
             IssueLog& issues, LineNames& names, ByteProgress& progress)
      : name_(name),
        size_bytes_(size_bytes),
        options_(options),
        format_(format),
        issues_(issues),
        names_(names),
        progress_(progress),
        lines_(lines) {
    out_.name = name;
    out_.index = index;
  }

  ParsedFile run() {
    const TextLine header = readHeader();
    mapColumns(header);
    readRows();
    return std::move(out_);
  }

 private:
  TextLine readHeader() {
    bool comments = false;
    while (auto line = lines_.next()) {
      if (line->too_long) refuseLongLine(name_, *line);
      if (auto bad = findInvalidText(line->text)) refuseBinary(name_, *line, *bad);
      const std::string_view t = trim(line->text);
      if (t.empty()) continue;
      if (t.front() == '#') {
        comments = true;
        continue;
      }
      return *line;
    }
    if (comments) throw InputError(name_, 1, 0, "no header line: the file holds only comments");
    throw InputError(name_, 1, 1, "empty file: no header line and no data");
  }

  void mapColumns(const TextLine& header) {
    out_.header_line = header.number;
    delimiter_ = format_.delimiter;
    bool detected = false;
    if (delimiter_ == 0) {
      delimiter_ = detectDelimiter(header.text);
      detected = delimiter_ != ',';
    }
    splitFields(header.text, delimiter_, fields_);
    columns_.assign(fields_.size(), Column{});
    std::array<std::size_t, kChannelCount> seen{};
    std::vector<std::string> unknown;
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      const std::string original = unquote(fields_[i]);
      const std::string name = toLower(trim(original));
      if (!out_.columns_found.empty()) out_.columns_found += ", ";
      out_.columns_found += original;
      const auto channel = format_.channelForColumn(name);
      if (!channel) {
        unknown.push_back(original.empty() ? "(unnamed column " + std::to_string(i + 1) + ")"
                                           : original);
        continue;
      }
      const auto c = static_cast<std::size_t>(*channel);
      if (seen[c])
        throw InputError(name_, header.number, i + 1,
                         "column \"" + original + "\" appears twice (columns " +
                             std::to_string(seen[c]) + " and " + std::to_string(i + 1) + ")");
      seen[c] = i + 1;
      columns_[i].channel = static_cast<int>(c);
    }
    const auto time_index = static_cast<std::size_t>(Channel::time);
    if (!seen[time_index]) {
      const std::string& tname = format_.columns[time_index].name;
      std::string what = "missing required column time";
      if (tname != "time") what += " (named \"" + tname + "\" by " + format_.source + ")";
      throw InputError(name_, header.number, 0, what + "; columns found: " + out_.columns_found);
    }
    out_.time_column = seen[time_index];
    for (std::size_t c = 1; c < kChannelCount; ++c) {
      if (!seen[c]) continue;
      out_.channels.push_back(static_cast<Channel>(c));
      if (options_.channels[c]) out_.stored.push_back(static_cast<Channel>(c));
    }
    setWindows();
    if (!unknown.empty()) {
      std::string w = name_ + ": ignored unknown columns: ";
      for (std::size_t i = 0; i < unknown.size(); ++i) w += (i ? ", " : "") + unknown[i];
      out_.warnings.push_back(w);
    }
    if (detected) {
      check_decimal_commas_ = format_.decimal != ',';
      out_.warnings.push_back(name_ + ": delimiter " + delimiterName(delimiter_) +
                              " detected from the header (no commas in it)");
    }
  }

  // The magnetometer stream keeps the samples inside the windows; the other streams keep what
  // the interpolation onto those samples reads: every row within max_gap_s of a window.
  void setWindows() {
    const bool magnetometer = std::any_of(out_.channels.begin(), out_.channels.end(), isMag);
    const double margin_s = magnetometer ? 0.0 : options_.max_gap_s;
    for (const TimeInterval& w : options_.time_windows)
      windows_.push_back({w.start_s - margin_s, w.end_s + margin_s});
  }

  bool insideWindows(double t) const {
    return std::any_of(windows_.begin(), windows_.end(),
                       [t](const TimeInterval& w) { return t >= w.start_s && t <= w.end_s; });
  }

  // A ';'- or tab-separated file often writes 1,5 for 1.5; reading that as a number would be
  // wrong, and guessing is unsafe, so the user states it in a format file.
  void refuseDecimalCommas(const TextLine& line) {
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      if (fields_[i].quoted || !looksLikeDecimalComma(fields_[i].text)) continue;
      throw InputError(
          name_, line.number, i + 1,
          "value " + quoted(fields_[i].text) + " has a decimal comma in a " +
              delimiterName(delimiter_) +
              "-separated file; describe the layout in a format file: --format layout.json "
              "with {\"delimiter\": \"" +
              (delimiter_ == '\t' ? std::string("\\t") : std::string(1, delimiter_)) +
              "\", \"decimal\": \",\"}");
    }
  }

  void estimateRows(const TextLine& first) {
    const std::size_t remaining =
        size_bytes_ > lines_.position() ? size_bytes_ - lines_.position() : 0;
    // Reserving address space costs no resident memory until rows are written, so a generous
    // estimate avoids the reallocations (and their 2× peaks) of growing vectors.
    const std::size_t estimate =
        remaining / std::max<std::size_t>(first.text.size() / 2 + 1, 2) + 16;
    out_.time_s.reserve(estimate);
    for (Channel c : out_.stored) {
      if (c == Channel::line)
        out_.line.reserve(estimate);
      else
        out_.values[static_cast<std::size_t>(c)].reserve(estimate);
    }
  }

  void detectTimeFormat(std::string_view text) {
    time_format_ = format_.time_format;
    if (time_format_ != TimeFormat::automatic) return;
    double v = 0;
    time_format_ =
        parseNumber(text, format_.decimal, v) ? TimeFormat::unix_seconds : TimeFormat::iso8601;
  }

  // A whole column in the wrong unit is one mistake, not a million bad rows: refused at once.
  void refuseTimeUnit(const TextLine& line, std::size_t i, std::string_view text, double t) {
    if (t >= kEarliestTime_s && t < kLatestTime_s) return;
    for (const auto& [factor, unit, scale] :
         {std::tuple{1e-3, "milliseconds", "0.001"}, std::tuple{1e-6, "microseconds", "1e-6"}}) {
      const double scaled = t * factor;
      if (scaled >= kEarliestTime_s && scaled < kLatestTime_s) {
        throw InputError(name_, line.number, i + 1,
                         "time " + quoted(text) + " is not a plausible number of Unix seconds (" +
                             formatIsoTime(scaled, 0) + " if it were Unix " + unit +
                             "): give a format file whose time column has \"scale\": " + scale);
      }
    }
  }

  void skip(const TextLine& line, std::size_t column, std::string reason) {
    issues_.skip(out_.index, name_, line.number, column, std::move(reason));
  }

  std::string channelLabel(std::size_t field) const {
    return std::string(channelName(static_cast<Channel>(columns_[field].channel)));
  }

  // Parses one data row into row_; a skipped row has its reason recorded. A windowed read
  // parses the time first, and nothing else of a row outside every window.
  RowFate parseRow(const TextLine& line) {
    splitFields(line.text, delimiter_, fields_);
    constexpr std::size_t kRowsCheckedForDecimalCommas = 20;
    if (check_decimal_commas_ && out_.rows_read <= kRowsCheckedForDecimalCommas)
      refuseDecimalCommas(line);
    const std::size_t time_field = out_.time_column - 1;
    const bool time_first = !windows_.empty() && time_field < fields_.size();
    if (time_first) {
      if (!parseTime(line, time_field, fields_[time_field])) return RowFate::skip;
      if (!insideWindows(row_time_)) return RowFate::outside_windows;
    }
    return parseFields(line, time_first) ? RowFate::keep : RowFate::skip;
  }

  bool parseFields(const TextLine& line, bool time_parsed) {
    const std::size_t expected = columns_.size();
    if (fields_.size() != expected) {
      const std::size_t column = std::min(fields_.size(), expected) + 1;
      if (!line.has_newline && fields_.size() < expected) {
        skip(line, column,
             "truncated last line: " + std::to_string(fields_.size()) + " of " +
                 std::to_string(expected) + " fields and no newline at end of file");
      } else {
        skip(line, column,
             "wrong number of fields: " + std::to_string(fields_.size()) + " instead of " +
                 std::to_string(expected));
      }
      return false;
    }
    line_field_ = kNoField;
    for (std::size_t i = 0; i < expected; ++i) {
      const int ch = columns_[i].channel;
      if (ch < 0) continue;
      const Field& f = fields_[i];
      const auto channel = static_cast<Channel>(ch);
      if (channel == Channel::line) {
        if (findInvalidText(f.text)) {
          skip(line, i + 1, "line id is not UTF-8 text");
          return false;
        }
        line_field_ = i;
        continue;
      }
      if (channel == Channel::time) {
        if (!time_parsed && !parseTime(line, i, f)) return false;
        continue;
      }
      if (f.text.empty()) {
        skip(line, i + 1, "missing value for " + channelLabel(i));
        return false;
      }
      double v = 0;
      if (!parseNumber(f.text, format_.decimal, v)) {
        skip(line, i + 1, "non-numeric value " + quoted(f.text) + " for " + channelLabel(i));
        return false;
      }
      if (!std::isfinite(v)) {
        skip(line, i + 1,
             "value " + quoted(f.text) + " for " + channelLabel(i) + " is not a finite number");
        return false;
      }
      const ColumnSpec& spec = format_.columns[static_cast<std::size_t>(ch)];
      v = v * spec.scale + spec.offset;
      const ValueRange range = plausibleRange(channel, options_.max_field_nT);
      if (!(v >= range.lo && v <= range.hi)) {
        skip(line, i + 1, implausibleMessage(channel, v, range));
        return false;
      }
      row_[static_cast<std::size_t>(ch)] = v;
    }
    // Only rows that are kept name profiles.
    if (line_field_ != kNoField) {
      const Field& f = fields_[line_field_];
      row_line_ = f.has_escaped_quote ? names_.index(unquote(f)) : names_.index(f.text);
    }
    return true;
  }

  bool parseTime(const TextLine& line, std::size_t i, const Field& f) {
    if (f.text.empty()) {
      skip(line, i + 1, "missing time");
      return false;
    }
    if (!time_format_known_) {
      detectTimeFormat(f.text);
      time_format_known_ = true;
    }
    double t = 0;
    if (time_format_ == TimeFormat::iso8601) {
      const auto parsed = parseIsoTime(f.text);
      if (!parsed) {
        skip(line, i + 1,
             "time " + quoted(f.text) + " is not an ISO 8601 time (as in the file's first row)");
        return false;
      }
      t = *parsed;
      if (!have_time_ && !hasTimeZone(f.text)) {
        out_.warnings.push_back(formatLocation(name_, line.number, i + 1) + ": time " +
                                quoted(f.text) +
                                " names no zone (no Z or ±hh:mm): every time was read as UTC");
      }
    } else {
      if (!parseNumber(f.text, format_.decimal, t) || !std::isfinite(t)) {
        skip(line, i + 1,
             "time " + quoted(f.text) +
                 " is not a number of Unix seconds (as in the file's first row)");
        return false;
      }
      const ColumnSpec& spec = format_.columns[static_cast<std::size_t>(Channel::time)];
      t = t * spec.scale + spec.offset;
      if (!have_time_) refuseTimeUnit(line, i, f.text, t);
    }
    if (!(t >= kEarliestTime_s && t < kLatestTime_s)) {
      skip(line, i + 1,
           "time " + quoted(f.text) + " is outside 1900-01-01 to 2100-01-01 (the IGRF's span)");
      return false;
    }
    if (have_time_ && t <= last_time_s_) {
      const std::string previous = " (line " + std::to_string(last_line_) + ")";
      if (t == last_time_s_) {
        skip(line, i + 1, "duplicated timestamp " + formatIsoTime(t, 6) + previous);
      } else {
        skip(line, i + 1,
             "timestamp goes backwards: " + formatIsoTime(t, 6) + " after " +
                 formatIsoTime(last_time_s_, 6) + previous);
      }
      return false;
    }
    row_time_ = t;
    return true;
  }

  void readRows() {
    bool first = true;
    while (auto line = lines_.next()) {
      progress_.at(lines_.position());
      if (line->too_long) refuseLongLine(name_, *line);
      if (const void* nul = std::memchr(line->text.data(), 0, line->text.size()))
        refuseBinary(name_, *line,
                     static_cast<std::size_t>(static_cast<const char*>(nul) - line->text.data()));
      if (trim(line->text).empty()) continue;
      if (first) {
        estimateRows(*line);
        first = false;
      }
      ++out_.rows_read;
      const RowFate fate = parseRow(*line);
      if (fate == RowFate::skip) continue;
      if (!have_time_) out_.first_time_s = row_time_;
      have_time_ = true;
      last_time_s_ = row_time_;
      last_line_ = line->number;
      if (fate == RowFate::outside_windows) {
        ++out_.rows_outside_windows;
        continue;
      }
      out_.time_s.push_back(row_time_);
      out_.source.push(static_cast<std::uint16_t>(out_.index),
                       static_cast<std::uint32_t>(line->number));
      for (Channel c : out_.stored) {
        if (c == Channel::line)
          out_.line.push_back(row_line_);
        else
          out_.values[static_cast<std::size_t>(c)].push_back(row_[static_cast<std::size_t>(c)]);
      }
    }
    if (out_.rows_read == 0)
      throw InputError(name_, out_.header_line, 0, "header only: no data rows after the header");
    if (!have_time_) {
      const RecordIssue& first_issue = *issues_.first(out_.index);
      throw InputError(name_, first_issue.line, first_issue.column,
                       "nothing usable: all " + std::to_string(out_.rows_read) +
                           " data rows were skipped; the first: " + first_issue.reason);
    }
  }

  const std::string& name_;
  std::size_t size_bytes_;
  const ReadOptions& options_;
  const FormatSpec& format_;
  IssueLog& issues_;
  LineNames& names_;
  ByteProgress& progress_;
  LineReader& lines_;
  bool check_decimal_commas_ = false;
  ParsedFile out_;
  char delimiter_ = ',';
  std::vector<Column> columns_;
  std::vector<TimeInterval> windows_;  ///< ReadOptions::time_windows, widened for this stream
  std::vector<Field> fields_;
  TimeFormat time_format_ = TimeFormat::automatic;
  bool time_format_known_ = false;
  std::array<double, kChannelCount> row_{};
  double row_time_ = 0;
  // The last row with a usable time, kept or outside the windows: time order is checked on it.
  bool have_time_ = false;
  double last_time_s_ = 0;
  std::size_t last_line_ = 0;
  std::int32_t row_line_ = -1;
  static constexpr std::size_t kNoField = static_cast<std::size_t>(-1);
  std::size_t line_field_ = kNoField;
};

}  // namespace

ParsedFile parseLogFile(const std::string& name, LineReader& lines, std::size_t size_bytes,
                        const ReadOptions& options, std::size_t index, const FormatSpec& format,
                        IssueLog& issues, LineNames& names, ByteProgress& progress) {
  return FileParser(name, lines, size_bytes, options, index, format, issues, names, progress).run();
}

}  // namespace auvmag::io
