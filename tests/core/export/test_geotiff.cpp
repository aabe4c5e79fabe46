#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "export/geotiff.hpp"
#include "gridding/utm.hpp"
#include "test_output.hpp"

using namespace auvmag;
using gridding::Grid;

namespace {

/// 7 × 5 cells of 2.5 m in zone 32N near 43N 6E; value = 10·col − row, one NaN cell.
Grid sampleGrid(int zone = 32, bool northern = true, double west = 255460.0,
                double north = 4765030.0) {
  Grid g;
  g.utm_zone = zone;
  g.northern = northern;
  g.west_m = west;
  g.north_m = north;
  g.cell_m = 2.5;
  g.cols = 7;
  g.rows = 5;
  g.values.resize(35);
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 7; ++c) g.at(c, r) = 10.0 * c - r + 0.25;
  }
  g.at(3, 2) = Grid::kNoData;
  return g;
}

// A folder per file: the test cases run as separate, possibly parallel, ctest tests.
std::string freshPath(const std::string& name) {
  return (auvmag::testing::freshOutputDir("export_geotiff/" + name) / name).string();
}

std::string run(const std::string& cmd) {
  std::string out;
  std::FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) out.append(buf, n);
  REQUIRE(pclose(p) == 0);
  return out;
}

}  // namespace

TEST_CASE("GeoTIFF round trip through GDAL: EPSG, geotransform, nodata, Float32, values, stats") {
  const std::string path = freshPath("map.tif");
  const Grid g = sampleGrid();
  exporting::writeGeoTiff(path, g, {"anomaly", "nT"});

  GDALAllRegister();
  GDALDataset* ds = static_cast<GDALDataset*>(GDALOpen(path.c_str(), GA_ReadOnly));
  REQUIRE(ds != nullptr);
  CHECK(std::string(ds->GetDriver()->GetDescription()) == "GTiff");
  CHECK(ds->GetRasterXSize() == 7);
  CHECK(ds->GetRasterYSize() == 5);
  CHECK(ds->GetRasterCount() == 1);
  const OGRSpatialReference* srs = ds->GetSpatialRef();
  REQUIRE(srs != nullptr);
  CHECK(std::string(srs->GetAuthorityName(nullptr)) == "EPSG");
  CHECK(std::string(srs->GetAuthorityCode(nullptr)) == "32632");
  double t[6];
  REQUIRE(ds->GetGeoTransform(t) == CE_None);
  CHECK(t[0] == 255460.0);
  CHECK(t[1] == 2.5);
  CHECK(t[2] == 0.0);
  CHECK(t[3] == 4765030.0);
  CHECK(t[4] == 0.0);
  CHECK(t[5] == -2.5);
  CHECK(std::string(ds->GetMetadataItem("COMPRESSION", "IMAGE_STRUCTURE")) == "DEFLATE");

  GDALRasterBand* band = ds->GetRasterBand(1);
  CHECK(band->GetRasterDataType() == GDT_Float32);
  int has_nodata = 0;
  CHECK(band->GetNoDataValue(&has_nodata) == exporting::kGeoTiffNoData);
  CHECK(has_nodata == 1);
  CHECK(std::string(band->GetUnitType()) == "nT");
  CHECK(std::string(band->GetDescription()) == "anomaly");
  int block_x = 0, block_y = 0;
  band->GetBlockSize(&block_x, &block_y);
  CHECK(block_x == block_y);  // tiled, not strips

  float v[35];
  REQUIRE(band->RasterIO(GF_Read, 0, 0, 7, 5, v, 7, 5, GDT_Float32, 0, 0) == CE_None);
  CHECK(v[0] == 0.25f);              // col 0, row 0 (north-west)
  CHECK(v[6] == 60.25f);             // col 6, row 0
  CHECK(v[4 * 7 + 1] == 6.25f);      // col 1, row 4 (south)
  CHECK(v[2 * 7 + 3] == -99999.0f);  // the NaN cell

  // Statistics are in the file itself (no .aux.xml sidecar), over the valid cells only.
  CHECK(std::string(band->GetMetadataItem("STATISTICS_MINIMUM")) == "-3.75");
  CHECK(std::string(band->GetMetadataItem("STATISTICS_MAXIMUM")) == "60.25");
  GDALClose(ds);
  CHECK_FALSE(std::filesystem::exists(path + ".aux.xml"));
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  for (const auto& entry : std::filesystem::directory_iterator(folder)) {
    CHECK(entry.path().filename().string().find(".tmp-") == std::string::npos);
  }

  const Grid back = exporting::readGeoTiff(path);
  CHECK(back.utm_zone == 32);
  CHECK(back.northern);
  CHECK(back.west_m == g.west_m);
  CHECK(back.north_m == g.north_m);
  CHECK(back.cell_m == g.cell_m);
  REQUIRE(back.values.size() == g.values.size());
  CHECK(std::isnan(back.at(3, 2)));
  CHECK(back.at(5, 1) == Approx(g.at(5, 1)).margin(1e-6));
}

