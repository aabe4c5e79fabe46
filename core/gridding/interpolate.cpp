#include "gridding/interpolate.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/natural_neighbor_coordinates_2.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <numeric>
#include <utility>

#include "common/error.hpp"
#include "common/parallel.hpp"
#include "common/progress.hpp"
#include "gridding/utm.hpp"

namespace auvmag::gridding {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using VertexBase = CGAL::Triangulation_vertex_base_with_info_2<double, Kernel>;  // value
using Tds = CGAL::Triangulation_data_structure_2<VertexBase>;
using Delaunay = CGAL::Delaunay_triangulation_2<Kernel, Tds>;
using Point = Kernel::Point_2;
using VertexHandle = Delaunay::Vertex_handle;
using FaceHandle = Delaunay::Face_handle;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// 4 GB of doubles: beyond that the cell is almost certainly a unit mistake (cm for m).
constexpr double kMaxCells = 5e8;
// Rows per piece of work for a core: small enough that the cores finish together although rows
// crossing the survey cost far more than rows outside it.
constexpr std::size_t kRowsPerPiece = 8;

/// The usable samples, each distinct position once, duplicates averaged.
std::vector<std::pair<Point, double>> uniqueSamples(const std::vector<double>& east_m,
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
  std::vector<std::pair<Point, double>> samples;
  samples.reserve(order.size());
  for (std::size_t k = 0; k < order.size();) {
    const std::size_t i = order[k];
    double sum = 0;
    std::size_t count = 0;
    for (; k < order.size() && east_m[order[k]] == east_m[i] && north_m[order[k]] == north_m[i];
         ++k, ++count) {
      sum += value[order[k]];
    }
    samples.emplace_back(Point(east_m[i], north_m[i]), sum / static_cast<double>(count));
  }
  return samples;
}

/// The samples' extent across their principal axis (m): the width of the strip they lie in.
double widthAcross(const std::vector<std::pair<Point, double>>& samples) {
  double mean_x = 0, mean_y = 0;
  for (const auto& s : samples) {
    mean_x += s.first.x();
    mean_y += s.first.y();
  }
  mean_x /= static_cast<double>(samples.size());
  mean_y /= static_cast<double>(samples.size());
  double sxx = 0, syy = 0, sxy = 0;
  for (const auto& s : samples) {
    const double dx = s.first.x() - mean_x, dy = s.first.y() - mean_y;
    sxx += dx * dx;
    syy += dy * dy;
    sxy += dx * dy;
  }
  const double major_rad = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  const double across_x = -std::sin(major_rad), across_y = std::cos(major_rad);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& s : samples) {
    const double d = (s.first.x() - mean_x) * across_x + (s.first.y() - mean_y) * across_y;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return hi - lo;
}

/// Identity on CGAL's (vertex, coordinate) pairs, so natural_neighbor_coordinates_2 hands us
/// vertices (with their value and point) rather than bare points.
struct KeepVertex {
  using Pair = std::pair<VertexHandle, double>;
  Pair operator()(const Pair& p) const { return p; }
};

class Interpolator {
 public:
  Interpolator(const Delaunay& dt, Method method, double max_distance_m)
      : dt_(dt), method_(method), max_d2_(max_distance_m * max_distance_m) {}

  double at(double x, double y) {
    const Point p(x, y);
    return method_ == Method::NaturalNeighbour ? sibson(p) : linear(p);
  }

  /// Cells left without a value for being farther than the maximum distance from every
  /// sample (the others without one are outside the hull): what an empty grid's message says.
  std::size_t tooFar() const { return too_far_; }

 private:
  // The nearest sample is always a natural neighbour (its Voronoi cell holds p), so the
  // distance test needs no separate nearest-vertex search.
  double sibson(const Point& p) {
    neighbours_.clear();
    const auto result = CGAL::natural_neighbor_coordinates_2(
        dt_, p, std::back_inserter(neighbours_), KeepVertex(), hint_);
    if (!neighbours_.empty()) hint_ = neighbours_.front().first->face();
    if (!result.third || neighbours_.empty()) return kNaN;
    double nearest_d2 = std::numeric_limits<double>::infinity();
    double sum = 0;
    for (const auto& [v, w] : neighbours_) {
      nearest_d2 = std::min(nearest_d2, CGAL::squared_distance(p, v->point()));
      sum += w * v->info();
    }
    if (nearest_d2 > max_d2_) return farFromSamples();
    return sum / result.second;
  }

