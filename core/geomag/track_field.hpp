#pragma once
// The IGRF total intensity along a dive track without a full synthesis per sample: the field
// is synthesised at knots along the track and every sample takes the knot's first-order
// Taylor expansion (docs/spec.md §4 "IGRF along the track").
//
// Error bound. A sample is served by a knot within kKnotRadius_m (horizontal and vertical
// distance together), within kKnotSpan_s later and in the same UTC year (the coefficients are
// linear in the decimal year between January 1sts, so no epoch kink is ever crossed). The
// remainder of the expansion is then at most ½·H·R² + ½·F_yy·T², with H the largest second
// directional derivative of F in space near the Earth's surface (≈ 3·10⁻⁸ nT/m² for the IGRF's
// near-dipole field: 12·F/r² for F = 65 000 nT; stated as kSecondDerivativeBound_nT_per_m2
// = 10⁻⁷ and checked over the globe by tests/core/geomag/test_track_field.cpp) and F_yy ≤
// |dB/dy|²/F ≈ 0.2 nT/yr² (secular variation ≤ 100 nT/yr). With R = 250 m and T = 1 day that
// is 0.0031 + 0.000001 nT: kTrackFieldBound_nT = 0.005 nT. Above kExactAboveLat_deg, where a
// few hundred metres span many degrees of longitude, every sample is synthesised.

#include <vector>

#include "geomag/igrf.hpp"

namespace auvmag::geomag {

/// Largest distance (m) of a sample from the knot whose expansion it takes.
inline constexpr double kKnotRadius_m = 250.0;
/// Longest time (s) between a knot and a sample it serves.
inline constexpr double kKnotSpan_s = 86400.0;
/// Stated bound of the second directional derivative of F in space (nT/m²), |lat| ≤ 80°,
/// heights −12 km to +10 km.
inline constexpr double kSecondDerivativeBound_nT_per_m2 = 1e-7;
/// Largest difference between totalFieldAlongTrack and a synthesis at every sample (nT).
inline constexpr double kTrackFieldBound_nT = 0.005;
/// Samples beyond this |latitude| are synthesised one by one.
inline constexpr double kExactAboveLat_deg = 80.0;

/// How many syntheses totalFieldAlongTrack made (for the benchmark and the tests).
struct TrackFieldStats {
  std::size_t knots = 0;
  std::size_t exact_samples = 0;
};

/// F (nT) at each sample: time_s (Unix seconds, increasing), geodetic lat_deg and lon_deg,
/// depth_m positive down (height = −depth); all four the same length. NaN where the latitude,
/// longitude or depth is not finite or |lat| > 90. Throws Error for a time outside the model.
std::vector<double> totalFieldAlongTrack(const Igrf& igrf, const std::vector<double>& time_s,
                                         const std::vector<double>& lat_deg,
                                         const std::vector<double>& lon_deg,
                                         const std::vector<double>& depth_m,
                                         TrackFieldStats* stats = nullptr);

}  // namespace auvmag::geomag
