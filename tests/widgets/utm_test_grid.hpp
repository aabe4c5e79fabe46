#pragma once
// The map tests' grids: cols × rows cells of cell_m whose south-west corner is the UTM position
// of (lat_deg, lon_deg) in its own zone, optionally moved to whole metres so that cell edges
// fall on whole UTM metres. Values are left to the test.

#include <cmath>
#include <memory>

#include "gridding/grid.hpp"
#include "gridding/utm.hpp"

namespace auvmag::testing {

inline std::shared_ptr<gridding::Grid> utmGridFrom(double lat_deg, double lon_deg, double cell_m,
                                                   int cols, int rows, bool whole_metres = false) {
  auto grid = std::make_shared<gridding::Grid>();
  const auto zone = gridding::utmZoneAt(lat_deg, lon_deg);
  double east_m = 0, north_m = 0;
  gridding::toUtm(zone, lat_deg, lon_deg, east_m, north_m);
  if (whole_metres) east_m = std::round(east_m), north_m = std::round(north_m);
  grid->utm_zone = zone.zone;
  grid->northern = zone.northern;
  grid->cell_m = cell_m;
  grid->cols = cols;
  grid->rows = rows;
  grid->west_m = east_m;
  grid->north_m = north_m + rows * cell_m;
  grid->values.reserve(static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows));
  return grid;
}

}  // namespace auvmag::testing
