#include "processing/processed_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <unordered_map>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/format.hpp"
#include "common/parallel.hpp"
#include "common/time.hpp"
#include "io/csv_tokenizer.hpp"
#include "io/plausibility.hpp"

namespace auvmag::processing {
namespace {

constexpr std::size_t kNoColumn = static_cast<std::size_t>(-1);
constexpr const char* kFlagColumn = "flag";
constexpr std::size_t kSpecFieldCount = 5;
// The writer's unit of work (rows) and how many units are formatted before they are written:
// the pieces' text is all the writer holds (about 16 MB), whatever the survey's size.
constexpr std::size_t kRowsPerPiece = 8192;
constexpr std::size_t kPiecesPerBatch = 8;

// docs/spec.md §4 columns, in order; the five after `line` are the leading numeric fields.
constexpr const char* kLeading[] = {"time", "lat", "lon", "depth", "line"};
constexpr const char* kSpecFields[] = {"tmi_raw", "tmi_cal", "tmi_filt", "igrf_f", "anomaly"};

/// The header row: the lower-case column names and where each is.
struct Header {
  std::size_t number = 0;
  std::vector<std::string> names;
  std::unordered_map<std::string, std::size_t> index;

  std::size_t require(const std::string& path, const std::string& name) const {
    const auto it = index.find(name);
    if (it == index.end()) {
      throw InputError(path, number, 0, "missing column \"" + name + "\" (docs/spec.md §4)");
    }
    return it->second;
  }
};

Header readHeader(io::LineReader& reader, const std::string& path, std::vector<io::Field>& cells) {
  std::optional<io::TextLine> header;
  while ((header = reader.next())) {
    const std::string_view t = io::trim(header->text);
    if (!t.empty() && t.front() != '#') break;
  }
  if (!header) throw InputError(path, 0, 0, "empty file: no header row");
  if (header->too_long) throw InputError(path, header->number, 0, "header line too long");

  Header h;
  h.number = header->number;
  io::splitFields(header->text, ',', cells);
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const std::string name = io::toLower(io::unquote(cells[c]));
    if (name.empty()) throw InputError(path, header->number, c + 1, "empty column name");
    if (!h.index.emplace(name, c).second) {
      throw InputError(path, header->number, c + 1, "duplicate column \"" + name + "\"");
    }
    h.names.push_back(name);
  }
  return h;
}

/// Where the columns of docs/spec.md §4 and the survey's fields are in a row.
struct Layout {
  std::size_t time, lat, lon, depth, line;
  std::size_t flag = kNoColumn;
  std::vector<std::size_t> field_col;
};

// Field columns: the five of docs/spec.md §4 first, then the extra columns in file order.
Layout layoutOf(const Header& header, const std::string& path, ProcessedSurvey& s) {
  Layout l;
  l.time = header.require(path, "time");
  l.lat = header.require(path, "lat");
  l.lon = header.require(path, "lon");
  l.depth = header.require(path, "depth");
  l.line = header.require(path, "line");
  for (const char* f : kSpecFields) {
    l.field_col.push_back(header.require(path, f));
    s.field_names.push_back(f);
  }
  const auto flag = header.index.find(kFlagColumn);
  if (flag != header.index.end()) l.flag = flag->second;
  const std::vector<std::string>& names = header.names;
  for (std::size_t c = 0; c < names.size(); ++c) {
    bool known = c == l.flag;
    for (const char* n : kLeading) known = known || names[c] == n;
    for (const char* n : kSpecFields) known = known || names[c] == n;
    if (!known) {
      l.field_col.push_back(c);
      s.field_names.push_back(names[c]);
    }
  }
  return l;
}

/// One data row split into cells, read against the header.
struct Row {
  const std::vector<io::Field>& cells;
  const Header& header;
  const std::string& path;
  std::size_t line_number;

