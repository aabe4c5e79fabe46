#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <regex>
#include <string>

#include "common/error.hpp"
#include "common/time.hpp"
#include "geomag/igrf.hpp"
#include "verbs.hpp"

namespace auvmag::cli {
namespace {

struct IgrfArgs {
  double lat_deg = 0;
  double lon_deg = 0;
  double height_m = 0;
  std::string time;
};

// TIME is ISO 8601 (docs/spec.md §2); a bare decimal year such as 2025.5 is also taken, as the
// official igrf14syn test values are given that way.
double decimalYearArgument(const std::string& text) {
  if (const auto t = parseIsoTime(text)) return decimalYear(*t);
  static const std::regex kDecimalYear("[0-9]{4}(\\.[0-9]+)?");
  if (std::regex_match(text, kDecimalYear)) return std::stod(text);
  throw Error("TIME '" + text +
              "' is neither an ISO 8601 UTC time (2024-05-01T10:00:00Z) nor a decimal year");
}

}  // namespace

Runner addIgrfVerb(CLI::App& app, const GlobalOptions&) {
  auto args = std::make_shared<IgrfArgs>();
  app.add_option("LAT", args->lat_deg, "Geodetic latitude, degrees (WGS84)")
      ->required()
      ->check(CLI::Range(-90.0, 90.0));
  app.add_option("LON", args->lon_deg, "East longitude, degrees")
      ->required()
      ->check(CLI::Range(-360.0, 360.0));
  app.add_option("HEIGHT_M", args->height_m,
                 "Height above the WGS84 ellipsoid, metres (a dive sample's height is -depth)")
      ->required()
      ->check(CLI::Range(-20e3, 10000e3));
  app.add_option("TIME", args->time, "UTC time, ISO 8601 (e.g. 2024-05-01T10:00:00Z)")->required();
  app.footer(
      "Prints one line: north east down total, in nT, in the local geodetic frame.\n"
      "Example: auvmag igrf 43.1 6.0 -50 2024-05-01T10:00:00Z");
  return [args] {
    const double year = decimalYearArgument(args->time);
    const auto f = geomag::Igrf::igrf14().field(
        geomag::GeodeticPoint{args->lat_deg, args->lon_deg, args->height_m}, year);
    std::printf("%.2f %.2f %.2f %.2f\n", f.north_nT, f.east_nT, f.down_nT, f.total_nT);
  };
}

}  // namespace auvmag::cli
