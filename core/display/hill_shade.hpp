#pragma once
// Hill-shading of a gridded field: the brightness a sun low in the sky would give each cell,
// so that short-wavelength anomalies read as relief over the colour map.

#include <vector>

namespace auvmag::display {

struct Sun {
  double azimuth_deg = 315;   ///< from north, clockwise: the cartographers' north-west light
  double elevation_deg = 45;  ///< above the horizon
};

/// One factor per cell of a cols × rows row-major grid (row 0 northmost), 1 on flat ground,
/// above 1 on slopes facing the sun and below on those facing away (clamped to 0.35 … 1.35).
/// The field is scaled so that its 95th-percentile gradient is a 45° slope, whatever its
/// units; NaN cells get 1 and their neighbours use one-sided differences.
std::vector<double> hillShade(const std::vector<double>& values, int cols, int rows, Sun sun = {});

}  // namespace auvmag::display
