#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <sys/resource.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "common/error.hpp"
#include "export/geopackage.hpp"
#include "gridding/utm.hpp"
#include "test_output.hpp"

using namespace auvmag;

namespace {

/// Two profiles of 50 samples (lines "L1" northward, "7" eastward) and 10 samples on none.
processing::ProcessedSurvey sampleSurvey() {
  processing::ProcessedSurvey s;
  s.line_names = {"L1", "7"};
  s.field_names = {"tmi_filt", "anomaly"};
  s.fields.resize(2);
  for (int i = 0; i < 110; ++i) {
    s.time_s.push_back(1714554000.0 + 0.1 * i);
    const int line = i < 50 ? 0 : (i < 100 ? 1 : -1);
    s.lat_deg.push_back(43.0 + (line == 0 ? 1e-5 * i : 0.0));
    s.lon_deg.push_back(6.0 + (line == 1 ? 1e-5 * (i - 50) : 0.0));
    s.depth_m.push_back(30.0);
    s.line.push_back(line);
    s.fields[0].push_back(47000.0 + i);
    s.fields[1].push_back(line == 0 ? 2.0 : (line == 1 ? -4.0 : std::nan("")));
  }
  return s;
}

std::vector<exporting::CrossoverRecord> sampleCrossovers() {
  return {{1714554000.5, 1714554006.0, "L1", "7", 43.0, 6.0, 2.0, -4.0, 6.0},
          {1714554001.0, 1714554007.0, "L1", "7", 43.00001, 6.00001, 1.5, -3.5, 5.0}};
}

// A folder per file: the test cases run as separate, possibly parallel, ctest tests.
std::string freshPath(const std::string& name) {
  return (auvmag::testing::freshOutputDir("export_geopackage/" + name) / name).string();
}

GDALDataset* openVector(const std::string& path) {
  GDALAllRegister();
  return static_cast<GDALDataset*>(
      GDALOpenEx(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
}

}  // namespace

TEST_CASE("GeoPackage layers and feature counts read back through OGR (WGS 84)") {
  const std::string path = freshPath("survey.gpkg");
  const auto crossovers = sampleCrossovers();
  exporting::GeoPackageOptions options;
  options.sample_step = 5;
  exporting::writeGeoPackage(path, sampleSurvey(), &crossovers, options);

  GDALDataset* ds = openVector(path);
  REQUIRE(ds != nullptr);
  CHECK(std::string(ds->GetDriver()->GetDescription()) == "GPKG");
  CHECK(ds->GetLayerCount() == 3);

  OGRLayer* tracks = ds->GetLayerByName("tracks");
  REQUIRE(tracks != nullptr);
  CHECK(tracks->GetFeatureCount() == 2);
  CHECK(std::string(tracks->GetSpatialRef()->GetAuthorityCode(nullptr)) == "4326");
  tracks->ResetReading();
  OGRFeature* f = tracks->GetNextFeature();
  REQUIRE(f != nullptr);
  CHECK(std::string(f->GetFieldAsString("line")) == "L1");
  CHECK(f->GetFieldAsInteger64("samples") == 50);
  CHECK(f->GetFieldAsDouble("mean_anomaly") == 2.0);
  CHECK(f->GetFieldAsDouble("mean_tmi_filt") == Approx(47024.5));  // mean of 47000..47049
  CHECK(std::string(f->GetFieldAsString("start")) == "2024-05-01T09:00:00.000Z");
  const auto* line = f->GetGeometryRef()->toLineString();
  REQUIRE(line->getNumPoints() == 50);
  CHECK(line->getX(0) == Approx(6.0));  // x = longitude
  CHECK(line->getY(49) == Approx(43.00049));
  OGRFeature::DestroyFeature(f);

  OGRLayer* samples = ds->GetLayerByName("samples");
  REQUIRE(samples != nullptr);
  CHECK(samples->GetFeatureCount() == 22);  // every 5th of 110

  OGRLayer* xo = ds->GetLayerByName("crossovers");
  REQUIRE(xo != nullptr);
  CHECK(xo->GetFeatureCount() == 2);
  xo->ResetReading();
  f = xo->GetNextFeature();
  REQUIRE(f != nullptr);
  CHECK(f->GetFieldAsDouble("difference") == 6.0);
  CHECK(std::string(f->GetFieldAsString("line_b")) == "7");
  CHECK(std::string(f->GetFieldAsString("time_a")) == "2024-05-01T09:00:00.500Z");
  OGRFeature::DestroyFeature(f);
  GDALClose(ds);
}

TEST_CASE("GeoPackage in the UTM zone, without samples and crossovers") {
  const std::string path = freshPath("utm.gpkg");
  exporting::GeoPackageOptions options;
  options.epsg = 32632;
  exporting::writeGeoPackage(path, sampleSurvey(), nullptr, options);
  GDALDataset* ds = openVector(path);
  REQUIRE(ds != nullptr);
  CHECK(ds->GetLayerCount() == 1);
  OGRLayer* tracks = ds->GetLayerByName("tracks");
  REQUIRE(tracks != nullptr);
  CHECK(std::string(tracks->GetSpatialRef()->GetAuthorityCode(nullptr)) == "32632");
  tracks->ResetReading();
  OGRFeature* f = tracks->GetNextFeature();
  REQUIRE(f != nullptr);
  double e = 0, n = 0;
  gridding::toUtm(gridding::UtmZone{32, true}, 43.0, 6.0, e, n);
  const auto* line = f->GetGeometryRef()->toLineString();
  CHECK(line->getX(0) == Approx(e).margin(1e-6));
  CHECK(line->getY(0) == Approx(n).margin(1e-6));
  OGRFeature::DestroyFeature(f);
  GDALClose(ds);
  exporting::GeoPackageOptions web_mercator;
  web_mercator.epsg = 3857;
  CHECK_THROWS_AS(
      exporting::writeGeoPackage(freshPath("bad.gpkg"), sampleSurvey(), nullptr, web_mercator),
      Error);
}

TEST_CASE("crossovers.csv is read by column name, bad rows name file, line and column") {
  const std::string path = freshPath("crossovers.csv");
  {
    std::ofstream out(path);
    out << "time_a,time_b,line_a,line_b,lat,lon,value_a,value_b,difference\n"
           "2024-05-01T09:00:00.500Z,2024-05-01T09:00:06Z,L1,7,43.0,6.0,2.0,-4.0,6.0\n"
           "1714554001,1714554007,L1,7,43.00001,6.00001,1.5,-3.5,5.0\n";
  }
  const auto rows = exporting::readCrossoversCsv(path);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].time_a_s == 1714554000.5);
  CHECK(rows[0].line_b == "7");
  CHECK(rows[1].time_b_s == 1714554007.0);
  CHECK(rows[1].difference == 5.0);
  {
    std::ofstream out(path);
    out << "time_a,time_b,line_a,line_b,lat,lon,value_a,value_b,difference\n"
           "1714554001,1714554007,L1,7,43.0,6.0,2.0,oops,6.0\n";
  }
  try {
    exporting::readCrossoversCsv(path);
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(e.line() == 2);
    CHECK(e.column() == 8);
    CHECK(e.file() == path);
  }
  {
    std::ofstream out(path);
    out << "time_a,time_b,line_a,line_b,lat,lon,value_a,value_b\n";
  }
  CHECK_THROWS_AS(exporting::readCrossoversCsv(path), InputError);
}

