#include "display/hill_shade.hpp"

#include <algorithm>
#include <cmath>

namespace auvmag::display {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Central difference along one axis, one-sided next to an edge or a NaN; 0 without either.
double slope(const std::vector<double>& v, std::size_t here, std::size_t before, std::size_t after,
             bool has_before, bool has_after) {
  const double c = v[here];
  const bool b = has_before && std::isfinite(v[before]);
  const bool a = has_after && std::isfinite(v[after]);
  if (a && b) return 0.5 * (v[after] - v[before]);
  if (a) return v[after] - c;
  if (b) return c - v[before];
  return 0;
}

}  // namespace

std::vector<double> hillShade(const std::vector<double>& values, int cols, int rows, Sun sun) {
  const std::size_t n = static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  std::vector<double> shade(n, 1.0);
  if (cols <= 0 || rows <= 0 || values.size() != n) return shade;
  // Gradients in value per cell, east and north (row 0 is the northmost).
  std::vector<double> gx(n, 0.0), gy(n, 0.0), magnitude;
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * cols + c;
      if (!std::isfinite(values[i])) continue;
      gx[i] = slope(values, i, i - 1, i + 1, c > 0, c + 1 < cols);
      gy[i] = -slope(values, i, i - cols, i + cols, r > 0, r + 1 < rows);
      magnitude.push_back(std::hypot(gx[i], gy[i]));
    }
  if (magnitude.empty()) return shade;
  const auto p95 = magnitude.begin() + static_cast<std::ptrdiff_t>(0.95 * (magnitude.size() - 1));
  std::nth_element(magnitude.begin(), p95, magnitude.end());
  const double scale = *p95 > 0 ? 1.0 / *p95 : 0.0;
  const double az = sun.azimuth_deg * kPi / 180, el = sun.elevation_deg * kPi / 180;
  // The unit vector towards the sun (east, north, up) against each cell's surface normal.
  const double sx = std::sin(az) * std::cos(el), sy = std::cos(az) * std::cos(el);
  const double sz = std::sin(el);
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(values[i])) continue;
    const double nx = -gx[i] * scale, ny = -gy[i] * scale;
    const double lit = (nx * sx + ny * sy + sz) / std::sqrt(nx * nx + ny * ny + 1);
    shade[i] = std::clamp(lit / sz, 0.35, 1.35);
  }
  return shade;
}

}  // namespace auvmag::display
