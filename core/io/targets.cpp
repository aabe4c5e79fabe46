#include "io/targets.hpp"

#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <string_view>

#include "common/error.hpp"
#include "io/csv_tokenizer.hpp"

namespace auvmag::io {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

bool isSkipped(std::string_view line) {
  const std::string_view text = trim(line);
  return text.empty() || text.front() == '#';
}

}  // namespace

std::vector<Target> readTargetsCsv(const std::string& path) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError(path, 0, 0, "cannot open the targets file");
  LineReader lines(file.get(), path);

  std::optional<TextLine> header;
  while ((header = lines.next()) && isSkipped(header->text)) {
  }
  if (!header)
    throw InputError(path, 0, 0, "empty file: expected a header with the columns name, lat, lon");

  const char delimiter = detectDelimiter(header->text);
  std::vector<Field> fields;
  splitFields(header->text, delimiter, fields);
  // 0-based field index of name, lat, lon; the first column of each name wins.
  const char* const wanted[3] = {"name", "lat", "lon"};
  std::size_t column[3] = {std::string::npos, std::string::npos, std::string::npos};
  std::string found;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string key = toLower(trim(unquote(fields[i])));
    found += (i ? ", " : "") + key;
    for (int k = 0; k < 3; ++k)
      if (key == wanted[k] && column[k] == std::string::npos) column[k] = i;
  }
  for (int k = 0; k < 3; ++k)
    if (column[k] == std::string::npos)
      throw InputError(
          path, header->number, 0,
          std::string("missing column '") + wanted[k] + "' (header has: " + found + ")");

  std::vector<Target> targets;
  while (std::optional<TextLine> line = lines.next()) {
    if (isSkipped(line->text)) continue;
    splitFields(line->text, delimiter, fields);
    const std::size_t n = line->number;
    for (int k = 0; k < 3; ++k)
      if (column[k] >= fields.size())
        throw InputError(path, n, column[k] + 1,
                         std::string("missing field '") + wanted[k] + "': the row has " +
                             std::to_string(fields.size()) + " fields");
    Target t;
    t.name = std::string(trim(unquote(fields[column[0]])));
    if (t.name.empty()) throw InputError(path, n, column[0] + 1, "empty target name");
    double* const value[2] = {&t.lat_deg, &t.lon_deg};
    for (int k = 1; k < 3; ++k) {
      const std::string text(trim(unquote(fields[column[k]])));
      if (!parseWholeNumber(text, *value[k - 1]) || !std::isfinite(*value[k - 1]))
        throw InputError(path, n, column[k] + 1,
                         std::string("bad number for ") + wanted[k] + ": \"" + text + "\"");
    }
    if (t.lat_deg < -90 || t.lat_deg > 90)
      throw InputError(path, n, column[1] + 1,
                       "latitude out of range [-90, 90]: " + std::to_string(t.lat_deg));
    if (t.lon_deg < -180 || t.lon_deg > 360)
      throw InputError(path, n, column[2] + 1,
                       "longitude out of range [-180, 360]: " + std::to_string(t.lon_deg));
    targets.push_back(std::move(t));
  }
  return targets;
}

}  // namespace auvmag::io