TEST_CASE("a GeoPackage write that runs out of space names the file and SQLite's cause") {
  const std::string path = freshPath("full.gpkg");
  // A file-size limit makes every write past 16 kB fail as on a full disk (EFBIG, not a signal).
  struct rlimit saved {};
  REQUIRE(getrlimit(RLIMIT_FSIZE, &saved) == 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = 16 * 1024;
  REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::string message;
  try {
    exporting::GeoPackageOptions options;
    options.sample_step = 1;
    exporting::writeGeoPackage(path, sampleSurvey(), nullptr, options);
  } catch (const Error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  CHECK_THAT(message, Catch::StartsWith("cannot write " + path + ": "));
  CHECK_THAT(message, Catch::EndsWith(" (disk full?)"));
  CHECK_THAT(message, !Catch::Contains("no such table"));
  CHECK_FALSE(std::filesystem::exists(path));
}

TEST_CASE("GeoPackage masks layer: polygons as drawn, time and range masks as their track") {
  const std::string path = freshPath("masks.gpkg");
  cleaning::CleaningSettings settings;
  cleaning::Mask time, poly, range;
  time.reason = "descent";
  poly.kind = cleaning::MaskKind::Polygon;
  poly.reason = "wake";
  poly.polygon_deg = {{43.0, 6.0}, {43.001, 6.0}, {43.001, 6.001}, {43.0, 6.001}};
  range.kind = cleaning::MaskKind::Range;
  range.reason = "too close to the seabed";
  settings.masks = {time, poly, range};
  cleaning::CleaningReport report;
  report.masked_samples = {10, 3, 7};
  // The time mask: samples 0–9 of L1 (one stretch); the range mask: 60–64 and 70–71 of "7".
  report.mask_runs = {{{0, 9}}, {{20, 22}}, {{60, 64}, {70, 71}}};
  exporting::GeoPackageOptions options;
  options.cleaning = &settings;
  options.cleaning_report = &report;
  exporting::writeGeoPackage(path, sampleSurvey(), nullptr, options);

  GDALDataset* ds = openVector(path);
  REQUIRE(ds != nullptr);
  OGRLayer* masks = ds->GetLayerByName("masks");
  REQUIRE(masks != nullptr);
  REQUIRE(masks->GetFeatureCount() == 3);
  masks->ResetReading();
  OGRFeature* f = masks->GetNextFeature();
  CHECK(std::string(f->GetFieldAsString("kind")) == "time");
  CHECK(std::string(f->GetFieldAsString("reason")) == "descent");
  CHECK(f->GetFieldAsInteger64("samples") == 10);
  const auto* track = f->GetGeometryRef()->toMultiLineString();
  REQUIRE(track->getNumGeometries() == 1);
  CHECK(track->getGeometryRef(0)->getNumPoints() == 10);
  CHECK(track->getGeometryRef(0)->getY(9) == Approx(43.00009));
  OGRFeature::DestroyFeature(f);
  f = masks->GetNextFeature();
  CHECK(std::string(f->GetFieldAsString("kind")) == "polygon");
  const auto* ring = f->GetGeometryRef()->toPolygon()->getExteriorRing();
  CHECK(ring->getNumPoints() == 5);  // closed
  CHECK(ring->getX(2) == Approx(6.001));
  CHECK(ring->getY(2) == Approx(43.001));
  OGRFeature::DestroyFeature(f);
  f = masks->GetNextFeature();
  CHECK(std::string(f->GetFieldAsString("reason")) == "too close to the seabed");
  CHECK(f->GetFieldAsInteger64("samples") == 7);
  const auto* stretches = f->GetGeometryRef()->toMultiLineString();
  REQUIRE(stretches->getNumGeometries() == 2);
  CHECK(stretches->getGeometryRef(0)->getNumPoints() == 5);
  CHECK(stretches->getGeometryRef(1)->getNumPoints() == 2);
  OGRFeature::DestroyFeature(f);
  GDALClose(ds);
}

TEST_CASE("a GeoPackage is stamped with its survey's last sample, so rewriting it is the same") {
  const std::string first = freshPath("first.gpkg");
  const std::string second = freshPath("second.gpkg");
  const auto crossovers = sampleCrossovers();
  exporting::writeGeoPackage(first, sampleSurvey(), &crossovers, {});
  // GDAL's own stamps have milliseconds: a clock's would differ after this.
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  exporting::writeGeoPackage(second, sampleSurvey(), &crossovers, {});
  CHECK(testing::fileText(first) == testing::fileText(second));

  GDALDataset* ds = openVector(first);
  REQUIRE(ds != nullptr);
  OGRLayer* stamps =
      ds->ExecuteSQL("SELECT DISTINCT last_change FROM gpkg_contents", nullptr, nullptr);
  REQUIRE(stamps != nullptr);
  CHECK(stamps->GetFeatureCount() == 1);
  OGRFeature* f = stamps->GetNextFeature();
  REQUIRE(f != nullptr);
  // Sample 110 (OGR reads the column as a DateTime and prints it its own way).
  CHECK(std::string(f->GetFieldAsString(0)) == "2024/05/01 09:00:10.900+00");
  OGRFeature::DestroyFeature(f);
  ds->ReleaseResultSet(stamps);
  GDALClose(ds);
}