  double linear(const Point& p) {
    Delaunay::Locate_type lt;
    int li = 0;
    FaceHandle f = dt_.locate(p, lt, li, hint_);
    hint_ = f;
    if (lt == Delaunay::OUTSIDE_CONVEX_HULL || lt == Delaunay::OUTSIDE_AFFINE_HULL) return kNaN;
    const VertexHandle nearest = dt_.nearest_vertex(p, f);
    if (CGAL::squared_distance(p, nearest->point()) > max_d2_) return farFromSamples();
    if (lt == Delaunay::VERTEX) return f->vertex(li)->info();
    if (dt_.is_infinite(f)) f = f->neighbor(li);  // on a hull edge: its finite side
    const Point& a = f->vertex(0)->point();
    const Point& b = f->vertex(1)->point();
    const Point& c = f->vertex(2)->point();
    const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    const double wb = ((p.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (p.y() - a.y())) / det;
    const double wc = ((b.x() - a.x()) * (p.y() - a.y()) - (p.x() - a.x()) * (b.y() - a.y())) / det;
    return (1.0 - wb - wc) * f->vertex(0)->info() + wb * f->vertex(1)->info() +
           wc * f->vertex(2)->info();
  }

  double farFromSamples() {
    ++too_far_;
    return kNaN;
  }

  const Delaunay& dt_;
  Method method_;
  double max_d2_;
  std::size_t too_far_ = 0;
  FaceHandle hint_;
  std::vector<std::pair<VertexHandle, double>> neighbours_;
};

// Rows alternate direction so that each query starts its walk next to the previous one.
void interpolateRow(Grid& grid, int row, Interpolator& interpolator) {
  const double y = grid.centreNorth(row);
  const bool eastward = row % 2 == 0;
  for (int k = 0; k < grid.cols; ++k) {
    const int col = eastward ? k : grid.cols - 1 - k;
    grid.at(col, row) = interpolator.at(grid.centreEast(col), y);
  }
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

Grid gridPoints(const std::vector<double>& east_m, const std::vector<double>& north_m,
                const std::vector<double>& value, const GridOptions& options,
                const Progress* progress) {
  if (!(options.cell_m > 0) || !std::isfinite(options.cell_m)) {
    throw Error("the grid cell must be a positive number of metres");
  }
  if (progress) progress->update(0.0, "triangulating");
  const std::vector<std::pair<Point, double>> samples = uniqueSamples(east_m, north_m, value);
  if (samples.size() < 3) {
    throw Error("only " + std::to_string(samples.size()) +
                " samples with a position and a value: at least 3 are needed to grid");
  }
  // Narrower than a cell, the hull holds a few cell centres by chance: a line, not a map.
  const double width_m = widthAcross(samples);
  if (width_m < options.cell_m) {
    throw Error("all samples lie within a strip " + metres(width_m) + " wide, narrower than the " +
                metres(options.cell_m) + " cell (a single straight profile?): a " +
                methodName(options.method) +
                " grid needs samples spread in two directions; grid several profiles together");
  }
  double xmin = samples.front().first.x(), xmax = xmin;
  double ymin = samples.front().first.y(), ymax = ymin;
  for (const auto& s : samples) {
    xmin = std::min(xmin, s.first.x());
    xmax = std::max(xmax, s.first.x());
    ymin = std::min(ymin, s.first.y());
    ymax = std::max(ymax, s.first.y());
  }
  const double cell = options.cell_m;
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

  // The range insert sorts the points along a Hilbert curve first: much faster than one by one.
  Delaunay dt(samples.begin(), samples.end());
  if (dt.dimension() < 2) {
    throw Error("the sample positions are collinear: a grid needs samples spread over an area");
  }
  if (progress) progress->update(0.0, "gridding");

  grid.values.assign(static_cast<std::size_t>(grid.cols) * grid.rows, kNaN);
  // The queries only read the triangulation and each cell's value depends on its centre alone,
  // so bands of rows go to the cores in turn.
  std::atomic<std::size_t> too_far{0}, rows_done{0};
  // One report at a time, of the count at that moment, so the fractions never go back; a
  // thread that finds another reporting goes on gridding.
  std::mutex reporting;
  parallelPieces(static_cast<std::size_t>(grid.rows), kRowsPerPiece,
                 [&](std::size_t first_row, std::size_t end_row) {
                   Interpolator interpolator(dt, options.method, options.maxDistance_m());
                   for (std::size_t row = first_row; row < end_row; ++row) {
                     interpolateRow(grid, static_cast<int>(row), interpolator);
                     ++rows_done;
                     if (!progress) continue;
                     progress->checkCancelled();
                     const std::unique_lock<std::mutex> lock(reporting, std::try_to_lock);
                     if (lock.owns_lock())
                       progress->update(static_cast<double>(rows_done) / grid.rows, "gridding");
                   }
                   too_far += interpolator.tooFar();
                 });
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