  double value(std::size_t c, bool allow_empty) const {
    const std::string_view t = cells[c].text;
    double v = NAN;
    if (t.empty() && allow_empty) return v;
    if (!io::parseWholeNumber(t, v)) {
      throw InputError(path, line_number, c + 1,
                       "\"" + std::string(t.substr(0, 40)) + "\" in column " + header.names[c] +
                           " is not a number");
    }
    return v;
  }
};

double timeOf(const Row& row, std::size_t c_time) {
  const std::string_view tt = row.cells[c_time].text;
  double t = NAN;
  if (!io::parseWholeNumber(tt, t)) {
    const auto iso = parseIsoTime(tt);
    if (!iso) {
      throw InputError(row.path, row.line_number, c_time + 1,
                       "\"" + std::string(tt.substr(0, 40)) + "\" is not an ISO 8601 time");
    }
    t = *iso;
  }
  return t;
}

/// A latitude or longitude cell, refused with its place when beyond ±limit_deg (a NaN is no
/// position, which the readers allow).
double coordinate(const Row& row, std::size_t c, double limit_deg) {
  const double v = row.value(c, true);
  if (std::abs(v) > limit_deg) {
    throw InputError(row.path, row.line_number, c + 1,
                     row.header.names[c] + " \"" + std::string(row.cells[c].text.substr(0, 40)) +
                         "\" is outside ±" + std::to_string(static_cast<int>(limit_deg)) + "°");
  }
  return v;
}

void appendRow(const Row& row, const Layout& l,
               std::unordered_map<std::string, std::int32_t>& line_index, ProcessedSurvey& s) {
  s.time_s.push_back(timeOf(row, l.time));
  // The dive-log reader's limits (io/plausibility), so both readers accept the same positions.
  s.lat_deg.push_back(coordinate(row, l.lat, io::plausibleRange(io::Channel::lat, 0.0).hi));
  s.lon_deg.push_back(coordinate(row, l.lon, io::plausibleRange(io::Channel::lon, 0.0).hi));
  s.depth_m.push_back(row.value(l.depth, true));
  const std::string name = io::unquote(row.cells[l.line]);
  if (name.empty()) {
    s.line.push_back(-1);
  } else {
    const auto [it, added] =
        line_index.emplace(name, static_cast<std::int32_t>(s.line_names.size()));
    if (added) s.line_names.push_back(name);
    s.line.push_back(it->second);
  }
  for (std::size_t k = 0; k < l.field_col.size(); ++k) {
    s.fields[k].push_back(row.value(l.field_col[k], true));
  }
  if (l.flag != kNoColumn) {
    const double f = row.value(l.flag, true);
    if (std::isnan(f)) {
      s.flag.push_back(0);
    } else if (f >= 0 && f <= 255 && f == std::floor(f)) {
      s.flag.push_back(static_cast<std::uint8_t>(f));
    } else {
      throw InputError(row.path, row.line_number, l.flag + 1,
                       "flag \"" + std::string(row.cells[l.flag].text.substr(0, 40)) +
                           "\" is not an integer 0–255 (docs/spec.md §4 flag bits)");
    }
  }
}

void checkSizes(const ProcessedSurvey& survey) {
  const std::size_t n = survey.size();
  auto check = [&](std::size_t size, const std::string& what) {
    if (size != n) {
      throw Error("processed survey: " + what + " has " + std::to_string(size) + " values for " +
                  std::to_string(n) + " samples");
    }
  };
  check(survey.lat_deg.size(), "lat");
  check(survey.lon_deg.size(), "lon");
  check(survey.depth_m.size(), "depth");
  check(survey.line.size(), "line");
  if (survey.fields.size() != survey.field_names.size()) {
    throw Error("processed survey: field names and fields differ in number");
  }
  for (std::size_t k = 0; k < survey.fields.size(); ++k)
    check(survey.fields[k].size(), survey.field_names[k]);
  if (!survey.flag.empty()) check(survey.flag.size(), "flag");
}

// docs/spec.md §4 order: the five §4 fields first (wherever they are held), then the others.
std::vector<std::size_t> fieldOrder(const ProcessedSurvey& survey) {
  std::vector<std::size_t> order;
  for (const char* f : kSpecFields) {
    bool found = false;
    for (std::size_t k = 0; k < survey.field_names.size() && !found; ++k) {
      if (survey.field_names[k] == f) {
        order.push_back(k);
        found = true;
      }
    }
    if (!found) throw Error(std::string("processed survey has no field ") + f);
  }
  for (std::size_t k = 0; k < survey.field_names.size(); ++k) {
    bool spec = false;
    for (const char* f : kSpecFields) spec = spec || survey.field_names[k] == f;
    if (!spec) order.push_back(k);
  }
  return order;
}

/// Writes times as ISO 8601 with a cached date-and-minute prefix: formatting the whole time of
/// every row is the slowest part of the write.
class TimeCell {
  static char digit(unsigned n) { return static_cast<char>('0' + n % 10); }

