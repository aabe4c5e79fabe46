#pragma once
// Latitude/longitude to local east/north metres around a centre point: an equirectangular
// projection with the WGS84 radii of curvature at the centre. Good to well under 0.1 % over a
// few kilometres, which is what a single dive covers; the map products use UTM instead.

namespace auvmag::geodesy {

struct LocalProjection {
  double lat0_deg = 0;
  double lon0_deg = 0;

  struct EastNorth {
    double east_m = 0;
    double north_m = 0;
  };

  struct LatLon {
    double lat_deg = 0;
    double lon_deg = 0;
  };

  EastNorth toLocal(double lat_deg, double lon_deg) const;
  /// The inverse of toLocal (longitude in [-180, 180)).
  LatLon toGeographic(double east_m, double north_m) const;
};

}  // namespace auvmag::geodesy
