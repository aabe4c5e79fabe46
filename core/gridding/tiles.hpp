#pragma once
// The interpolation of a grid's cells from its samples' Delaunay triangulation, tile by tile:
// each tile triangulates the samples of its cells and of a halo around them, so tiles run on
// the cores at once, and no triangulation holds more than a tile's share of the samples.

#include <cstddef>
#include <vector>

#include "gridding/block_median.hpp"
#include "gridding/grid.hpp"
#include "gridding/interpolate.hpp"

namespace auvmag {
class Progress;
}

namespace auvmag::gridding {

/// Fills grid.values (sized, NaN) from the samples (distinct positions, sorted by easting then
/// northing) with options.method.
/// Returns the cells left without a value for being farther than the maximum distance from
/// every sample. Throws Cancelled (between rows) when progress is cancelled.
std::size_t interpolateTiles(const std::vector<Sample>& samples, Grid& grid,
                             const GridOptions& options, const Progress* progress);

}  // namespace auvmag::gridding