TEST_CASE("southern hemisphere grid carries EPSG:32723") {
  const std::string path = freshPath("south.tif");
  exporting::writeGeoTiff(path, sampleGrid(23, false, 686000.0, 7400000.0));
  const Grid back = exporting::readGeoTiff(path);
  CHECK(back.utm_zone == 23);
  CHECK_FALSE(back.northern);
  CHECK(back.epsg() == 32723);
}

TEST_CASE("gdalinfo puts the GeoTIFF at the right place") {
  const std::string path = freshPath("place.tif");
  const Grid g = sampleGrid();
  exporting::writeGeoTiff(path, g);
  const auto info = nlohmann::json::parse(run("gdalinfo -json -stats '" + path + "'"));
  const auto& ul = info["cornerCoordinates"]["upperLeft"];
  CHECK(ul[0].get<double>() == 255460.0);
  CHECK(ul[1].get<double>() == 4765030.0);
  const auto& lr = info["cornerCoordinates"]["lowerRight"];
  CHECK(lr[0].get<double>() == 255460.0 + 7 * 2.5);
  CHECK(lr[1].get<double>() == 4765030.0 - 5 * 2.5);
  // The upper-left corner in WGS84 as GDAL reprojects it, against GeographicLib's inverse.
  double lat = 0, lon = 0;
  gridding::fromUtm(gridding::UtmZone{32, true}, 255460.0, 4765030.0, lat, lon);
  CHECK(lat == Approx(43.0).margin(0.01));
  CHECK(lon == Approx(6.0).margin(0.01));
  const auto& ring = info["wgs84Extent"]["coordinates"][0];
  double west = 180, north = -90;
  for (const auto& p : ring) {
    west = std::min(west, p[0].get<double>());
    north = std::max(north, p[1].get<double>());
  }
  CHECK(west == Approx(lon).margin(1e-6));
  CHECK(north == Approx(lat).margin(1e-5));
  CHECK(info["bands"][0]["noDataValue"].get<double>() == -99999.0);
  CHECK(info["bands"][0]["type"].get<std::string>() == "Float32");
  CHECK(info["bands"][0]["minimum"].get<double>() == -3.75);
}

TEST_CASE("a GeoTIFF that cannot be written leaves nothing behind and names the path") {
  const std::string path = freshPath("unwritable") + "/no/such/dir/map.tif";
  try {
    exporting::writeGeoTiff(path, sampleGrid());
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
  }
  Grid zoneless = sampleGrid();
  zoneless.utm_zone = 0;
  const std::string zoneless_path = freshPath("zoneless.tif");
  CHECK_THROWS_AS(exporting::writeGeoTiff(zoneless_path, zoneless), Error);
  CHECK_FALSE(std::filesystem::exists(zoneless_path));
  CHECK_THROWS_AS(exporting::readGeoTiff(freshPath("missing.tif")), Error);
}

TEST_CASE("writeGeoTiff removes the temporaries a killed writer left, and leaves none itself") {
  const std::string path = freshPath("stale.tif");
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  const pid_t child = fork();
  if (child == 0) _exit(0);
  waitpid(child, nullptr, 0);
  // What GDAL's GTiff driver leaves when the writer is killed mid-file.
  const std::string stale = "." + std::filesystem::path(path).filename().string() + ".tmp-" +
                            std::to_string(child) + ".tif";
  for (const std::string& name : {stale, stale + ".aux.xml"}) {
    std::FILE* f = std::fopen((dir / name).c_str(), "w");
    REQUIRE(f != nullptr);
    std::fclose(f);
  }
  exporting::writeGeoTiff(path, sampleGrid());
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    names.push_back(entry.path().filename().string());
  }
  REQUIRE(names == std::vector<std::string>{"stale.tif"});
}
