#include "export/geotiff.hpp"

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "common/error.hpp"
#include "export/gdal_support.hpp"

namespace auvmag::exporting {

void writeGeoTiff(const std::string& path, const gridding::Grid& grid,
                  const GeoTiffOptions& options) {
  if (grid.cols <= 0 || grid.rows <= 0 ||
      grid.values.size() != static_cast<std::size_t>(grid.cols) * grid.rows) {
    throw Error("cannot write " + path + ": the grid is empty or inconsistent");
  }
  if (grid.utm_zone < 1 || grid.utm_zone > 60) {
    throw Error("cannot write " + path + ": the grid has no UTM zone");
  }
  ensureGdalRegistered();
  GDALDriver* driver = GetGDALDriverManager()->GetDriverByName("GTiff");
  if (!driver) throw Error("cannot write " + path + ": GDAL has no GTiff driver");

  const QuietGdalErrors quiet;
  const std::string tmp = temporaryPath(path, ".tif");
  try {
    char** create_options = nullptr;
    create_options = CSLSetNameValue(create_options, "COMPRESS", "DEFLATE");
    create_options = CSLSetNameValue(create_options, "PREDICTOR", "3");  // floating point
    create_options = CSLSetNameValue(create_options, "TILED", "YES");
    create_options = CSLSetNameValue(create_options, "BIGTIFF", "IF_SAFER");
    GdalDataset ds(
        driver->Create(tmp.c_str(), grid.cols, grid.rows, 1, GDT_Float32, create_options));
    CSLDestroy(create_options);
    if (!ds) throw Error("cannot write " + path + ": " + lastGdalError());

    double transform[6] = {grid.west_m, grid.cell_m, 0.0, grid.north_m, 0.0, -grid.cell_m};
    OGRSpatialReference srs;
    if (srs.importFromEPSG(grid.epsg()) != OGRERR_NONE) {
      throw Error("cannot write " + path + ": unknown EPSG:" + std::to_string(grid.epsg()));
    }
    if (ds->SetGeoTransform(transform) != CE_None || ds->SetSpatialRef(&srs) != CE_None) {
      throw Error("cannot write " + path + ": " + lastGdalError());
    }
    GDALRasterBand* band = ds->GetRasterBand(1);
    band->SetNoDataValue(kGeoTiffNoData);
    band->SetDescription(options.band_description.c_str());
    band->SetUnitType(options.units.c_str());

    std::vector<float> row(static_cast<std::size_t>(grid.cols));
    for (int r = 0; r < grid.rows; ++r) {
      for (int c = 0; c < grid.cols; ++c) {
        const double v = grid.at(c, r);
        row[static_cast<std::size_t>(c)] =
            static_cast<float>(std::isfinite(v) ? v : kGeoTiffNoData);
      }
      if (band->RasterIO(GF_Write, 0, r, grid.cols, 1, row.data(), grid.cols, 1, GDT_Float32, 0,
                         0) != CE_None) {
        throw Error("cannot write " + path + ": " + lastGdalError());
      }
    }
    double minimum = 0, maximum = 0, mean = 0, std_dev = 0;
    // An all-nodata grid has no statistics; that is not an error for the file.
    band->ComputeStatistics(FALSE, &minimum, &maximum, &mean, &std_dev, nullptr, nullptr);
    if (ds.close() != CE_None) throw Error("cannot write " + path + ": " + lastGdalError());
    renameOver(tmp, path);
  } catch (...) {
    removeQuietly(tmp);
    throw;
  }
}

gridding::Grid readGeoTiff(const std::string& path) {
  ensureGdalRegistered();
  const QuietGdalErrors quiet;
  GdalDataset ds(static_cast<GDALDataset*>(
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!ds) throw Error("cannot read " + path + ": " + lastGdalError());
  if (ds->GetRasterCount() < 1) throw Error("cannot read " + path + ": no raster band");
  double t[6];
  if (ds->GetGeoTransform(t) != CE_None || t[2] != 0 || t[4] != 0 || t[5] != -t[1]) {
    throw Error("cannot read " + path + ": not a north-up grid of square cells");
  }
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  int northern = 0;
  const int zone = srs ? srs->GetUTMZone(&northern) : 0;
  if (zone < 1 || zone > 60) throw Error("cannot read " + path + ": not in a UTM zone");

  gridding::Grid grid;
  grid.utm_zone = zone;
  grid.northern = northern != 0;
  grid.west_m = t[0];
  grid.north_m = t[3];
  grid.cell_m = t[1];
  grid.cols = ds->GetRasterXSize();
  grid.rows = ds->GetRasterYSize();
  grid.values.resize(static_cast<std::size_t>(grid.cols) * grid.rows);
  GDALRasterBand* band = ds->GetRasterBand(1);
  if (band->RasterIO(GF_Read, 0, 0, grid.cols, grid.rows, grid.values.data(), grid.cols, grid.rows,
                     GDT_Float64, 0, 0) != CE_None) {
    throw Error("cannot read " + path + ": " + lastGdalError());
  }
  int has_nodata = 0;
  const double nodata = band->GetNoDataValue(&has_nodata);
  for (double& v : grid.values) {
    if (!std::isfinite(v) || (has_nodata && v == nodata)) v = gridding::Grid::kNoData;
  }
  return grid;
}

}  // namespace auvmag::exporting
