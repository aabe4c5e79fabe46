#include "geomag/coefficients.hpp"

#include <fast_float/fast_float.h>

#include <charconv>
#include <cmath>
#include <optional>

#include "common/error.hpp"
#include "common/text_position.hpp"

namespace auvmag::geomag {
namespace {

std::optional<double> toDouble(std::string_view s) {
  double v = 0;
  const auto r = fast_float::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<int> toInt(std::string_view s) {
  int v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return std::nullopt;
  return v;
}

// "2025-30" → (2025, 2030); "2025-2030" is accepted too.
std::optional<std::pair<double, double>> svSpan(std::string_view s) {
  const auto dash = s.find('-');
  if (dash == std::string_view::npos || dash == 0) return std::nullopt;
  const auto from = toInt(s.substr(0, dash));
  const auto to = toInt(s.substr(dash + 1));
  if (!from || !to || *to < 0) return std::nullopt;
  const std::size_t to_digits = s.size() - dash - 1;
  int end = *to;
  if (to_digits == 2) {
    end = *from - *from % 100 + *to;
    if (end <= *from) end += 100;
  } else if (to_digits != 4) {
    return std::nullopt;
  }
  if (end <= *from) return std::nullopt;
  return std::make_pair(double(*from), double(end));
}

// The table read so far, with what the rows still to come are checked against.
struct TableParser {
  explicit TableParser(const std::string& source) : name(source) {}

  const std::string& name;
  CoefficientTable table;
  bool have_header = false;
  bool have_sv = false;
  // Line number of each coefficient's row (0 = not seen), for duplicate and missing checks.
  std::vector<std::size_t> g_line = std::vector<std::size_t>(kCoefficientCount, 0);
  std::vector<std::size_t> h_line = std::vector<std::size_t>(kCoefficientCount, 0);

  void header(const std::vector<TextField>& fields, std::size_t line_no);
  void row(const std::vector<TextField>& fields, std::string_view line, std::size_t line_no);
  void readValues(const std::vector<TextField>& fields, std::string_view line, std::size_t line_no,
                  const std::string& label, bool is_g, int k);
  void checkComplete(std::size_t line_no) const;
};

void TableParser::header(const std::vector<TextField>& fields, std::size_t line_no) {
  if (have_header) throw InputError(name, line_no, 1, "second 'g/h n m' header line");
  if (fields.size() < 4 || fields[1].text != "n" || fields[2].text != "m")
    throw InputError(name, line_no, 1, "header must read 'g/h n m <epochs…>'");
  for (std::size_t k = 3; k < fields.size(); ++k) {
    if (const auto epoch = toDouble(fields[k].text)) {
      if (have_sv) throw InputError(name, line_no, fields[k].column, "epoch after the SV column");
      if (!table.epochs_yr.empty() && *epoch <= table.epochs_yr.back())
        throw InputError(name, line_no, fields[k].column,
                         "epochs must increase ('" + std::string(fields[k].text) + "')");
      table.epochs_yr.push_back(*epoch);
    } else if (const auto span = svSpan(fields[k].text);
               span && k + 1 == fields.size() && !table.epochs_yr.empty()) {
      if (span->first != table.epochs_yr.back())
        throw InputError(
            name, line_no, fields[k].column,
            "SV column '" + std::string(fields[k].text) + "' does not start at the last epoch");
      have_sv = true;
      table.sv_end_yr = span->second;
    } else {
      throw InputError(name, line_no, fields[k].column,
                       "expected an epoch (e.g. 2025.0) or a final SV column (e.g. 2025-30), "
                       "found '" +
                           std::string(fields[k].text) + "'");
    }
  }
  if (table.epochs_yr.empty()) throw InputError(name, line_no, 4, "no epochs in the header");
  if (!have_sv) table.sv_end_yr = table.epochs_yr.back();
  table.g_nT.assign(table.epochs_yr.size(), std::vector<double>(kCoefficientCount, 0.0));
  table.h_nT = table.g_nT;
  if (have_sv) {
    table.g_sv_nT_per_yr.assign(kCoefficientCount, 0.0);
    table.h_sv_nT_per_yr.assign(kCoefficientCount, 0.0);
  }
  have_header = true;
}

void TableParser::row(const std::vector<TextField>& fields, std::string_view line,
                      std::size_t line_no) {
  const std::string_view kind = fields[0].text;
  if (kind != "g" && kind != "h")
    throw InputError(name, line_no, fields[0].column,
                     "expected 'g', 'h', a 'g/h n m' header or a '#' comment, found '" +
                         std::string(kind) + "'");
  if (!have_header)
    throw InputError(name, line_no, 1, "coefficient row before the 'g/h n m' header");
  const bool is_g = kind == "g";
  if (fields.size() < 3) throw InputError(name, line_no, line.size() + 1, "missing degree/order");
  const auto n = toInt(fields[1].text);
  if (!n || *n < 1 || *n > kMaxDegree)
    throw InputError(name, line_no, fields[1].column,
                     "degree must be an integer from 1 to " + std::to_string(kMaxDegree) +
                         ", found '" + std::string(fields[1].text) + "'");
  const auto m = toInt(fields[2].text);
  if (!m || *m < (is_g ? 0 : 1) || *m > *n)
    throw InputError(name, line_no, fields[2].column,
                     "order must be an integer from " + std::string(is_g ? "0" : "1") +
                         " to the degree " + std::to_string(*n) + ", found '" +
                         std::string(fields[2].text) + "'");
  const int k = coefficientIndex(*n, *m);
  auto& seen = is_g ? g_line : h_line;
  const std::string label =
      std::string(kind) + "(" + std::to_string(*n) + "," + std::to_string(*m) + ")";
  if (seen[k] != 0)
    throw InputError(
        name, line_no, 1,
        "duplicate coefficient " + label + " (first on line " + std::to_string(seen[k]) + ")");
  seen[k] = line_no;
  readValues(fields, line, line_no, label, is_g, k);
  table.degree = std::max(table.degree, *n);
}

void TableParser::readValues(const std::vector<TextField>& fields, std::string_view line,
                             std::size_t line_no, const std::string& label, bool is_g, int k) {
  const std::size_t expected = table.epochs_yr.size() + (have_sv ? 1 : 0);
  if (fields.size() - 3 != expected) {
    const std::size_t column =
        fields.size() - 3 > expected ? fields[3 + expected].column : line.size() + 1;
    throw InputError(name, line_no, column,
                     label + ": expected " + std::to_string(expected) + " values, found " +
                         std::to_string(fields.size() - 3));
  }
  for (std::size_t e = 0; e < expected; ++e) {
    const TextField& f = fields[3 + e];
    const auto value = toDouble(f.text);
    if (!value)
      throw InputError(name, line_no, f.column,
                       label + ": not a number: '" + std::string(f.text) + "'");
    if (e < table.epochs_yr.size())
      (is_g ? table.g_nT : table.h_nT)[e][k] = *value;
    else
      (is_g ? table.g_sv_nT_per_yr : table.h_sv_nT_per_yr)[k] = *value;
  }
}

void TableParser::checkComplete(std::size_t line_no) const {
  if (!have_header) throw InputError(name, line_no, 0, "no 'g/h n m' header line");
  if (table.degree == 0) throw InputError(name, line_no, 0, "no coefficient rows");
  for (int n = 1; n <= table.degree; ++n)
    for (int m = 0; m <= n; ++m) {
      const int k = coefficientIndex(n, m);
      if (g_line[k] == 0 || (m > 0 && h_line[k] == 0))
        throw InputError(name, 0, 0,
                         std::string("missing coefficient ") + (g_line[k] == 0 ? "g" : "h") + "(" +
                             std::to_string(n) + "," + std::to_string(m) + ")");
    }
}

}  // namespace

CoefficientTable parseCoefficientTable(std::string_view text, const std::string& name) {
  TableParser parser(name);
  std::size_t line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    std::size_t eol = text.find('\n', pos);
    if (eol == std::string_view::npos) eol = text.size();
    std::string_view line = text.substr(pos, eol - pos);
    pos = eol + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);

    const auto fields = splitWhitespace(line);
    if (fields.empty() || fields[0].text[0] == '#') continue;
    const std::string_view kind = fields[0].text;
    if (kind == "c/s") continue;  // column labels (IGRF/DGRF/SV), informative only
    if (kind == "g/h")
      parser.header(fields, line_no);
    else
      parser.row(fields, line, line_no);
  }
  parser.checkComplete(line_no);
  return std::move(parser.table);
}

}  // namespace auvmag::geomag
