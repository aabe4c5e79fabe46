#include "calibration/fom_kind.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

#include "common/units.hpp"

namespace auvmag::calibration {
namespace {

// Signed sweeps of the turns: a zig-zag over the heading that ends a turn when the heading
// comes back more than kReversal_deg from the turn's extreme.
std::vector<double> turns(const std::vector<double>& u) {
  std::vector<double> out;
  double pivot = std::nan(""), extreme = 0, lo = 0, hi = 0;
  int sense = 0;
  for (const double x : u) {
    if (!std::isfinite(x)) continue;
    if (std::isnan(pivot)) {
      pivot = lo = hi = x;
      continue;
    }
    if (sense == 0) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
      if (hi - pivot > kReversal_deg) sense = +1, extreme = hi;
      if (pivot - lo > kReversal_deg) sense = -1, extreme = lo;
    } else if (sense * (x - extreme) > 0) {
      extreme = x;
    } else if (sense * (extreme - x) > kReversal_deg) {
      out.push_back(extreme - pivot);
      pivot = extreme;
      extreme = x;
      sense = -sense;
    }
  }
  if (sense != 0) out.push_back(extreme - pivot);
  return out;
}

}  // namespace

const char* fomKindName(FomKind kind) {
  switch (kind) {
    case FomKind::FigureEight:
      return "figure8";
    case FomKind::Spins:
      return "spins";
    case FomKind::Squares:
      return "squares";
    case FomKind::Other:
      return "other";
  }
  return "";
}

FomKind classifyFom(const std::vector<double>& unwrapped_heading_deg, double sphere_coverage) {
  if (sphere_coverage >= kTumbleCoverage) return FomKind::Other;
  std::complex<double> moment = 0;
  std::size_t n = 0;
  for (const double x : unwrapped_heading_deg) {
    if (!std::isfinite(x)) continue;
    moment += std::polar(1.0, 4.0 * degToRad(x));
    ++n;
  }
  double longest = 0, travel = 0;
  int full = 0;
  for (const double sweep : turns(unwrapped_heading_deg)) {
    longest = std::max(longest, std::abs(sweep));
    travel += std::abs(sweep);
    full += std::abs(sweep) >= kFullTurn_deg;
  }
  if (full > 0 && longest >= kSquaresOneSense * travel &&
      std::abs(moment) / double(n) >= kSquaresMoment) {
    return FomKind::Squares;
  }
  if (longest >= kSpinsTurn_deg) return FomKind::Spins;
  // Consecutive turns alternate in sense, so two full ones include a reversal between them.
  if (full >= 2) return FomKind::FigureEight;
  return FomKind::Other;
}

}  // namespace auvmag::calibration
