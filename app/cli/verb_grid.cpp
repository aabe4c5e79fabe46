#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <string>

#include "common/error.hpp"
#include "common/path_guard.hpp"
#include "export/geopackage.hpp"
#include "export/geotiff.hpp"
#include "gridding/interpolate.hpp"
#include "pipeline/grid.hpp"
#include "processing/processed_csv.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

/// The GeoPackage's coordinates: geographic, or the grid's own UTM zone.
enum class GpkgCrs { Wgs84, Utm };

struct GridArgs {
  std::string processed;
  pipeline::GridSettings settings;
  std::string out;
  std::string gpkg;
  std::string crossovers;
  GpkgCrs gpkg_crs = GpkgCrs::Wgs84;
  std::size_t gpkg_sample_step = 0;
};

void printGrid(const gridding::Grid& g, const gridding::GridOptions& options, std::size_t samples) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  std::size_t filled = 0;
  for (double v : g.values) {
    if (!std::isfinite(v)) continue;
    ++filled;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  std::printf("samples     %zu with a position and a value\n", samples);
  std::printf("grid        %d x %d cells of %g m (%s, thinning %s, max distance %g m)\n", g.cols,
              g.rows, g.cell_m, gridding::methodName(options.method).c_str(),
              gridding::thinningName(options.thinning).c_str(), options.maxDistance_m());
  std::printf("zone        UTM %d%s (EPSG:%d)\n", g.utm_zone, g.northern ? "N" : "S", g.epsg());
  std::printf("extent      west %.2f east %.2f south %.2f north %.2f m\n", g.west_m,
              g.west_m + g.cols * g.cell_m, g.north_m - g.rows * g.cell_m, g.north_m);
  if (filled > 0) {
    std::printf("values      %.3f to %.3f nT\n", lo, hi);
  } else {
    std::printf("values      none\n");
  }
  std::printf("filled      %zu of %zu cells (%.1f %%)\n", filled, g.values.size(),
              100.0 * static_cast<double>(filled) / static_cast<double>(g.values.size()));
}

/// Frees every column but the position and the gridded field: at ten million samples the rest
/// is most of the memory, and only the GeoPackage reads it. (survey.size() is 0 after it.)
void keepOnlyField(processing::ProcessedSurvey& survey, const std::string& field) {
  std::vector<double>().swap(survey.time_s);
  std::vector<double>().swap(survey.depth_m);
  std::vector<std::int32_t>().swap(survey.line);
  std::vector<std::uint8_t>().swap(survey.flag);
  for (std::size_t k = 0; k < survey.fields.size(); ++k) {
    if (survey.field_names[k] != field) std::vector<double>().swap(survey.fields[k]);
  }
}

}  // namespace

Runner addGridVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<GridArgs>();
  app.footer(
      "Grids a field of processed.csv (docs/spec.md §4) to a GeoTIFF (docs/spec.md §6): one "
      "Float32 band in nT, in the UTM zone of the survey's centre, square cells, nodata "
      "(-99999) outside the samples' hull and farther than --max-distance from every sample.\n"
      "--gpkg also writes the tracks (one line per profile), optionally every Nth sample "
      "(--gpkg-sample-step) and the crossovers (--crossovers crossovers.csv) as GeoPackage "
      "layers.");
  app.add_option("PROCESSED", args->processed, "processed.csv (docs/spec.md §4)")->required();
  gridding::GridOptions& options = args->settings.options;
  app.add_option("--field", args->settings.field, "Column to grid")->capture_default_str();
  app.add_option("--cell", options.cell_m, "Cell size (m)")->required()->check(CLI::PositiveNumber);
  app.add_option("--method", options.method, "natural-neighbour (Sibson) or linear (Delaunay)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, gridding::Method>{
          {"natural-neighbour", gridding::Method::NaturalNeighbour},
          {"linear", gridding::Method::Linear}}))
      ->default_str("natural-neighbour");
  app.add_option("--thinning", options.thinning,
                 "block-median (each cell's median, as gmt blockmedian) or none (every sample)")
      ->transform(CLI::CheckedTransformer(std::map<std::string, gridding::Thinning>{
          {"block-median", gridding::Thinning::BlockMedian}, {"none", gridding::Thinning::None}}))
      ->default_str("block-median");
  app.add_option("--max-distance", options.max_distance_m,
                 "Cells farther than this from every sample are nodata (m; default 3 x cell)")
      ->check(CLI::PositiveNumber);
  app.add_option("--out", args->out, "GeoTIFF to write")->required();
  app.add_option("--gpkg", args->gpkg, "GeoPackage to write as well (tracks, samples, crossovers)");
  app.add_option("--crossovers", args->crossovers, "crossovers.csv to add to the GeoPackage")
      ->check(CLI::ExistingFile);
  app.add_option("--gpkg-crs", args->gpkg_crs,
                 "GeoPackage coordinates: wgs84 or utm (the grid's zone)")
      ->transform(CLI::CheckedTransformer(
          std::map<std::string, GpkgCrs>{{"wgs84", GpkgCrs::Wgs84}, {"utm", GpkgCrs::Utm}}))
      ->default_str("wgs84");
  app.add_option("--gpkg-sample-step,--gpkg-samples", args->gpkg_sample_step,
                 "Also write every Nth sample as points (0: none)")
      ->capture_default_str();
  return [args, &global] {
    requireDistinctPaths({{args->processed, "PROCESSED"}, {args->crossovers, "--crossovers"}},
                         {{args->out, "--out"}, {args->gpkg, "--gpkg"}});
    if (!args->crossovers.empty() && args->gpkg.empty()) {
      throw Error("--crossovers needs --gpkg: the crossovers go into the GeoPackage");
    }
    const pipeline::GridSettings& settings = args->settings;
    processing::ProcessedSurvey survey = processing::readProcessedCsv(args->processed);
    const std::vector<double>& values = survey.field(settings.field);
    if (args->gpkg.empty()) keepOnlyField(survey, settings.field);
    std::size_t usable = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
      usable += std::isfinite(survey.lat_deg[i]) && std::isfinite(survey.lon_deg[i]) &&
                std::isfinite(values[i]);
    }
    std::vector<exporting::CrossoverRecord> crossovers;
    if (!args->crossovers.empty()) crossovers = exporting::readCrossoversCsv(args->crossovers);

    TerminalProgress bar(global.quiet);
    const gridding::Grid grid = pipeline::grid(survey, values, settings.options, &bar.progress());
    exporting::writeGeoTiff(args->out, grid, {settings.field, "nT"});
    if (!args->gpkg.empty()) {
      exporting::GeoPackageOptions gpkg;
      gpkg.epsg = args->gpkg_crs == GpkgCrs::Utm ? grid.epsg() : 4326;
      gpkg.sample_step = args->gpkg_sample_step;
      exporting::writeGeoPackage(args->gpkg, survey,
                                 args->crossovers.empty() ? nullptr : &crossovers, gpkg,
                                 &bar.progress());
    }
    bar.finish();
    const std::string sparse = gridding::coverageWarning(grid, settings.options);
    if (!sparse.empty()) std::fprintf(stderr, "warning: %s\n", sparse.c_str());
    printGrid(grid, settings.options, usable);
    std::printf("wrote %s\n", args->out.c_str());
    if (!args->gpkg.empty()) std::printf("wrote %s\n", args->gpkg.c_str());
  };
}

}  // namespace auvmag::cli
