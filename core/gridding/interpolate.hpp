#pragma once
// Scattered samples (UTM easting/northing, value) to a regular Grid: natural neighbour
// (Sibson 1981) or linear interpolation on the samples' Delaunay triangulation (CGAL), after a
// block median to the cells (block_median.hpp), tile by tile on the cores. Neither
// extrapolates: cells outside the samples' convex hull, and cells whose centre is farther than
// max_distance_m from every sample, are NaN (no data, docs/spec.md §6).

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "gridding/grid.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::gridding {

enum class Method {
  NaturalNeighbour,  ///< Sibson coordinates: C¹ away from the samples, exact on linear fields
  Linear,            ///< barycentric on the Delaunay triangle (what `gdal_grid -a linear` does)
};

/// "natural-neighbour" / "linear" (the `--method` words); throws Error on any other word.
Method parseMethod(const std::string& word);
std::string methodName(Method method);

/// What reaches the triangulation.
enum class Thinning {
  BlockMedian,  ///< the block median of each cell's samples (block_median.hpp), as GMT grids
  None,         ///< every sample (duplicate positions averaged)
};

/// "block-median" / "none" (the `--thinning` words); throws Error on any other word.
Thinning parseThinning(const std::string& word);
std::string thinningName(Thinning thinning);

struct GridOptions {
  double cell_m = 1.0;
  Method method = Method::NaturalNeighbour;
  /// Cells whose centre is farther than this from every sample are NaN; ≤ 0 or NaN means the
  /// docs/spec.md §6 default of 3 × cell_m.
  double max_distance_m = 0.0;
  Thinning thinning = Thinning::BlockMedian;
  /// Cells along a side of the square tiles triangulated apart (each with the samples of a halo
  /// around it, so that its cells get the values one triangulation of all samples gives);
  /// 0: one triangulation of the whole grid.
  int tile_cells = 256;

  double maxDistance_m() const;
  /// The width of the halo of samples around a tile (m): 4 maximum distances, at least 32 cells.
  double tileHalo_m() const;
};

/// Grids the samples. The extent is the bounding box of the usable samples snapped outwards to
/// whole multiples of cell_m (so grids of one survey at one cell size line up). Samples with a
/// NaN coordinate or value are skipped; the rest are thinned (options.thinning); samples at the
/// same position are averaged. The result is the same bit for bit whatever the cores. The
/// returned Grid has utm_zone 0: the caller, who knows the projection, sets it.
/// Throws Error when fewer than three non-collinear positions remain, the grid would be
/// unreasonably large for the cell, or no cell gets a value (samples along one line, or a
/// max_distance_m too small for the cell: the message says which); Cancelled (between rows)
/// when progress is cancelled.
Grid gridPoints(const std::vector<double>& east_m, const std::vector<double>& north_m,
                const std::vector<double>& value, const GridOptions& options,
                const Progress* progress = nullptr);

/// Cells of the grid with a value.
std::size_t filledCells(const Grid& grid);

/// The smallest and largest value of the cells with one (NaN, NaN with none), in the grid's unit.
struct ValueRange {
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  std::size_t cells = 0;
};
ValueRange valueRange(const Grid& grid);

/// Below this share of cells with a value a grid is mostly holes: worth a warning, as a
/// too small max distance or too fine a cell is the usual cause (docs/spec.md §6).
constexpr double kSparseShare = 0.05;

/// The warning for a grid with fewer than kSparseShare of its cells filled; empty otherwise.
std::string coverageWarning(const Grid& grid, const GridOptions& options);

/// Projects WGS84 samples into the UTM zone of the survey's centre (utm.hpp) and grids them;
/// the Grid carries that zone.
Grid gridGeographic(const std::vector<double>& lat_deg, const std::vector<double>& lon_deg,
                    const std::vector<double>& value, const GridOptions& options,
                    const Progress* progress = nullptr);

}  // namespace auvmag::gridding
