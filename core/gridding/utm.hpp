#pragma once
// The survey's UTM zone (docs/spec.md §6: grids are in the UTM zone of the survey's centre) and the
// projection of every sample into that one zone, even samples across a zone boundary, so a
// survey is never split between two coordinate systems.

#include <vector>

namespace auvmag::gridding {

struct UtmZone {
  int zone = 0;          ///< 1–60
  bool northern = true;  ///< hemisphere of the false northing (0 m north, 10 000 km south)
  /// WGS 84 / UTM zone N (326zz) or S (327zz).
  int epsg() const { return (northern ? 32600 : 32700) + zone; }
};

/// The standard UTM zone at a place (GeographicLib::UTMUPS::StandardZone, with the Norway and
/// Svalbard exceptions). Throws Error for latitudes beyond ±84° (UPS, not UTM) or out of range.
UtmZone utmZoneAt(double lat_deg, double lon_deg);

/// The zone of the centre of the samples' bounding box (NaN positions ignored); longitudes are
/// taken around the first finite sample so a survey across the antimeridian has a proper centre.
/// Throws Error when no sample has a position.
UtmZone surveyZone(const std::vector<double>& lat_deg, const std::vector<double>& lon_deg);

/// Easting and northing (m) of one point in the given zone (forced, whatever the point's own zone).
void toUtm(const UtmZone& zone, double lat_deg, double lon_deg, double& east_m, double& north_m);
/// Latitude and longitude (deg, WGS84) of a point of the zone.
void fromUtm(const UtmZone& zone, double east_m, double north_m, double& lat_deg, double& lon_deg);
/// The meridian convergence at a point of the zone: the bearing of grid north clockwise from
/// true north (degrees), so a bearing from true north minus it is a bearing from grid north.
double gridConvergence_deg(const UtmZone& zone, double east_m, double north_m);

/// All samples in the zone; NaN positions give NaN coordinates.
void toUtm(const UtmZone& zone, const std::vector<double>& lat_deg,
           const std::vector<double>& lon_deg, std::vector<double>& east_m,
           std::vector<double>& north_m);

}  // namespace auvmag::gridding
