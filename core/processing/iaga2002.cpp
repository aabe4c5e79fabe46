#include "processing/iaga2002.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "common/text_position.hpp"
#include "common/time.hpp"
#include "io/csv_tokenizer.hpp"

namespace auvmag::processing {
namespace {

// 99999 (missing) and 88888 (not recorded), written with any number of decimals.
bool isMissing(double v) { return v >= 88887.5; }

// Index within the values (after DATE TIME DOY) of each element, or -1.
struct ElementColumns {
  int ix = -1, iy = -1, iz = -1, ifield = -1, ih = -1;
  std::size_t value_count = 0;

  // F where recorded, else from X Y Z, else from H Z.
  double totalField(const std::vector<double>& v) const {
    double f = ifield >= 0 ? v[static_cast<std::size_t>(ifield)] : NAN;
    if (!std::isfinite(f) && ix >= 0 && iy >= 0 && iz >= 0) {
      f = std::sqrt(v[ix] * v[ix] + v[iy] * v[iy] + v[iz] * v[iz]);
    }
    if (!std::isfinite(f) && ih >= 0 && iz >= 0) f = std::hypot(v[ih], v[iz]);
    return f;
  }
};

// A repeated header updates the columns of the earlier one.
void columnHeader(const std::vector<TextField>& tokens, std::size_t line_no,
                  const std::string& name, ElementColumns& e, BaseStationSeries& s) {
  if (tokens.size() < 4 || tokens[1].text != "TIME" || tokens[2].text != "DOY") {
    throw InputError(name, line_no, tokens[0].column,
                     "column header must be DATE TIME DOY followed by the elements");
  }
  e.value_count = tokens.size() - 3;
  for (std::size_t k = 3; k < tokens.size(); ++k) {
    const char c =
        static_cast<char>(std::toupper(static_cast<unsigned char>(tokens[k].text.back())));
    s.components += c;
    const int v = static_cast<int>(k - 3);
    if (c == 'X') e.ix = v;
    if (c == 'Y') e.iy = v;
    if (c == 'Z') e.iz = v;
    if (c == 'F') e.ifield = v;
    if (c == 'H') e.ih = v;
  }
  if (e.ifield < 0 && !(e.ix >= 0 && e.iy >= 0 && e.iz >= 0) && !(e.ih >= 0 && e.iz >= 0)) {
    throw InputError(
        name, line_no, tokens[3].column,
        "elements " + s.components + " give no total field (need F, or X Y Z, or H Z)");
  }
}

void dataRecord(std::string_view t, std::size_t line_no, const std::string& name,
                const ElementColumns& columns, BaseStationSeries& s) {
  const std::size_t value_count = columns.value_count;
  const auto tokens = splitWhitespace(t);
  if (tokens.size() != 3 + value_count) {
    throw InputError(
        name, line_no, tokens.empty() ? 1 : tokens.back().column,
        std::to_string(tokens.size()) + " fields, expected " + std::to_string(3 + value_count));
  }
  const std::string stamp = std::string(tokens[0].text) + "T" + std::string(tokens[1].text) + "Z";
  const auto time = parseIsoTime(stamp);
  if (!time) {
    throw InputError(name, line_no, tokens[0].column,
                     "\"" + std::string(tokens[0].text) + " " + std::string(tokens[1].text) +
                         "\" is not a date and time");
  }
  if (!s.time_s.empty() && !(*time > s.time_s.back())) {
    throw InputError(name, line_no, tokens[0].column, "time not after the previous record");
  }
  std::vector<double> v(value_count);
  for (std::size_t k = 0; k < value_count; ++k) {
    if (!io::parseWholeNumber(tokens[3 + k].text, v[k])) {
      throw InputError(name, line_no, tokens[3 + k].column,
                       "\"" + std::string(tokens[3 + k].text) + "\" is not a number");
    }
    if (isMissing(v[k])) v[k] = NAN;
  }
  s.time_s.push_back(*time);
  s.total_nT.push_back(columns.totalField(v));
}

}  // namespace

BaseStationSeries parseIaga2002(const std::string& text, const std::string& name) {
  BaseStationSeries s;
  io::LineReader reader(text);
  bool have_columns = false;
  ElementColumns columns;
  while (auto line = reader.next()) {
    const std::string_view t = io::trim(line->text);
    if (t.empty()) continue;
    if (t.back() == '|') {
      const auto tokens = splitWhitespace(t.substr(0, t.size() - 1));
      if (tokens.empty()) continue;
      if (tokens[0].text == "DATE") {
        columnHeader(tokens, line->number, name, columns, s);
        have_columns = true;
      } else if (tokens[0].text == "IAGA" && tokens.size() >= 3 && tokens[1].text == "CODE") {
        s.station = std::string(tokens[2].text);
      }
      continue;
    }
    if (!have_columns) {
      throw InputError(name, line->number, 1,
                       "data record before the DATE TIME DOY column header (not IAGA-2002?)");
    }
    dataRecord(t, line->number, name, columns, s);
  }
  if (!have_columns) throw InputError(name, 0, 0, "no DATE TIME DOY column header: not IAGA-2002");
  if (s.time_s.empty()) throw InputError(name, 0, 0, "no data records");
  return s;
}

BaseStationSeries readIaga2002(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot open " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseIaga2002(ss.str(), path);
}

ExternalCorrection externalCorrection(const BaseStationSeries& base,
                                      const std::vector<double>& time_s, double max_step_s) {
  ExternalCorrection c;
  c.variation_nT.assign(time_s.size(), NAN);
  double t0 = INFINITY, t1 = -INFINITY;
  for (double t : time_s) {
    if (std::isfinite(t)) {
      t0 = std::min(t0, t);
      t1 = std::max(t1, t);
    }
  }
  double sum = 0;
  std::size_t count = 0;
  for (int pass = 0; pass < 2 && count == 0; ++pass) {
    for (std::size_t k = 0; k < base.time_s.size(); ++k) {
      const bool inside = base.time_s[k] >= t0 && base.time_s[k] <= t1;
      if (std::isfinite(base.total_nT[k]) && (inside || pass == 1)) {
        sum += base.total_nT[k];
        ++count;
      }
    }
  }
  if (count == 0) throw Error("base station " + base.station + ": no record holds a total field");
  c.mean_nT = sum / static_cast<double>(count);
  const auto& bt = base.time_s;
  for (std::size_t i = 0; i < time_s.size(); ++i) {
    const double t = time_s[i];
    const auto it = std::lower_bound(bt.begin(), bt.end(), t);
    if (it == bt.end()) continue;
    const auto k1 = static_cast<std::size_t>(it - bt.begin());
    double f = NAN;
    if (bt[k1] == t) {
      f = base.total_nT[k1];
    } else if (k1 > 0 && bt[k1] - bt[k1 - 1] <= max_step_s) {
      const double w = (t - bt[k1 - 1]) / (bt[k1] - bt[k1 - 1]);
      f = (1.0 - w) * base.total_nT[k1 - 1] + w * base.total_nT[k1];
    }
    c.variation_nT[i] = f - c.mean_nT;
  }
  for (double v : c.variation_nT) c.outside += std::isfinite(v) ? 0 : 1;
  if (c.outside > 0) {
    c.warnings.push_back(std::to_string(c.outside) + " samples outside the base station " +
                         base.station +
                         " records (or across missing ones): no external-field "
                         "correction, anomaly left empty");
  }
  return c;
}

}  // namespace auvmag::processing
