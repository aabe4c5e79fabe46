#include "levelling/micro.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/units.hpp"
#include "continuation/upward.hpp"

namespace auvmag::levelling {
namespace {

// Order-4 Butterworth responses in |k|·λ (k in cycles per metre, λ the cutoff wavelength).
double lowPass(double k_lambda) { return 1.0 / std::sqrt(1.0 + std::pow(k_lambda, 8)); }
double highPass(double k_lambda) { return std::pow(k_lambda, 4) * lowPass(k_lambda); }

}  // namespace

double lineAzimuthDeg(const processing::ProcessedSurvey& s, const gridding::UtmZone& zone) {
  struct End {
    bool seen = false;
    double e0 = 0, n0 = 0, e1 = 0, n1 = 0;
  };
  std::vector<End> ends(s.line_names.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.line[i] < 0 || !std::isfinite(s.lat_deg[i]) || !std::isfinite(s.lon_deg[i])) continue;
    End& end = ends[std::size_t(s.line[i])];
    double e = 0, n = 0;
    gridding::toUtm(zone, s.lat_deg[i], s.lon_deg[i], e, n);
    if (!end.seen) end.e0 = e, end.n0 = n, end.seen = true;
    end.e1 = e, end.n1 = n;
  }
  // Doubled angles, so that a line flown east and one flown west add up.
  double c = 0, sn = 0;
  for (const End& end : ends) {
    const double de = end.e1 - end.e0, dn = end.n1 - end.n0;
    const double length = std::hypot(de, dn);
    if (!end.seen || length == 0) continue;
    const double az = std::atan2(de, dn);
    c += length * std::cos(2 * az);
    sn += length * std::sin(2 * az);
  }
  if (c == 0 && sn == 0)
    throw Error("micro-levelling needs the direction of the survey lines: no profile has length");
  double deg = 0.5 * std::atan2(sn, c) * 180.0 / kPi;
  if (deg < 0) deg += 180;
  return deg;
}

gridding::Grid microLevel(const gridding::Grid& grid, double line_azimuth_deg,
                          const MicroLevelling& settings, const Progress* progress) {
  if (!(settings.cutoff_across_m > 0) || !(settings.cutoff_along_m > 0))
    throw Error("micro-levelling: cutoff_across_m and cutoff_along_m must be positive (metres)");
  const double az = line_azimuth_deg * kPi / 180.0;
  const double along_e = std::sin(az), along_n = std::cos(az);
  const double across = settings.cutoff_across_m, along = settings.cutoff_along_m;
  const auto corrugation = [=](double k_east, double k_north) {
    const double k_along = std::abs(k_east * along_e + k_north * along_n);
    const double k_across = std::abs(k_east * along_n - k_north * along_e);
    return highPass(k_across * across) * lowPass(k_along * along);
  };
  // The plane is removed and not put back: it has no corrugation.
  const gridding::Grid noise = continuation::filterGrid(
      grid, corrugation, std::max(across, along), continuation::Detrend::Plane, false, progress);
  gridding::Grid out = grid;
  for (std::size_t i = 0; i < out.values.size(); ++i) out.values[i] -= noise.values[i];
  return out;
}

}  // namespace auvmag::levelling
