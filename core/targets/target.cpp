#include "targets/target.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <unordered_map>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/format.hpp"
#include "io/csv_tokenizer.hpp"

namespace auvmag::targets {
namespace {

constexpr const char* kStatusNames[] = {"fitted", "poor_fit", "unresolved", "linear"};
constexpr const char* kReviewNames[] = {"unreviewed", "accepted", "rejected"};

/// One column of targets.csv; `real` names the member of a Real column.
struct ColumnDef {
  TargetColumn column;
  double Target::*real = nullptr;
  int decimals = 0;
  bool required = false;  ///< one of the issue's sixteen columns, which every targets.csv has
};

constexpr ColumnKind kReal = ColumnKind::Real, kInteger = ColumnKind::Integer,
                     kText = ColumnKind::Text;

// docs/spec.md §17.1, in file order.
const std::vector<ColumnDef> kColumns = {
    {{"id", kInteger}, nullptr, 0, true},
    {{"lat", kReal}, &Target::lat_deg, 8, true},
    {{"lon", kReal}, &Target::lon_deg, 8, true},
    {{"easting_m", kReal}, &Target::easting_m, 2, true},
    {{"northing_m", kReal}, &Target::northing_m, 2, true},
    {{"depth_m", kReal}, &Target::depth_m, 2, true},
    {{"burial_m", kReal}, &Target::burial_m, 2, true},
    {{"moment_Am2", kReal}, &Target::moment_Am2, 3, true},
    {{"inclination_deg", kReal}, &Target::inclination_deg, 1, true},
    {{"declination_deg", kReal}, &Target::declination_deg, 1, true},
    {{"amplitude_nT", kReal}, &Target::amplitude_nT, 2, true},
    {{"fit_rms_nT", kReal}, &Target::fit_rms_nT, 2, true},
    {{"sigma_h_m", kReal}, &Target::sigma_h_m, 2, true},
    {{"sigma_depth_m", kReal}, &Target::sigma_depth_m, 2, true},
    {{"n_samples", kInteger}, nullptr, 0, true},
    {{"status", kText}, nullptr, 0, true},
    {{"explained", kReal}, &Target::explained, 3},
    {{"sigma_moment_Am2", kReal}, &Target::sigma_moment_Am2, 3},
    {{"peak_as_nT_per_m", kReal}, &Target::peak_as_nT_per_m, 3},
    {{"euler_depth_m", kReal}, &Target::euler_depth_m, 2},
    {{"picks", kInteger}},
    {{"length_m", kReal}, &Target::length_m, 1},
    {{"azimuth_deg", kReal}, &Target::azimuth_deg, 1},
    {{"review", kText}},
    {{"comment", kText}},
    {{"known_target", kText}},
    {{"known_distance_m", kReal}, &Target::known_distance_m, 2},
};

// The reader takes one record per line, so a comment's line breaks are written as spaces.
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

/// The cell of a column that is not a plain number.
std::string otherCell(const std::string& name, const Target& t) {
  if (name == "id") return std::to_string(t.id);
  if (name == "n_samples") return std::to_string(t.n_samples);
  if (name == "status") return statusName(t.status);
  if (name == "picks") return std::to_string(t.picks);
  if (name == "review") return reviewName(t.review);
  if (name == "comment") return oneLine(t.comment);
  return oneLine(t.known_target);
}

}  // namespace

double distanceToTarget(const Target& t, double e, double n) {
  if (t.trace_m.size() < 2) return std::hypot(e - t.easting_m, n - t.northing_m);
  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < t.trace_m.size(); ++i) {
    const auto& a = t.trace_m[i];
    const auto& b = t.trace_m[i + 1];
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    const double len2 = dx * dx + dy * dy;
    const double s =
        len2 > 0 ? std::clamp(((e - a[0]) * dx + (n - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(e - a[0] - s * dx, n - a[1] - s * dy));
  }
  return best;
}

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

/// The header's columns by lower-case name.
struct Columns {
  std::unordered_map<std::string, std::size_t> index;
  std::size_t line = 0;

  std::optional<std::size_t> find(const std::string& name) const {
    const auto it = index.find(io::toLower(name));
    if (it == index.end()) return std::nullopt;
    return it->second;
  }
};

/// A data row of targets.csv, read cell by cell with the place of any error.
struct RowReader {
  const std::vector<io::Field>& cells;
  const Columns& columns;
  const std::string& path;
  std::size_t line;

  const io::Field* cell(const std::string& name, bool required) const {
    const auto c = columns.find(name);
    if (!c) return nullptr;
    if (*c >= cells.size()) {
      if (!required) return nullptr;
      throw InputError(path, line, *c + 1,
                       "missing field \"" + name + "\": the row has " +
                           std::to_string(cells.size()) + " fields");
    }
    return &cells[*c];
  }
  std::size_t columnOf(const std::string& name) const { return *columns.find(name) + 1; }

  double number(const std::string& name, bool required) const {
    const io::Field* f = cell(name, required);
    if (!f || f->text.empty()) return NAN;
    double v = NAN;
    if (!io::parseWholeNumber(f->text, v))
      throw InputError(
          path, line, columnOf(name),
          "\"" + std::string(f->text.substr(0, 40)) + "\" in column " + name + " is not a number");
    return v;
  }
  std::size_t count(const std::string& name, bool required, std::size_t fallback) const {
    const double v = number(name, required);
    if (std::isnan(v)) {
      if (required) throw InputError(path, line, columnOf(name), "empty " + name);
      return fallback;
    }
    if (v < 0 || v != std::floor(v) || v > 1e12)
      throw InputError(path, line, columnOf(name),
                       name + " \"" + std::to_string(v) + "\" is not a whole number ≥ 0");
    return static_cast<std::size_t>(v);
  }
  std::string text(const std::string& name) const {
    const io::Field* f = cell(name, false);
    return f ? io::unquote(*f) : std::string();
  }
  template <typename T, typename Parse>
  T named(const std::string& name, bool required, T fallback, Parse parse) const {
    const io::Field* f = cell(name, required);
    if (!f || f->text.empty()) {
      if (required) throw InputError(path, line, columnOf(name), "empty " + name);
      return fallback;
    }
    try {
      return parse(io::unquote(*f));
    } catch (const Error& e) {
      throw InputError(path, line, columnOf(name), e.what());
    }
  }
};

Target readRow(const RowReader& row) {
  Target t;
  for (const ColumnDef& d : kColumns)
    if (d.real) t.*d.real = row.number(d.column.name, d.required);
  t.id = static_cast<int>(row.count("id", true, 0));
  t.n_samples = row.count("n_samples", true, 0);
  t.status = row.named("status", true, TargetStatus::Unresolved, parseStatus);
  t.picks = row.count("picks", false, 1);
  t.review = row.named("review", false, Review::Unreviewed, parseReview);
  t.comment = row.text("comment");
  t.known_target = row.text("known_target");
  return t;
}

Columns readHeader(io::LineReader& reader, const std::string& path, std::vector<io::Field>& cells) {
  std::optional<io::TextLine> header;
  while ((header = reader.next()) && io::trim(header->text).empty()) {
  }
  if (!header) throw InputError(path, 0, 0, "empty file: expected the targets.csv header");
  Columns columns;
  columns.line = header->number;
  io::splitFields(header->text, ',', cells);
  for (std::size_t c = 0; c < cells.size(); ++c)
    if (!columns.index.emplace(io::toLower(io::unquote(cells[c])), c).second)
      throw InputError(path, header->number, c + 1,
                       "duplicate column \"" + io::unquote(cells[c]) + "\"");
  for (const ColumnDef& d : kColumns)
    if (d.required && !columns.find(d.column.name))
      throw InputError(
          path, header->number, 0,
          "missing column \"" + std::string(d.column.name) + "\" (docs/spec.md §17.1 targets.csv)");
  return columns;
}

}  // namespace

const char* statusName(TargetStatus status) { return kStatusNames[static_cast<int>(status)]; }

TargetStatus parseStatus(const std::string& name) {
  for (int i = 0; i < 4; ++i)
    if (name == kStatusNames[i]) return static_cast<TargetStatus>(i);
  throw Error("unknown target status \"" + name +
              "\" (expected fitted, poor_fit, unresolved or linear)");
}

const char* reviewName(Review review) { return kReviewNames[static_cast<int>(review)]; }

Review parseReview(const std::string& name) {
  for (int i = 0; i < 3; ++i)
    if (name == kReviewNames[i]) return static_cast<Review>(i);
  throw Error("unknown review \"" + name + "\" (expected unreviewed, accepted or rejected)");
}

std::vector<TargetReview> applyReviews(std::vector<Target>& targets,
                                       const std::vector<TargetReview>& reviews,
                                       double tolerance_m) {
  std::vector<TargetReview> unmatched;
  for (const TargetReview& r : reviews) {
    Target* nearest = nullptr;
    double best = tolerance_m;
    for (Target& t : targets) {
      const double d = distanceToTarget(t, r.easting_m, r.northing_m);
      if (d <= best) {
        best = d;
        nearest = &t;
      }
    }
    if (!nearest) {
      unmatched.push_back(r);
      continue;
    }
    nearest->review = r.review;
    nearest->comment = r.comment;
  }
  return unmatched;
}

const std::vector<TargetColumn>& targetColumns() {
  static const std::vector<TargetColumn> columns = [] {
    std::vector<TargetColumn> c;
    for (const ColumnDef& d : kColumns) c.push_back(d.column);
    return c;
  }();
  return columns;
}

std::vector<std::string> targetCells(const Target& t) {
  std::vector<std::string> cells;
  for (const ColumnDef& d : kColumns)
    cells.push_back(d.real ? formatFixed(t.*d.real, d.decimals) : otherCell(d.column.name, t));
  return cells;
}

void writeTargetList(const std::string& path, const std::vector<Target>& targets) {
  std::vector<const Target*> order;
  for (const Target& t : targets) order.push_back(&t);
  std::stable_sort(order.begin(), order.end(),
                   [](const Target* a, const Target* b) { return a->id < b->id; });
  std::string text;
  for (const ColumnDef& d : kColumns)
    text += (text.empty() ? "" : ",") + std::string(d.column.name);
  text += '\n';
  for (const Target* t : order) {
    const std::vector<std::string> cells = targetCells(*t);
    for (std::size_t k = 0; k < cells.size(); ++k) text += (k ? "," : "") + io::csvCell(cells[k]);
    text += '\n';
  }
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

std::vector<Target> readTargetList(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path, 0, 0, "cannot open the target list");
  io::LineReader reader(file.get(), path);
  std::vector<io::Field> cells;
  const Columns columns = readHeader(reader, path, cells);
  std::vector<Target> targets;
  while (std::optional<io::TextLine> line = reader.next()) {
    if (io::trim(line->text).empty()) continue;
    if (line->too_long) throw InputError(path, line->number, 0, "line too long");
    io::splitFields(line->text, ',', cells);
    targets.push_back(readRow(RowReader{cells, columns, path, line->number}));
  }
  return targets;
}

}  // namespace auvmag::targets
