#pragma once
// The peer for the gridding tests and benchmark: GDAL's own `gdal_grid -a linear` (Delaunay +
// barycentric, Debian gdal-bin) run on the same points, the same extent and the same cell.

#include <gdal_priv.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "gridding/grid.hpp"

namespace auvmag::test {

struct PeerPoints {
  std::string vrt;  ///< OGR VRT over the CSV, layer "points", geometry x, y, z
};

/// Writes x,y,z as CSV plus the VRT that gdal_grid reads.
inline PeerPoints writePeerPoints(const std::string& dir, const std::vector<double>& x,
                                  const std::vector<double>& y, const std::vector<double>& z) {
  std::filesystem::create_directories(dir);
  const std::string csv = dir + "/points.csv";
  std::FILE* f = std::fopen(csv.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + csv);
  std::fprintf(f, "x,y,z\n");
  for (std::size_t i = 0; i < x.size(); ++i)
    std::fprintf(f, "%.17g,%.17g,%.17g\n", x[i], y[i], z[i]);
  std::fclose(f);
  PeerPoints p{dir + "/points.vrt"};
  f = std::fopen(p.vrt.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + p.vrt);
  std::fprintf(f,
               "<OGRVRTDataSource><OGRVRTLayer name=\"points\">"
               "<SrcDataSource>%s</SrcDataSource><SrcLayer>points</SrcLayer>"
               "<GeometryType>wkbPoint</GeometryType>"
               "<GeometryField encoding=\"PointFromColumns\" x=\"x\" y=\"y\" z=\"z\"/>"
               "</OGRVRTLayer></OGRVRTDataSource>\n",
               csv.c_str());
  std::fclose(f);
  return p;
}

/// The gdal_grid command for the grid's extent and size (nodata −99999 outside the hull).
inline std::string gdalGridCommand(const PeerPoints& points, const gridding::Grid& like,
                                   const std::string& out, const std::string& env = "") {
  char cmd[2048];
  std::snprintf(cmd, sizeof cmd,
                "%sgdal_grid -q -a linear:radius=0:nodata=-99999 -ot Float64 -of GTiff -l points "
                "-txe %.17g %.17g -tye %.17g %.17g -outsize %d %d '%s' '%s'",
                env.c_str(), like.west_m, like.west_m + like.cols * like.cell_m, like.north_m,
                like.north_m - like.rows * like.cell_m, like.cols, like.rows, points.vrt.c_str(),
                out.c_str());
  return cmd;
}

/// Reads gdal_grid's output back onto the cells of `like` (NaN where it wrote nodata).
inline gridding::Grid readPeerGrid(const std::string& path, const gridding::Grid& like) {
  GDALAllRegister();
  GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly));
  if (!ds) throw std::runtime_error("cannot open " + path);
  double t[6];
  ds->GetGeoTransform(t);
  const int cols = ds->GetRasterXSize(), rows = ds->GetRasterYSize();
  std::vector<double> v(static_cast<std::size_t>(cols) * rows);
  if (ds->GetRasterBand(1)->RasterIO(GF_Read, 0, 0, cols, rows, v.data(), cols, rows, GDT_Float64,
                                     0, 0) != CE_None) {
    GDALClose(ds);
    throw std::runtime_error("cannot read " + path);
  }
  GDALClose(ds);
  gridding::Grid g = like;
  g.values.assign(like.values.size(), gridding::Grid::kNoData);
  // Place each pixel by its centre, whichever way up gdal_grid wrote the raster.
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) {
      const double x = t[0] + (c + 0.5) * t[1], y = t[3] + (r + 0.5) * t[5];
      const long col = std::lround((x - like.west_m) / like.cell_m - 0.5);
      const long row = std::lround((like.north_m - y) / like.cell_m - 0.5);
      const double value = v[static_cast<std::size_t>(r) * cols + c];
      if (col >= 0 && col < like.cols && row >= 0 && row < like.rows && value != -99999.0) {
        g.at(static_cast<int>(col), static_cast<int>(row)) = value;
      }
    }
  }
  return g;
}

}  // namespace auvmag::test
