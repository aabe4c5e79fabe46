#pragma once
// Known targets (wrecks, moorings, test objects) the maps mark by name: a small CSV with a
// header naming the columns name, lat and lon (WGS84 degrees), in any order and any case.

#include <string>
#include <vector>

namespace auvmag::io {

struct Target {
  std::string name;
  double lat_deg = 0;
  double lon_deg = 0;
};

/// Reads `path`: the first line that is neither blank nor a comment (`#` first) is the header;
/// columns other than name, lat and lon are ignored; fields may be quoted; the delimiter is
/// ',' (or ';' / tab, detected from the header). A header without rows gives no targets.
/// Throws InputError naming the file, line and column for an unreadable or empty file, a
/// missing column, a missing field, an empty name, a bad number, a latitude outside
/// [−90°, 90°] or a longitude outside [−180°, 360°].
std::vector<Target> readTargetsCsv(const std::string& path);

}  // namespace auvmag::io
