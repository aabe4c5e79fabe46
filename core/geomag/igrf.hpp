#pragma once
// IGRF-14 main field synthesis (Alken et al. 2021 for IGRF-13; IAGA V-MOD 2024 for IGRF-14).
// Coefficients are the official igrf14coeffs.txt table (resources/, compiled into the binary);
// Schmidt semi-normalised, reference radius 6371.2 km, degree 10 up to 1995.0 and 13 from
// 2000.0, linear in time between 5-year epochs, secular variation after 2025.0, valid
// 1900.0–2030.0.

#include <array>
#include <string>
#include <vector>

namespace auvmag::geomag {

/// Field vector in the local geodetic frame.
struct FieldNED {
  double north_nT = 0;
  double east_nT = 0;
  double down_nT = 0;
  double total_nT = 0;
};

/// Position on or above the WGS84 ellipsoid.
struct GeodeticPoint {
  double lat_deg = 0;   ///< geodetic latitude, [-90, 90]
  double lon_deg = 0;   ///< east longitude
  double height_m = 0;  ///< above the ellipsoid (a dive sample's height is −depth)
};

class Igrf {
 public:
  /// The IGRF-14 table compiled into auvmag.
  static const Igrf& igrf14();
  /// Parses a table in the igrfNNcoeffs.txt layout. Throws InputError naming line and column.
  static Igrf fromFile(const std::string& path);
  static Igrf fromText(const std::string& text, const std::string& name);

  double firstYear() const;  ///< 1900.0
  double lastYear() const;   ///< 2030.0 (last epoch + 5 years of SV)

  /// Field at a geodetic point and decimal year. Throws Error outside [firstYear, lastYear].
  FieldNED field(const GeodeticPoint& p, double decimal_year) const;
  /// Field at geocentric spherical coordinates: X = −B_θ, Y = B_φ, Z = −B_r (igrf14syn itype 2).
  FieldNED fieldGeocentric(double radius_km, double geocentric_lat_deg, double lon_deg,
                           double decimal_year) const;
  /// Many samples at once; the epoch's coefficients are formed once per distinct year value run.
  /// decimal_years may hold one value (for all points) or one per point.
  std::vector<FieldNED> field(const std::vector<GeodeticPoint>& points,
                              const std::vector<double>& decimal_years) const;

 private:
  Igrf() = default;
  struct Table;
  std::shared_ptr<const Table> table_;
};

}  // namespace auvmag::geomag