 public:
  void append(std::string& buf, double t) {
    if (!std::isfinite(t)) return;
    // Round to the millisecond first so 59.9996 s carries into the next minute.
    const double t_ms = std::round(t * 1000.0) / 1000.0;
    const double minute = std::floor(t_ms / 60.0);
    if (minute != prefix_minute_) {
      prefix_minute_ = minute;
      const std::string full = formatIsoTime(minute * 60.0, 3);
      prefix_ = full.substr(0, full.size() - 7);  // "YYYY-MM-DDThh:mm:"
    }
    // t_ms lies within 10⁻⁶ s of a whole millisecond, so rounding gives the digits "%06.3f"
    // would print, without its cost.
    const auto ms = static_cast<unsigned>(std::lround((t_ms - minute * 60.0) * 1000.0));
    const char sec[7] = {digit(ms / 10000), digit(ms / 1000), '.', digit(ms / 100),
                         digit(ms / 10),    digit(ms),        'Z'};
    buf += prefix_;
    buf.append(sec, sizeof sec);
  }

 private:
  double prefix_minute_ = NAN;
  std::string prefix_;
};

void appendFlag(std::string& buf, std::uint8_t flag) {
  if (flag >= 100) buf += static_cast<char>('0' + flag / 100);
  if (flag >= 10) buf += static_cast<char>('0' + flag / 10 % 10);
  buf += static_cast<char>('0' + flag % 10);
}

// The row of sample i after its time cell.
void appendSample(std::string& buf, const ProcessedSurvey& survey, std::size_t i,
                  const std::vector<std::size_t>& order,
                  const std::vector<std::string>& line_cells) {
  buf += ',';
  appendFixed(buf, survey.lat_deg[i], 8);
  buf += ',';
  appendFixed(buf, survey.lon_deg[i], 8);
  buf += ',';
  appendFixed(buf, survey.depth_m[i], 3);
  buf += ',';
  const std::int32_t l = survey.line[i];
  if (l >= 0) {
    if (static_cast<std::size_t>(l) >= line_cells.size()) {
      throw Error("processed survey: line index " + std::to_string(l) + " at sample " +
                  std::to_string(i) + " has no name");
    }
    buf += line_cells[static_cast<std::size_t>(l)];
  }
  for (std::size_t j = 0; j < order.size(); ++j) {
    if (j == kSpecFieldCount && !survey.flag.empty()) {
      buf += ',';
      appendFlag(buf, survey.flag[i]);
    }
    buf += ',';
    appendFixed(buf, survey.fields[order[j]][i], 3);
  }
  if (order.size() == kSpecFieldCount && !survey.flag.empty()) {
    buf += ',';
    appendFlag(buf, survey.flag[i]);
  }
  buf += '\n';
}

// Room for the rows the rest of the file can hold, from the first row's length: reserved
// address space costs no resident memory until it is written, whereas growing vectors copy
// themselves and for a moment need twice their size.
void reserveRows(ProcessedSurvey& s, std::uintmax_t size_bytes, std::size_t position,
                 const io::TextLine& first) {
  const std::size_t remaining = size_bytes > position ? size_bytes - position : 0;
  const std::size_t rows = remaining / std::max<std::size_t>(first.text.size() / 2 + 1, 2) + 16;
  for (auto* column : {&s.time_s, &s.lat_deg, &s.lon_deg, &s.depth_m}) column->reserve(rows);
  for (std::vector<double>& field : s.fields) field.reserve(rows);
  s.line.reserve(rows);
  s.flag.reserve(rows);
}

}  // namespace

