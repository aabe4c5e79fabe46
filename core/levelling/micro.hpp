#pragma once
// Micro-levelling of a grid (decorrugation, after Minty 1991, "Simple micro-levelling for
// aeromagnetic data", Exploration Geophysics 22): what tie-line levelling leaves between the
// lines shows as corrugations, short across the lines and long along them. A directional
// filter in the wavenumber domain — high-pass across the lines, low-pass along them — takes
// that part out of the grid, and the grid less it is the micro-levelled map. An anomaly that is
// round (or long across the lines) has little energy there and is kept.
//
// The FFT is continuation's (core/continuation: gaps filled, plane removed, mirrored padding
// with a cosine taper).

#include "common/progress.hpp"
#include "gridding/grid.hpp"
#include "gridding/utm.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag::levelling {

/// project.json "levelling.micro"; off by default.
struct MicroLevelling {
  bool enabled = false;
  /// Corrugation is shorter than this across the lines: about 4 line spacings.
  double cutoff_across_m = 80;
  /// and longer than this along them: shorter features along a line are anomalies.
  double cutoff_along_m = 160;
};

/// The survey lines' direction, degrees clockwise from north in [0, 180): the axial mean of
/// the profiles' end-to-end directions in `zone`, weighted by their length (the lines outweigh
/// the fewer tie lines). Throws Error when the survey has no profile of any length.
double lineAzimuthDeg(const processing::ProcessedSurvey& survey, const gridding::UtmZone& zone);

/// The grid less its part shorter than cutoff_across_m across the lines (azimuth
/// `line_azimuth_deg`) and longer than cutoff_along_m along them (order-4 Butterworth
/// responses). No-data cells stay NaN. Throws Error for cutoffs that are not positive and what
/// continuation::filterGrid throws.
gridding::Grid microLevel(const gridding::Grid& grid, double line_azimuth_deg,
                          const MicroLevelling& settings, const Progress* progress = nullptr);

}  // namespace auvmag::levelling
