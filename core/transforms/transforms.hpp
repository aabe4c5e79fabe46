#pragma once
// Transforms of a total-field anomaly grid that make magnetic sources stand out (Blakely 1995,
// "Potential Theory in Gravity and Magnetic Applications", §12; Nabighian 1972 for the analytic
// signal; Miller & Singh 1994 for the tilt angle). Each is a wavenumber-domain filter through
// continuation::filterGrid's gap filling, mirrored padding and taper, so a transform and the
// upward continuation of one grid treat its edges and holes alike. `auvmag transform`, the
// `transforms` project key, the target picking (core/targets) and the workstation call these.
//
// Axes: x east, y north, z down (depth positive, as the log); a derivative ∂/∂z is positive
// where the field grows downwards, towards the sources.

#include <string>

#include "common/progress.hpp"
#include "gridding/grid.hpp"

namespace auvmag::transforms {

enum class Transform {
  Rtp,   ///< reduction to the pole (nT): the anomaly a vertical main field and moment would give
  Dx,    ///< ∂T/∂x, east (nT/m)
  Dy,    ///< ∂T/∂y, north (nT/m)
  Dz,    ///< first vertical derivative ∂T/∂z (nT/m)
  Dz2,   ///< second vertical derivative ∂²T/∂z² (nT/m²)
  Thg,   ///< total horizontal gradient √(Tx² + Ty²) (nT/m)
  As,    ///< analytic signal amplitude √(Tx² + Ty² + Tz²) (nT/m)
  Tilt,  ///< tilt angle atan(Tz / THG) (degrees, −90 to 90)
};

/// "rtp", "dx", "dy", "dz", "dz2", "thg", "as", "tilt": the names of the CLI's --op, the
/// project's `transforms.ops` and the products' file names.
const char* transformName(Transform transform);
/// Throws Error naming the transforms there are.
Transform parseTransform(const std::string& name);
/// The transformed grid's unit: "nT", "nT/m", "nT/m^2" or "deg".
const char* transformUnits(Transform transform);

/// The main field's direction, which the RTP needs (the others ignore it).
struct FieldDirection {
  double inclination_deg = 90;  ///< positive down
  double declination_deg = 0;   ///< clockwise from grid north
};

struct TransformOptions {
  FieldDirection field;
  /// Padding on each side of the data (m); 0 = half the data's extent, the continuation's rule.
  double pad_m = 0;
  /// The RTP's gain 1/Θ² grows without bound along the declination where |inclination| is
  /// small; below this inclination (degrees) the RTP is refused with an Error rather than
  /// returned as noise.
  double min_rtp_inclination_deg = 15;
};

/// The transformed grid (same cells; NaN where the input is NaN). Throws Error as
/// continuation::filterGrid does for a grid it cannot take, and for an RTP below
/// min_rtp_inclination_deg; Cancelled through `progress`.
gridding::Grid transformGrid(const gridding::Grid& grid, Transform transform,
                             const TransformOptions& options = {},
                             const Progress* progress = nullptr);

/// The IGRF main field's direction at the grid's centre at the sea surface at `unix_s`.
FieldDirection mainFieldDirection(const gridding::Grid& grid, double unix_s);

}  // namespace auvmag::transforms
