#include "gridding/tiles.hpp"

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/natural_neighbor_coordinates_2.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <mutex>
#include <utility>

#include "common/parallel.hpp"
#include "common/progress.hpp"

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
    const auto result = naturalNeighbours(p);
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

  /// CGAL's natural_neighbor_coordinates_2, with the boundary of the conflict zone in a vector
  /// kept from query to query instead of a std::list each time (a third of the time went to
  /// its allocations). Points on a vertex, on the hull or outside it take CGAL's own path.
  CGAL::Triple<std::back_insert_iterator<std::vector<std::pair<VertexHandle, double>>>, double,
               bool>
  naturalNeighbours(const Point& p) {
    Delaunay::Locate_type lt;
    int li = 0;
    const FaceHandle f = dt_.locate(p, lt, li, hint_);
    const bool inside = lt == Delaunay::FACE || (lt == Delaunay::EDGE && !dt_.is_infinite(f) &&
                                                 !dt_.is_infinite(f->neighbor(li)));
    if (!inside) {
      return CGAL::natural_neighbor_coordinates_2(dt_, p, std::back_inserter(neighbours_),
                                                  KeepVertex(), f);
    }
    hole_.clear();
    dt_.get_boundary_of_conflicts(p, std::back_inserter(hole_), f);
    return CGAL::natural_neighbor_coordinates_2(dt_, p, std::back_inserter(neighbours_),
                                                KeepVertex(), hole_.begin(), hole_.end());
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
  std::vector<Delaunay::Edge> hole_;
};

/// A tile's cells [col0, col1) × [row0, row1).
struct Tile {
  int col0 = 0, col1 = 0, row0 = 0, row1 = 0;
};

class Tiling {
 public:
  Tiling(const Grid& grid, const GridOptions& options)
      : grid_(grid),
        size_(options.tile_cells > 0 ? options.tile_cells : std::max(grid.cols, grid.rows)),
        across_((grid.cols + size_ - 1) / size_),
        down_((grid.rows + size_ - 1) / size_),
        halo_cells_(options.tile_cells > 0 ? std::ceil(options.tileHalo_m() / grid.cell_m) : 0.0) {}

  std::size_t count() const { return static_cast<std::size_t>(across_) * down_; }

  Tile tile(std::size_t k) const {
    const int tx = static_cast<int>(k % across_), ty = static_cast<int>(k / across_);
    return {tx * size_, std::min(grid_.cols, (tx + 1) * size_), ty * size_,
            std::min(grid_.rows, (ty + 1) * size_)};
  }

  /// For each tile, the samples (indices, increasing) within its halo; every sample in the
  /// single tile of an untiled grid.
  std::vector<std::vector<std::uint32_t>> members(const std::vector<Sample>& samples) const {
    std::vector<std::vector<std::uint32_t>> in(count());
    for (std::size_t i = 0; i < samples.size(); ++i) {
      // Cell coordinates of the sample (fractional), then the tiles whose halo reaches it.
      const double c = (samples[i].east_m - grid_.west_m) / grid_.cell_m;
      const double r = (grid_.north_m - samples[i].north_m) / grid_.cell_m;
      const int tx0 = tileIndex(c - halo_cells_, across_),
                tx1 = tileIndex(c + halo_cells_, across_);
      const int ty0 = tileIndex(r - halo_cells_, down_), ty1 = tileIndex(r + halo_cells_, down_);
      for (int ty = ty0; ty <= ty1; ++ty) {
        for (int tx = tx0; tx <= tx1; ++tx) {
          in[static_cast<std::size_t>(ty) * across_ + tx].push_back(static_cast<std::uint32_t>(i));
        }
      }
    }
    return in;
  }

 private:
  int tileIndex(double cell, int tiles) const {
    return static_cast<int>(std::clamp(std::floor(cell / size_), 0.0, tiles - 1.0));
  }

  const Grid& grid_;
  int size_, across_, down_;
  double halo_cells_;
};

/// The samples on the convex hull of all of them (indices, increasing), those along its edges
/// included: Andrew's monotone chain, O(n) on samples sorted by easting then northing.
std::vector<std::uint32_t> hull(const std::vector<Sample>& samples) {
  const auto turn = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    return CGAL::orientation(Point(samples[a].east_m, samples[a].north_m),
                             Point(samples[b].east_m, samples[b].north_m),
                             Point(samples[c].east_m, samples[c].north_m));
  };
  std::vector<std::uint32_t> chain;
  const auto walk = [&](auto first, auto last) {
    const std::size_t base = chain.size();
    for (auto it = first; it != last; ++it) {
      const auto i = static_cast<std::uint32_t>(*it);
      while (chain.size() >= base + 2 &&
             turn(chain[chain.size() - 2], chain.back(), i) == CGAL::RIGHT_TURN) {
        chain.pop_back();
      }
      chain.push_back(i);
    }
  };
  std::vector<std::size_t> order(samples.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  walk(order.begin(), order.end());    // lower hull, west to east
  walk(order.rbegin(), order.rend());  // upper hull, east to west
  std::sort(chain.begin(), chain.end());
  chain.erase(std::unique(chain.begin(), chain.end()), chain.end());
  return chain;
}

