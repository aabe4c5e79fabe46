#pragma once
// Latitude/longitude to east/north metres about a centre point, for everything measured in
// metres within one survey or manoeuvre: profile straightness and length, FoM footprints,
// crossing geometry, the map views. A transverse Mercator projection of the WGS84 ellipsoid
// (GeographicLib) with unit scale on the centre's meridian: distances are true to 1 + x²/2R²,
// under 1e-6 within 9 km of that meridian, and straight tracks stay straight. The gridded
// products use the survey's UTM zone instead (gridding/utm.hpp).

#include <vector>

#include "common/progress.hpp"

namespace auvmag::geodesy {

class LocalProjection {
 public:
  struct EastNorth {
    double east_m = 0;
    double north_m = 0;
  };

  struct LatLon {
    double lat_deg = 0;
    double lon_deg = 0;
  };

  /// About (0°, 0°).
  LocalProjection() = default;
  /// About (lat0_deg, lon0_deg), which maps to (0, 0).
  LocalProjection(double lat0_deg, double lon0_deg);

  double lat0_deg() const { return lat0_deg_; }
  double lon0_deg() const { return lon0_deg_; }

  /// One point, exactly; across the antimeridian the short way round.
  EastNorth toLocal(double lat_deg, double lon_deg) const;
  /// The inverse of toLocal (longitude in [-180°, 180°]).
  LatLon toGeographic(double east_m, double north_m) const;

  /// Every sample of a track (NaN positions give NaN), within 1 µm of toLocal at a fraction of
  /// its cost: a sample is carried from the last exactly projected one, a few metres away at
  /// most, by the projection's Jacobian there. Progress is reported as "projecting". With
  /// `keep`, the samples it does not keep are NaN as if their position were unknown (the
  /// caller needs no masked copy of the track).
  void toLocal(const std::vector<double>& lat_deg, const std::vector<double>& lon_deg,
               std::vector<double>& east_m, std::vector<double>& north_m,
               const Progress* progress = nullptr, const std::vector<bool>* keep = nullptr) const;

 private:
  double lat0_deg_ = 0;
  double lon0_deg_ = 0;
  double north0_m_ = 0;  ///< the centre's northing from the equator on its meridian
};

}  // namespace auvmag::geodesy
