#include "gridding/interpolate.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/natural_neighbor_coordinates_2.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "common/error.hpp"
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
    if (nearest_d2 > max_d2_) return kNaN;
    return sum / result.second;
  }

  double linear(const Point& p) {
    Delaunay::Locate_type lt;
    int li = 0;
    FaceHandle f = dt_.locate(p, lt, li, hint_);
    hint_ = f;
    if (lt == Delaunay::OUTSIDE_CONVEX_HULL || lt == Delaunay::OUTSIDE_AFFINE_HULL) return kNaN;
    const VertexHandle nearest = dt_.nearest_vertex(p, f);
    if (CGAL::squared_distance(p, nearest->point()) > max_d2_) return kNaN;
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

  const Delaunay& dt_;
  Method method_;
  double max_d2_;
  FaceHandle hint_;
  std::vector<std::pair<VertexHandle, double>> neighbours_;
};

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
  Interpolator interpolator(dt, options.method, options.maxDistance_m());
  for (int row = 0; row < grid.rows; ++row) {
    const double y = grid.centreNorth(row);
    // Rows alternate direction so that each query starts its walk next to the previous one.
    const bool eastward = row % 2 == 0;
    for (int k = 0; k < grid.cols; ++k) {
      const int col = eastward ? k : grid.cols - 1 - k;
      grid.at(col, row) = interpolator.at(grid.centreEast(col), y);
    }
    if (progress) progress->update(static_cast<double>(row + 1) / grid.rows, "gridding");
  }
  return grid;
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