// Rows alternate direction so that each query starts its walk next to the previous one.
void interpolateRow(Grid& grid, const Tile& t, int row, const std::vector<std::uint8_t>& near,
                    Interpolator& interpolator) {
  const double y = grid.centreNorth(row);
  const bool eastward = row % 2 == 0;
  for (int k = t.col0; k < t.col1; ++k) {
    const int col = eastward ? k : t.col1 - 1 - (k - t.col0);
    if (!near[static_cast<std::size_t>(row) * grid.cols + col]) continue;
    grid.at(col, row) = interpolator.at(grid.centreEast(col), y);
  }
}

/// Marks (1) each run of `n` values `stride` apart that lies within `radius` of a marked one.
void dilate(std::uint8_t* v, int n, std::ptrdiff_t stride, int radius, std::vector<int>& last) {
  last.assign(static_cast<std::size_t>(n), -1);
  int seen = -1 - radius;  // the latest marked index at or before i
  for (int i = 0; i < n; ++i) {
    if (v[i * stride]) seen = i;
    last[static_cast<std::size_t>(i)] = seen;
  }
  int next = n + radius;  // the first marked index at or after i
  for (int i = n - 1; i >= 0; --i) {
    if (v[i * stride]) next = i;
    v[i * stride] = (i - last[static_cast<std::size_t>(i)] <= radius || next - i <= radius);
  }
}

/// The cells that may lie within the maximum distance of a sample: those within `radius`
/// cells of one holding a sample, with (|Δcol| − ½) × cell the least distance to a sample
/// |Δcol| cells off. The others are far for certain and skip their query: most of a rotated
/// survey's bounding box.
std::vector<std::uint8_t> nearSamples(const std::vector<Sample>& samples, const Grid& grid,
                                      double max_distance_m) {
  std::vector<std::uint8_t> near(static_cast<std::size_t>(grid.cols) * grid.rows, 0);
  for (const Sample& s : samples) {
    const double c = std::floor((s.east_m - grid.west_m) / grid.cell_m);
    const double r = std::floor((grid.north_m - s.north_m) / grid.cell_m);
    const auto col = static_cast<std::size_t>(std::clamp(c, 0.0, grid.cols - 1.0));
    const auto row = static_cast<std::size_t>(std::clamp(r, 0.0, grid.rows - 1.0));
    near[row * grid.cols + col] = 1;
  }
  const int radius = static_cast<int>(std::ceil(max_distance_m / grid.cell_m + 0.5));
  std::vector<int> last;
  for (int row = 0; row < grid.rows; ++row) {
    dilate(&near[static_cast<std::size_t>(row) * grid.cols], grid.cols, 1, radius, last);
  }
  for (int col = 0; col < grid.cols; ++col) dilate(&near[col], grid.rows, grid.cols, radius, last);
  return near;
}

}  // namespace

std::size_t interpolateTiles(const std::vector<Sample>& samples, Grid& grid,
                             const GridOptions& options, const Progress* progress) {
  const Tiling tiling(grid, options);
  std::vector<std::vector<std::uint32_t>> members = tiling.members(samples);
  // Every tile holds the whole hull, so that its triangulation's hull is all samples' one: the
  // same cells inside it, and the same natural neighbours in the slivers between a hull edge
  // and a track bending away from it, whose far corners may lie beyond the halo.
  const std::vector<std::uint32_t> outline = hull(samples);
  const std::vector<std::uint8_t> near = nearSamples(samples, grid, options.maxDistance_m());
  std::atomic<std::size_t> too_far{0}, cells_done{0};
  // One report at a time, of the count at that moment, so the fractions never go back; a
  // thread that finds another reporting goes on gridding.
  std::mutex reporting;
  const auto report = [&](std::size_t cells) {
    progress->checkCancelled();
    const std::unique_lock<std::mutex> lock(reporting, std::try_to_lock);
    if (lock.owns_lock()) {
      progress->update(static_cast<double>(cells) / static_cast<double>(grid.values.size()),
                       "gridding");
    }
  };
  // Each cell's value depends on its tile's samples alone, whoever computes it: the same bits
  // whatever the cores.
  parallelPieces(tiling.count(), 1, [&](std::size_t first, std::size_t end) {
    for (std::size_t k = first; k < end; ++k) {
      const Tile tile = tiling.tile(k);
      std::vector<std::uint32_t> in;
      in.reserve(members[k].size() + outline.size());
      std::set_union(members[k].begin(), members[k].end(), outline.begin(), outline.end(),
                     std::back_inserter(in));
      members[k] = {};
      std::vector<std::pair<Point, double>> points;
      points.reserve(in.size());
      for (std::uint32_t i : in) {
        points.emplace_back(Point(samples[i].east_m, samples[i].north_m), samples[i].value);
      }
      // The range insert sorts the points along a Hilbert curve first: much faster than one by
      // one. A tile without three points off a line has no cell inside their hull.
      const Delaunay dt(points.begin(), points.end());
      points = {};
      if (dt.dimension() == 2) {
        Interpolator interpolator(dt, options.method, options.maxDistance_m());
        for (int row = tile.row0; row < tile.row1; ++row) {
          interpolateRow(grid, tile, row, near, interpolator);
          cells_done += static_cast<std::size_t>(tile.col1 - tile.col0);
          if (progress) report(cells_done);
        }
        too_far += interpolator.tooFar();
      } else {
        cells_done += static_cast<std::size_t>(tile.row1 - tile.row0) * (tile.col1 - tile.col0);
      }
    }
  });
  return too_far;
}

}  // namespace auvmag::gridding
