#include "gridding/interpolate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <utility>

#include "common/error.hpp"
#include "common/progress.hpp"
#include "gridding/block_median.hpp"
#include "gridding/tiles.hpp"
#include "gridding/utm.hpp"

namespace auvmag::gridding {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// 4 GB of doubles: beyond that the cell is almost certainly a unit mistake (cm for m).
constexpr double kMaxCells = 5e8;

/// The usable samples, each distinct position once, duplicates averaged, sorted by easting then
/// northing.
std::vector<Sample> uniqueSamples(const std::vector<double>& east_m,
                                  const std::vector<double>& north_m,
                                  const std::vector<double>& value) {
  const std::size_t n = std::min({east_m.size(), north_m.size(), value.size()});
  std::vector<std::size_t> order;
  order.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(east_m[i]) && std::isfinite(north_m[i]) && std::isfinite(value[i])) {
      order.push_back(i);
    }
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return east_m[a] < east_m[b] || (east_m[a] == east_m[b] && north_m[a] < north_m[b]);
  });
  std::vector<Sample> samples;
  samples.reserve(order.size());
  for (std::size_t k = 0; k < order.size();) {
    const std::size_t i = order[k];
    double sum = 0;
    std::size_t count = 0;
    for (; k < order.size() && east_m[order[k]] == east_m[i] && north_m[order[k]] == north_m[i];
         ++k, ++count) {
      sum += value[order[k]];
    }
    samples.push_back({east_m[i], north_m[i], sum / static_cast<double>(count)});
  }
  return samples;
}

/// Block medians of two neighbouring cells can meet on their common edge: one sample there.
std::vector<Sample> distinct(std::vector<Sample> samples) {
  std::vector<double> e, n, v;
  e.reserve(samples.size());
  n.reserve(samples.size());
  v.reserve(samples.size());
  for (const Sample& s : samples) {
    e.push_back(s.east_m);
    n.push_back(s.north_m);
    v.push_back(s.value);
  }
  samples = {};
  return uniqueSamples(e, n, v);
}

/// The usable samples' extent across their principal axis (m): the width of the strip they lie
/// in (of the samples as given, not thinned: what the refusal says).
double widthAcross(const std::vector<double>& east_m, const std::vector<double>& north_m,
                   const std::vector<double>& value) {
  const std::size_t n = std::min({east_m.size(), north_m.size(), value.size()});
  const auto usable = [&](std::size_t i) {
    return std::isfinite(east_m[i]) && std::isfinite(north_m[i]) && std::isfinite(value[i]);
  };
  double mean_x = 0, mean_y = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(i)) continue;
    mean_x += east_m[i];
    mean_y += north_m[i];
    ++count;
  }
  mean_x /= static_cast<double>(count);
  mean_y /= static_cast<double>(count);
  double sxx = 0, syy = 0, sxy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(i)) continue;
    const double dx = east_m[i] - mean_x, dy = north_m[i] - mean_y;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  const double major_rad = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const double across_x = -std::sin(major_rad), across_y = std::cos(major_rad);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(i)) continue;
    const double d = (east_m[i] - mean_x) * across_x + (north_m[i] - mean_y) * across_y;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi - lo;
}

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 1 ? "%.3f m" : "%g m", v);
  return buf;
}

/// Why no cell got a value, and what to change: the two ways an accepted input gets there.
[[noreturn]] void throwEmptyGrid(const GridOptions& options, bool some_cells_too_far) {
  const std::string cell = metres(options.cell_m);
  if (some_cells_too_far) {
    throw Error("no cell of the grid has a value: the maximum distance " +
                metres(options.maxDistance_m()) +
                " (--max-distance, project key grid.max_distance_m) is too small for the " + cell +
                " cell, no cell centre lies within it of a sample; raise it (the default is 3 x "
                "the cell, " +
                metres(3.0 * options.cell_m) + ")");
  }
  throw Error("no cell of the grid has a value: no centre of a " + cell +
              " cell lies inside the samples' convex hull, so the samples lie on or near one "
              "line (a single straight profile?); a " +
              methodName(options.method) +
              " grid needs samples spread in two directions: grid several profiles together");
}

/// The grid's frame (no values yet): the bounding box of the usable samples snapped outwards
/// to whole cells.
Grid frameOf(const std::vector<double>& east_m, const std::vector<double>& north_m,
             const std::vector<double>& value, double cell) {
  const std::size_t n = std::min({east_m.size(), north_m.size(), value.size()});
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  std::size_t usable = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(east_m[i]) || !std::isfinite(north_m[i]) || !std::isfinite(value[i])) {
      continue;
    }
    ++usable;
    xmin = std::min(xmin, east_m[i]);
    xmax = std::max(xmax, east_m[i]);
    ymin = std::min(ymin, north_m[i]);
    ymax = std::max(ymax, north_m[i]);
  }
  if (usable < 3) {
    throw Error("only " + std::to_string(usable) +
                " samples with a position and a value: at least 3 are needed to grid");
  }
  Grid grid;
  grid.cell_m = cell;
  grid.west_m = std::floor(xmin / cell) * cell;
  grid.north_m = std::ceil(ymax / cell) * cell;
  const double cols = std::max(1.0, std::ceil(xmax / cell) - std::floor(xmin / cell));
  const double rows = std::max(1.0, std::ceil(ymax / cell) - std::floor(ymin / cell));
  if (cols * rows > kMaxCells) {
    throw Error("a " + std::to_string(cell) + " m cell over " + std::to_string(xmax - xmin) +
                " m x " + std::to_string(ymax - ymin) + " m makes " + std::to_string(cols * rows) +
                " cells: choose a larger --cell");
  }
  grid.cols = static_cast<int>(cols);
  grid.rows = static_cast<int>(rows);
  return grid;
}

}  // namespace

