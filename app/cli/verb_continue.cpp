#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "common/path_guard.hpp"
#include "continuation/upward.hpp"
#include "export/geotiff.hpp"
#include "gridding/interpolate.hpp"
#include "terminal_progress.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

struct ContinueArgs {
  std::string input;
  double height_m = 0;
  std::string detrend = "plane";
  double pad_heights = continuation::ContinuationOptions{}.pad_heights;
  std::string out;
};

void printRange(const char* what, const gridding::ValueRange& r) {
  std::printf("%-10s %10.3f to %10.3f nT  (peak to peak %.3f nT)\n", what, r.min, r.max,
              r.max - r.min);
}

}  // namespace

Runner addContinueVerb(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ContinueArgs>();
  app.footer(
      "Continues a gridded anomaly upward by --height metres (away from the sources) with a 2D "
      "FFT: each wavenumber k is multiplied by exp(-|k| h) (Blakely 1995, section 12.1), e.g. to "
      "compare an AUV map with a sea-surface or airborne survey. Gaps are filled for the "
      "transform and left as nodata in the output; a plane (or the mean) is removed first and "
      "added back; the grid is padded by mirroring with a cosine taper so that the edges do not "
      "wrap round. Downward continuation (negative height) is refused: it is unstable.");
  app.add_option("MAP", args->input, "GeoTIFF grid (as written by `auvmag grid`)")->required();
  app.add_option("--height", args->height_m, "Height to continue up by (m, >= 0)")->required();
  app.add_option("--detrend", args->detrend,
                 "Removed before the FFT, added back after: plane or mean")
      ->capture_default_str()
      ->check(CLI::IsMember({"plane", "mean"}));
  app.add_option("--pad-heights", args->pad_heights,
                 "Padding on each side, in heights (at least half the grid is always padded)")
      ->capture_default_str()
      ->check(CLI::NonNegativeNumber);
  app.add_option("--out", args->out, "GeoTIFF to write")->required();
  return [args, &global] {
    requireDistinctPaths({{args->input, "MAP"}}, {{args->out, "--out"}});
    continuation::ContinuationOptions options;
    options.detrend =
        args->detrend == "mean" ? continuation::Detrend::Mean : continuation::Detrend::Plane;
    options.pad_heights = args->pad_heights;
    const gridding::Grid grid = exporting::readGeoTiff(args->input);
    TerminalProgress bar(global.quiet);
    const gridding::Grid up =
        continuation::continueUpward(grid, args->height_m, options, &bar.progress());
    bar.finish();
    std::printf("grid       %d x %d cells of %.3f m, EPSG:%d\n", grid.cols, grid.rows, grid.cell_m,
                grid.epsg());
    std::printf("height     %.3f m up\n", args->height_m);
    printRange("input", gridding::valueRange(grid));
    printRange("continued", gridding::valueRange(up));
    char description[96];
    std::snprintf(description, sizeof description, "anomaly continued %g m up", args->height_m);
    exporting::GeoTiffOptions tiff;
    tiff.band_description = description;
    exporting::writeGeoTiff(args->out, up, tiff);
    std::printf("\nwrote %s\n", args->out.c_str());
  };
}

}  // namespace auvmag::cli
