#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "common/error.hpp"
#include "common/path_guard.hpp"
#include "common/time.hpp"
#include "export/geotiff.hpp"
#include "gridding/interpolate.hpp"
#include "terminal_progress.hpp"
#include "transforms/transforms.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

struct TransformArgs {
  std::string input;
  std::string op;
  double inclination_deg = NAN;
  double declination_deg = NAN;
  std::string date;
  double pad_m = transforms::TransformOptions{}.pad_m;
  double min_rtp_inclination_deg = transforms::TransformOptions{}.min_rtp_inclination_deg;
  std::string out;
};

void printRange(const char* what, const gridding::ValueRange& r, const char* units) {
  std::printf("%-10s %12.5g to %12.5g %s\n", what, r.min, r.max, units);
}

// The RTP's field direction: given, or the IGRF's at the grid centre on --date.
transforms::FieldDirection fieldDirection(const TransformArgs& args, const gridding::Grid& grid) {
  const bool given = !std::isnan(args.inclination_deg) || !std::isnan(args.declination_deg);
  if (given && !args.date.empty()) {
    throw UsageError("give either --inclination-deg and --declination-deg or --date, not both");
  }
  if (given) {
    if (std::isnan(args.inclination_deg) || std::isnan(args.declination_deg)) {
      throw UsageError("--inclination-deg and --declination-deg go together");
    }
    return {args.inclination_deg, args.declination_deg};
  }
  if (args.date.empty()) {
    throw UsageError(
        "--op rtp needs the main field's direction: --inclination-deg and --declination-deg, "
        "or --date (ISO 8601) for the IGRF's at the grid centre");
  }
  const auto unix_s = parseIsoTime(args.date);
  if (!unix_s) {
    throw UsageError("--date '" + args.date +
                     "' is not an ISO 8601 UTC time (2024-05-01 or 2024-05-01T10:00:00Z)");
  }
  return transforms::mainFieldDirection(grid, *unix_s);
}

void addOptions(CLI::App& app, TransformArgs& args) {
  app.add_option("MAP", args.input, "GeoTIFF grid (as written by `auvmag grid`)")->required();
  app.add_option("--op", args.op, "Transform: rtp, dx, dy, dz, dz2, thg, as or tilt")
      ->required()
      ->check([](const std::string& name) {
        try {
          transforms::parseTransform(name);
          return std::string();
        } catch (const Error& e) {
          return std::string(e.what());
        }
      });
  app.add_option("--inclination-deg", args.inclination_deg,
                 "Main field inclination for rtp (degrees, positive down)")
      ->check(CLI::Range(-90.0, 90.0));
  app.add_option("--declination-deg", args.declination_deg,
                 "Main field declination for rtp (degrees clockwise from grid north)")
      ->check(CLI::Range(-180.0, 360.0));
  app.add_option("--date", args.date,
                 "For rtp: the survey's time (ISO 8601); the direction is the IGRF's at the grid "
                 "centre");
  app.add_option("--pad-m", args.pad_m,
                 "Padding on each side (m); at least half the grid is always padded")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--min-rtp-inclination-deg", args.min_rtp_inclination_deg,
                 "Below this |inclination| the rtp is refused (degrees)")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 90.0));
  app.add_option("--out", args.out, "GeoTIFF to write")->required();
}

}  // namespace

Runner addTransformVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<TransformArgs>();
  app.footer(
      "Transforms a gridded anomaly in the wavenumber domain so that compact sources stand out: "
      "rtp (reduction to the pole, nT), dx, dy, dz (first derivatives east, north and down, "
      "nT/m), dz2 (second vertical derivative, nT/m^2), thg (total horizontal gradient, nT/m), "
      "as (analytic signal amplitude, nT/m) and tilt (tilt angle, degrees). Gaps, padding and "
      "taper are those of `auvmag continue`; a plane is removed first and its exact derivative "
      "put back. Nodata cells stay nodata.");
  addOptions(app, *args);
  return [args, &global] {
    requireDistinctPaths({{args->input, "MAP"}}, {{args->out, "--out"}});
    const transforms::Transform op = transforms::parseTransform(args->op);
    const gridding::Grid grid = exporting::readGeoTiff(args->input);
    transforms::TransformOptions options;
    options.pad_m = args->pad_m;
    options.min_rtp_inclination_deg = args->min_rtp_inclination_deg;
    if (op == transforms::Transform::Rtp) options.field = fieldDirection(*args, grid);
    TerminalProgress bar(global.quiet);
    const gridding::Grid result = transforms::transformGrid(grid, op, options, &bar.progress());
    bar.finish();
    std::printf("grid       %d x %d cells of %.3f m, EPSG:%d\n", grid.cols, grid.rows, grid.cell_m,
                grid.epsg());
    std::printf("op         %s\n", transforms::transformName(op));
    if (op == transforms::Transform::Rtp) {
      std::printf("field      inclination %.3f deg, declination %.3f deg (from grid north)\n",
                  options.field.inclination_deg, options.field.declination_deg);
    }
    printRange("input", gridding::valueRange(grid), "nT");
    printRange(transforms::transformName(op), gridding::valueRange(result),
               transforms::transformUnits(op));
    exporting::GeoTiffOptions tiff;
    tiff.band_description = transforms::transformName(op);
    tiff.units = transforms::transformUnits(op);
    exporting::writeGeoTiff(args->out, result, tiff);
    std::printf("\nwrote %s\n", args->out.c_str());
  };
}

}  // namespace auvmag::cli