const std::vector<double>& ProcessedSurvey::field(const std::string& name) const {
  for (std::size_t k = 0; k < field_names.size(); ++k) {
    if (field_names[k] == name) return fields[k];
  }
  std::string known;
  for (const auto& f : field_names) known += (known.empty() ? "" : ", ") + f;
  throw Error("no field \"" + name + "\" in the processed survey (fields: " + known + ")");
}

ProcessedSurvey readProcessedCsv(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) throw Error("cannot open " + path);
  io::LineReader reader(file.get(), path);

  std::vector<io::Field> cells;
  const Header header = readHeader(reader, path, cells);
  ProcessedSurvey s;
  const Layout layout = layoutOf(header, path, s);
  s.fields.resize(layout.field_col.size());
  std::unordered_map<std::string, std::int32_t> line_index;

  const std::vector<std::string>& names = header.names;
  std::error_code size_error;
  const auto size_bytes = std::filesystem::file_size(path, size_error);
  while (auto line = reader.next()) {
    if (line->too_long) throw InputError(path, line->number, 0, "line too long");
    if (io::trim(line->text).empty()) continue;
    if (s.time_s.empty() && !size_error) reserveRows(s, size_bytes, reader.position(), *line);
    io::splitFields(line->text, ',', cells);
    if (cells.size() != names.size()) {
      throw InputError(
          path, line->number, std::min(cells.size(), names.size()) + 1,
          std::to_string(cells.size()) + " fields, the header has " + std::to_string(names.size()));
    }
    appendRow(Row{cells, header, path, line->number}, layout, line_index, s);
    // Crossings are found between consecutive samples of a profile: rows out of time order
    // would join samples that are not neighbours and invent thousands of crossings.
    const std::size_t n = s.time_s.size();
    if (n >= 2 && s.time_s[n - 1] < s.time_s[n - 2]) {
      throw InputError(path, line->number, layout.time + 1,
                       "time " + formatIsoTime(s.time_s[n - 1], 3) +
                           " is before the previous "
                           "row's " +
                           formatIsoTime(s.time_s[n - 2], 3) +
                           ": processed.csv must be in time order, as `auvmag process` writes "
                           "it; sort the rows by time");
    }
  }
  return s;
}

void writeProcessedCsv(const std::string& path, const ProcessedSurvey& survey) {
  const std::size_t n = survey.size();
  checkSizes(survey);
  const std::vector<std::size_t> order = fieldOrder(survey);
  std::vector<std::string> line_cells;
  for (const auto& name : survey.line_names) line_cells.push_back(io::csvCell(name));

  writeFileAtomically(path, [&](std::ostream& os) {
    std::string buf = "time,lat,lon,depth,line";
    for (std::size_t j = 0; j < order.size(); ++j) {
      if (j == kSpecFieldCount && !survey.flag.empty()) buf += std::string(",") + kFlagColumn;
      buf += "," + io::csvCell(survey.field_names[order[j]]);
    }
    if (order.size() == kSpecFieldCount && !survey.flag.empty())
      buf += std::string(",") + kFlagColumn;
    buf += '\n';
    os.write(buf.data(), static_cast<std::streamsize>(buf.size()));
    // Rows are formatted in pieces on every core, then written in order: formatting is most
    // of the write's CPU, and each piece's text is what one thread would have made.
    std::vector<std::string> pieces(kPiecesPerBatch);
    for (std::size_t batch = 0; batch < n; batch += kPiecesPerBatch * kRowsPerPiece) {
      const std::size_t rows = std::min(n - batch, kPiecesPerBatch * kRowsPerPiece);
      parallelPieces(rows, kRowsPerPiece, [&](std::size_t begin, std::size_t end) {
        std::string& text = pieces[begin / kRowsPerPiece];
        text.clear();
        TimeCell time;
        for (std::size_t i = batch + begin; i < batch + end; ++i) {
          time.append(text, survey.time_s[i]);
          appendSample(text, survey, i, order, line_cells);
        }
      });
      for (std::size_t k = 0; k * kRowsPerPiece < rows; ++k)
        os.write(pieces[k].data(), static_cast<std::streamsize>(pieces[k].size()));
    }
  });
}

}  // namespace auvmag::processing
