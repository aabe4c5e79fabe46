#pragma once
// Grids to GeoTIFF (docs/spec.md §6) through GDAL: one Float32 band in nT, the WGS 84 / UTM EPSG
// code, the geotransform (west, cell, 0, north, 0, −cell), a nodata value, band statistics, DEFLATE
// compressed and tiled, so it opens in QGIS and GDAL at the right place and scale.

#include <string>

#include "gridding/grid.hpp"

namespace auvmag::exporting {

/// The nodata value written to the file. A finite number rather than NaN: every GIS (QGIS,
/// ArcGIS, Surfer, Oasis montaj) honours it, whereas NaN nodata trips some of them.
constexpr double kGeoTiffNoData = -99999.0;

struct GeoTiffOptions {
  std::string band_description = "anomaly";  ///< the gridded field's name
  std::string units = "nT";
};

/// Writes the grid atomically: to "<dir>/.<name>.tmp-<pid>.tif", then renamed over `path`.
/// NaN cells become kGeoTiffNoData. Throws Error naming the path on failure; the destination
/// is then untouched and no temporary file is left.
void writeGeoTiff(const std::string& path, const gridding::Grid& grid,
                  const GeoTiffOptions& options = {});

/// Reads a one-band north-up GeoTIFF in a WGS 84 / UTM zone (what writeGeoTiff writes, or a
/// compatible file): nodata cells become NaN. Throws Error naming the path otherwise.
gridding::Grid readGeoTiff(const std::string& path);

}  // namespace auvmag::exporting
