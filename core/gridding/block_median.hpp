#pragma once
// Thinning to the grid's cells before triangulating, as GMT's `blockmedian` does before
// `surface`: a day-long dive logs a sample every few centimetres along lines metres apart, and
// a triangulation of all of them costs time and memory without changing a 1.5 m grid.

#include <vector>

#include "gridding/grid.hpp"

namespace auvmag::gridding {

/// One scattered sample: a UTM position and its value.
struct Sample {
  double east_m = 0;
  double north_m = 0;
  double value = 0;
};

/// The block median of the samples over the cells of `frame` (its west_m, north_m, cell_m,
/// cols and rows; its values are ignored): for each cell holding samples, the median easting,
/// the median northing and the median value, each taken independently, as
/// `gmt blockmedian -r` (pixel registration) writes them: of an even count, the mean of the two
/// middle values. A sample belongs to the cell whose half-open square [west, east) ×
/// (south, north] holds it; samples on the frame's east or south edge go to the last cell.
/// Samples with a NaN, and samples outside the frame, are skipped. The result runs over the
/// cells row by row from the north, west to east. O(n): a counting sort by cell.
std::vector<Sample> blockMedian(const std::vector<double>& east_m,
                                const std::vector<double>& north_m,
                                const std::vector<double>& value, const Grid& frame);

}  // namespace auvmag::gridding