Method parseMethod(const std::string& word) {
  if (word == "natural-neighbour" || word == "natural-neighbor") return Method::NaturalNeighbour;
  if (word == "linear") return Method::Linear;
  throw Error("unknown gridding method '" + word + "' (natural-neighbour or linear)");
}

std::string methodName(Method method) {
  return method == Method::NaturalNeighbour ? "natural-neighbour" : "linear";
}

double GridOptions::maxDistance_m() const {
  return max_distance_m > 0 ? max_distance_m : 3.0 * cell_m;
}

Thinning parseThinning(const std::string& word) {
  if (word == "block-median") return Thinning::BlockMedian;
  if (word == "none") return Thinning::None;
  throw Error("unknown thinning '" + word + "' (block-median or none)");
}

std::string thinningName(Thinning thinning) {
  return thinning == Thinning::BlockMedian ? "block-median" : "none";
}

double GridOptions::tileHalo_m() const { return std::max(4.0 * maxDistance_m(), 32.0 * cell_m); }

Grid gridPoints(const std::vector<double>& east_m, const std::vector<double>& north_m,
                const std::vector<double>& value, const GridOptions& options,
                const Progress* progress) {
  if (!(options.cell_m > 0) || !std::isfinite(options.cell_m)) {
    throw Error("the grid cell must be a positive number of metres");
  }
  if (progress) progress->update(0.0, "thinning");
  Grid grid = frameOf(east_m, north_m, value, options.cell_m);
  const std::vector<Sample> samples = options.thinning == Thinning::BlockMedian
                                          ? distinct(blockMedian(east_m, north_m, value, grid))
                                          : uniqueSamples(east_m, north_m, value);
  if (samples.size() < 3) {
    throw Error("only " + std::to_string(samples.size()) +
                (options.thinning == Thinning::BlockMedian
                     ? " cells of " + metres(options.cell_m) + " hold samples"
                     : std::string(" samples with a position and a value")) +
                ": at least 3 are needed to grid");
  }
  // Narrower than a cell, the hull holds a few cell centres by chance: a line, not a map.
  const double width_m = widthAcross(east_m, north_m, value);
  if (width_m < options.cell_m) {
    throw Error("all samples lie within a strip " + metres(width_m) + " wide, narrower than the " +
                metres(options.cell_m) + " cell (a single straight profile?): a " +
                methodName(options.method) +
                " grid needs samples spread in two directions; grid several profiles together");
  }
  if (progress) progress->update(0.0, "gridding");
  grid.values.assign(static_cast<std::size_t>(grid.cols) * grid.rows, kNaN);
  const std::size_t too_far = interpolateTiles(samples, grid, options, progress);
  if (progress) progress->update(1.0, "gridding");
  if (filledCells(grid) == 0) throwEmptyGrid(options, too_far > 0);
  return grid;
}

std::size_t filledCells(const Grid& grid) {
  return static_cast<std::size_t>(std::count_if(grid.values.begin(), grid.values.end(),
                                                [](double v) { return std::isfinite(v); }));
}

ValueRange valueRange(const Grid& grid) {
  ValueRange r;
  for (double v : grid.values) {
    if (!std::isfinite(v)) continue;
    r.min = r.cells == 0 ? v : std::min(r.min, v);
    r.max = r.cells == 0 ? v : std::max(r.max, v);
    ++r.cells;
  }
  return r;
}

std::string coverageWarning(const Grid& grid, const GridOptions& options) {
  const double share =
      static_cast<double>(filledCells(grid)) / static_cast<double>(grid.values.size());
  if (share >= kSparseShare) return {};
  char percent[32];
  std::snprintf(percent, sizeof percent, "%.1f %%", 100.0 * share);
  return "only " + std::string(percent) + " of the grid's " + std::to_string(grid.values.size()) +
         " cells have a value (the rest lie outside the samples' hull or farther than " +
         metres(options.maxDistance_m()) +
         " from every sample): check --max-distance (grid.max_distance_m) and --cell";
}

Grid gridGeographic(const std::vector<double>& lat_deg, const std::vector<double>& lon_deg,
                    const std::vector<double>& value, const GridOptions& options,
                    const Progress* progress) {
  const UtmZone zone = surveyZone(lat_deg, lon_deg);
  std::vector<double> east_m, north_m;
  toUtm(zone, lat_deg, lon_deg, east_m, north_m);
  Grid grid = gridPoints(east_m, north_m, value, options, progress);
  grid.utm_zone = zone.zone;
  grid.northern = zone.northern;
  return grid;
}

}  // namespace auvmag::gridding
