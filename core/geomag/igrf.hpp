#pragma once
// IGRF-14 main field synthesis (Alken et al. 2021 for IGRF-13; IAGA V-MOD 2024 for IGRF-14).
// Coefficients are the official igrf14coeffs.txt table (resources/, compiled into the binary);
// Schmidt semi-normalised, reference radius 6371.2 km, degree 10 up to 1995.0 and 13 from
// 2000.0, linear in time between 5-year epochs, secular variation after 2025.0, valid
// 1900.0–2030.0.
//
// The time evaluation follows igrf14syn: between 1995.0 and 2000.0 the degree 11–13
// coefficients are interpolated from 0 (NOAA's online calculator stops at degree 10 there and
// differs by up to ~20 nT). Geodetic positions are on WGS84 (a = 6378.137 km,
// f = 1/298.257223563); the conversion to geocentric spherical coordinates and the rotation of
// the components back to the geodetic frame are those of igrf14syn (itype 1).

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "geomag/coefficients.hpp"

namespace auvmag::geomag {

/// Field vector in a local north/east/down frame (nT). For Igrf::field() the frame is the
/// geodetic one (horizontal = tangent to the WGS84 ellipsoid); for Igrf::fieldGeocentric() it
/// is the geocentric one (horizontal = tangent to the sphere through the point).
struct FieldNED {
  double north_nT = 0;  ///< X, northerly component
  double east_nT = 0;   ///< Y, easterly component
  double down_nT = 0;   ///< Z, vertical component, positive down
  double total_nT = 0;  ///< F = sqrt(X² + Y² + Z²)
};

/// Position on or above the WGS84 ellipsoid.
struct GeodeticPoint {
  double lat_deg = 0;   ///< geodetic latitude (degrees), [-90, 90]
  double lon_deg = 0;   ///< east longitude (degrees), any value (−180..180 or 0..360)
  double height_m = 0;  ///< above the ellipsoid (metres); a dive sample's height is −depth
};

/// Schmidt semi-normalised coefficients of one instant, indexed by coefficientIndex(n, m).
struct Coefficients {
  int degree = 0;                                ///< highest n with a non-zero term
  std::array<double, kCoefficientCount> g_nT{};  ///< g(n, m) (nT)
  std::array<double, kCoefficientCount> h_nT{};  ///< h(n, m) (nT); h(n, 0) = 0
};

class Igrf {
 public:
  /// Reference radius of the IGRF expansion (km).
  static constexpr double kReferenceRadius_km = 6371.2;

  /// The IGRF-14 table compiled into auvmag (parsed once, thread-safe).
  static const Igrf& igrf14();
  /// Parses a table in the igrfNNcoeffs.txt layout. Throws InputError naming line and column;
  /// Error when the file cannot be read.
  static Igrf fromFile(const std::string& path);
  /// As fromFile(); `name` is the file name used in error messages.
  static Igrf fromText(const std::string& text, const std::string& name);

  double firstYear() const;  ///< first epoch (decimal year): 1900.0
  double lastYear() const;   ///< end of validity (decimal year): 2030.0 (last epoch + 5 yr SV)

  /// Throws Error, its message starting with `what` (e.g. "the log's sample 12"), when the
  /// time is outside [firstYear, lastYear]: for callers that know the exact time and where it
  /// came from, which the decimal year of field() has lost.
  void requireValidTime(double unix_s, const std::string& what) const;

  /// Coefficients at a decimal year: linear between epochs, last epoch + SV·(t − epoch) after
  /// it. Throws Error outside [firstYear, lastYear].
  Coefficients coefficients(double decimal_year) const;

  /// Field at a geodetic point and decimal year (geodetic NED frame). Throws Error outside
  /// [firstYear, lastYear] or for a latitude outside [-90, 90] or a non-finite input.
  FieldNED field(const GeodeticPoint& p, double decimal_year) const;
  /// Field at geocentric spherical coordinates: radius (km) from the Earth's centre,
  /// geocentric latitude (degrees), east longitude (degrees). Components are geocentric:
  /// X = −B_θ, Y = B_φ, Z = −B_r (igrf14syn itype 2).
  FieldNED fieldGeocentric(double radius_km, double geocentric_lat_deg, double lon_deg,
                           double decimal_year) const;
  /// Many samples at once (geodetic NED frame). decimal_years holds one value (for all
  /// points) or one per point; otherwise Error. Coefficients are formed once for each run of
  /// equal years, and from the precomputed value-plus-rate of the epoch interval otherwise, so
  /// a survey with a time per sample costs little more than one with a single time.
  std::vector<FieldNED> field(const std::vector<GeodeticPoint>& points,
                              const std::vector<double>& decimal_years) const;
  /// Total intensity F (nT) at every point: the reference of the scalar calibration and of
  /// the anomaly (docs/spec.md §3, §4). Same arguments and errors as the vector field().
  std::vector<double> totalField(const std::vector<GeodeticPoint>& points,
                                 const std::vector<double>& decimal_years) const;

 private:
  Igrf() = default;
  struct Table;
  std::shared_ptr<const Table> table_;
};

}  // namespace auvmag::geomag
