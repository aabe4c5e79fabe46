#pragma once
// A regular grid of a field in a UTM zone: what `grid` computes, `continue` transforms and the
// GeoTIFF export writes. Cells are square; row 0 is the northernmost row (the GeoTIFF order),
// so the geotransform is (west_m, cell_m, 0, north_m, 0, −cell_m).

#include <cstddef>
#include <limits>
#include <vector>

namespace auvmag::gridding {

struct Grid {
  int utm_zone = 0;      ///< 1–60
  bool northern = true;  ///< hemisphere (EPSG 326zz north, 327zz south)
  double west_m = 0;     ///< easting of the grid's western edge (m)
  double north_m = 0;    ///< northing of the grid's northern edge (m)
  double cell_m = 1;     ///< cell size (m)
  int cols = 0, rows = 0;
  /// rows × cols values, row-major from the north; NaN = no data.
  std::vector<double> values;

  double& at(int col, int row) { return values[static_cast<std::size_t>(row) * cols + col]; }
  double at(int col, int row) const { return values[static_cast<std::size_t>(row) * cols + col]; }
  /// Easting and northing of a cell's centre (m).
  double centreEast(int col) const { return west_m + (col + 0.5) * cell_m; }
  double centreNorth(int row) const { return north_m - (row + 0.5) * cell_m; }
  int epsg() const { return (northern ? 32600 : 32700) + utm_zone; }

  static constexpr double kNoData = std::numeric_limits<double>::quiet_NaN();
};

}  // namespace auvmag::gridding
