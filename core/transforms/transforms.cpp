#include "transforms/transforms.hpp"

#include <cmath>
#include <complex>
#include <cstddef>
#include <cstdio>
#include <vector>

#include "common/error.hpp"
#include "common/time.hpp"
#include "common/units.hpp"
#include "continuation/upward.hpp"
#include "geomag/igrf.hpp"
#include "gridding/utm.hpp"

namespace auvmag::transforms {
namespace {

using continuation::ComplexGain;
using Complex = std::complex<double>;

struct Named {
  Transform transform;
  const char* name;
  const char* units;
};

constexpr Named kTransforms[] = {
    {Transform::Rtp, "rtp", "nT"},     {Transform::Dx, "dx", "nT/m"},
    {Transform::Dy, "dy", "nT/m"},     {Transform::Dz, "dz", "nT/m"},
    {Transform::Dz2, "dz2", "nT/m^2"}, {Transform::Thg, "thg", "nT/m"},
    {Transform::As, "as", "nT/m"},     {Transform::Tilt, "tilt", "deg"},
};

const Named& named(Transform transform) {
  for (const Named& n : kTransforms) {
    if (n.transform == transform) return n;
  }
  throw Error("transforms: unknown transform");
}

// Wavenumbers are in cycles per metre; the derivatives' factor 2π makes them per metre.
const ComplexGain kDx = [](double k_east, double) { return Complex(0.0, 2.0 * kPi * k_east); };
const ComplexGain kDy = [](double, double k_north) { return Complex(0.0, 2.0 * kPi * k_north); };
// std::hypot's care for overflow is slow and needless for wavenumbers and gradients.
double radial(double k_east, double k_north) {
  return std::sqrt(k_east * k_east + k_north * k_north);
}

// z down: a field from sources below grows downwards as exp(+2π|k|·Δz).
const ComplexGain kDz = [](double k_east, double k_north) {
  return Complex(2.0 * kPi * radial(k_east, k_north), 0.0);
};
const ComplexGain kDz2 = [](double k_east, double k_north) {
  const double k = 2.0 * kPi * radial(k_east, k_north);
  return Complex(k * k, 0.0);
};

// Blakely (1995) eq. 12.31: a unit vector's directional derivative, over |k|, in the
// wavenumber domain: Θ = sin I + i cos I (sin D·k̂_east + cos D·k̂_north).
struct Direction {
  double down, east, north;
};

Direction unitVector(const FieldDirection& field) {
  const double inc = degToRad(field.inclination_deg), dec = degToRad(field.declination_deg);
  return {std::sin(inc), std::cos(inc) * std::sin(dec), std::cos(inc) * std::cos(dec)};
}

ComplexGain reductionToPole(const FieldDirection& field, double min_inclination_deg) {
  if (!std::isfinite(field.inclination_deg) || !std::isfinite(field.declination_deg) ||
      std::abs(field.inclination_deg) > 90) {
    throw Error("transforms: the RTP needs a finite inclination within ±90° and a declination");
  }
  if (std::abs(field.inclination_deg) < min_inclination_deg) {
    char text[160];
    std::snprintf(text, sizeof text,
                  "transforms: the reduction to the pole is unstable at an inclination of %.1f° "
                  "(|inclination| < %.1f°); use the analytic signal (as) instead",
                  field.inclination_deg, min_inclination_deg);
    throw Error(text);
  }
  const Direction u = unitVector(field);
  // Magnetisation along the main field: Θ_m = Θ_f, and the anomaly's spectrum holds Θ_f².
  return [u](double k_east, double k_north) {
    const double k = radial(k_east, k_north);
    if (k == 0) return Complex(1.0, 0.0);
    // 1/Θ² written out (std::complex's division checks for infinities, and is slow):
    // Θ² = a² − b² + 2iab, and 1/z = conj(z)/|z|².
    const double a = u.down, b = (u.east * k_east + u.north * k_north) / k;
    const double re = a * a - b * b, im = 2 * a * b, norm = re * re + im * im;
    return Complex(re / norm, -im / norm);
  };
}

std::vector<ComplexGain> gainsOf(Transform transform, const TransformOptions& options) {
  switch (transform) {
    case Transform::Rtp:
      return {reductionToPole(options.field, options.min_rtp_inclination_deg)};
    case Transform::Dx:
      return {kDx};
    case Transform::Dy:
      return {kDy};
    case Transform::Dz:
      return {kDz};
    case Transform::Dz2:
      return {kDz2};
    case Transform::Thg:
      return {kDx, kDy};
    case Transform::As:
    case Transform::Tilt:
      return {kDx, kDy, kDz};
  }
  throw Error("transforms: unknown transform");
}

// Each cell from the filtered grids' values there; NaN stays NaN.
template <typename Combine>
gridding::Grid combine(const std::vector<gridding::Grid>& parts, Combine f) {
  gridding::Grid out = parts.front();
  for (std::size_t i = 0; i < out.values.size(); ++i) {
    if (std::isnan(out.values[i])) continue;
    const double dz = parts.size() > 2 ? parts[2].values[i] : 0.0;
    out.values[i] = f(parts[0].values[i], parts[1].values[i], dz);
  }
  return out;
}

void addConstant(gridding::Grid& grid, double value) {
  for (double& v : grid.values) v += value;
}

}  // namespace

const char* transformName(Transform transform) { return named(transform).name; }

const char* transformUnits(Transform transform) { return named(transform).units; }

Transform parseTransform(const std::string& name) {
  std::string known;
  for (const Named& n : kTransforms) {
    if (name == n.name) return n.transform;
    known += std::string(known.empty() ? "" : ", ") + n.name;
  }
  throw Error("unknown transform \"" + name + "\"; the transforms are " + known);
}

gridding::Grid transformGrid(const gridding::Grid& grid, Transform transform,
                             const TransformOptions& options, const Progress* progress) {
  if (!(options.pad_m >= 0) || !std::isfinite(options.pad_m)) {
    throw Error("transforms: the padding (pad_m) must be 0 or a positive number of metres");
  }
  // The plane is removed so the mirrored padding has no kinks; its exact derivatives are put
  // back: the horizontal ones are its slopes, the vertical ones 0 (a plane continues to itself),
  // and the RTP keeps it as it is (its long wavelengths are beyond what the map resolves).
  const continuation::FilteredGrids f = continuation::filterGrids(
      grid, gainsOf(transform, options), options.pad_m, continuation::Detrend::Plane, progress);
  std::vector<gridding::Grid> parts = f.grids;
  if (transform == Transform::Rtp) {
    continuation::addTrend(parts[0], f.trend);
    return parts[0];
  }
  if (transform == Transform::Dy) {
    addConstant(parts[0], f.trend.north_per_m);
    return parts[0];
  }
  if (transform == Transform::Dz || transform == Transform::Dz2) return parts[0];
  addConstant(parts[0], f.trend.east_per_m);
  if (transform == Transform::Dx) return parts[0];
  addConstant(parts[1], f.trend.north_per_m);
  if (transform == Transform::Thg) {
    return combine(parts, [](double dx, double dy, double) { return radial(dx, dy); });
  }
  if (transform == Transform::As) {
    return combine(parts, [](double dx, double dy, double dz) {
      return std::sqrt(dx * dx + dy * dy + dz * dz);
    });
  }
  return combine(parts, [](double dx, double dy, double dz) {
    return radToDeg(std::atan2(dz, radial(dx, dy)));
  });
}

FieldDirection mainFieldDirection(const gridding::Grid& grid, double unix_s) {
  const gridding::UtmZone zone{grid.utm_zone, grid.northern};
  const double east_m = grid.west_m + 0.5 * grid.cols * grid.cell_m;
  const double north_m = grid.north_m - 0.5 * grid.rows * grid.cell_m;
  geomag::GeodeticPoint centre;
  gridding::fromUtm(zone, east_m, north_m, centre.lat_deg, centre.lon_deg);
  const geomag::Igrf& igrf = geomag::Igrf::igrf14();
  igrf.requireValidTime(unix_s, "the main field's direction for the transforms");
  const geomag::FieldNED b = igrf.field(centre, decimalYear(unix_s));
  FieldDirection d;
  d.inclination_deg = radToDeg(std::atan2(b.down_nT, std::hypot(b.north_nT, b.east_nT)));
  d.declination_deg = radToDeg(std::atan2(b.east_nT, b.north_nT)) -
                      gridding::gridConvergence_deg(zone, east_m, north_m);
  return d;
}

}  // namespace auvmag::transforms
