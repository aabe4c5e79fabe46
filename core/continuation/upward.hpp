#pragma once
// Upward continuation of a total-field anomaly (Blakely 1995, "Potential Theory in Gravity and
// Magnetic Applications", §12.1): a field harmonic above its sources, known on a level surface,
// is known on any higher level surface; in the wavenumber domain the step up by h multiplies each
// Fourier component by exp(−|k| h). This is how an AUV map is compared with a surface survey.
//
// Downward continuation (h < 0) multiplies by exp(+|k| h), amplifying noise without bound, so it
// is refused with an Error rather than offered with an arbitrary low-pass.

#include <complex>
#include <functional>
#include <vector>

#include "common/progress.hpp"
#include "gridding/grid.hpp"

namespace auvmag::continuation {

/// What is taken out before the FFT and put back after it. A constant and a plane are harmonic
/// and continue to themselves; removing them leaves a residual that tapers to zero in the
/// padding without a step.
enum class Detrend { Mean, Plane };

struct ContinuationOptions {
  Detrend detrend = Detrend::Plane;
  /// Padding on each side of the data, at least this many continuation heights (and at least
  /// half the data's extent), so that the kernel's spread (its half-width is about h) never
  /// wraps round the periodic FFT domain into the data.
  double pad_heights = 8.0;
};

/// The grid continued `height_m` (≥ 0, metres) up, away from the sources. No-data cells (NaN)
/// are filled from their neighbours for the FFT and are NaN again in the result. Height 0
/// returns the grid unchanged. Throws Error for a negative or non-finite height, an empty or
/// inconsistent grid, infinite values or a grid without data; Cancelled through `progress`.
gridding::Grid continueUpward(const gridding::Grid& grid, double height_m,
                              const ContinuationOptions& options = {},
                              const Progress* progress = nullptr);

/// A gain per wavenumber: k_east, k_north in cycles per metre (either sign).
using SpectralGain = std::function<double(double k_east, double k_north)>;

/// The wavenumber-domain filter of continueUpward for any gain (micro-levelling uses it): the
/// gaps filled, the trend removed, mirrored padding of at least `pad_m` on each side (and half
/// the data's extent) with a cosine taper, the spectrum multiplied by `gain`, and the data
/// window taken back, with the trend added again when `add_trend` (a gain of 1 at k = 0).
/// No-data cells stay NaN. Throws Error as continueUpward does for a grid it cannot take.
gridding::Grid filterGrid(const gridding::Grid& grid, const SpectralGain& gain, double pad_m,
                          Detrend detrend, bool add_trend, const Progress* progress = nullptr);

/// A complex gain per wavenumber, for the odd operators (a derivative along x is i·2π·k_east).
/// It should be Hermitian, gain(−k) = conj(gain(k)), so the filtered grid is real. Its odd
/// part along each axis is tapered to 0 over the top 15 % of that axis's band (cosine), so it
/// does not jump where +k and −k meet at the Nyquist wavenumber (which would ring along the
/// rows and columns through sharp anomalies) and the Nyquist bin is Hermitian.
using ComplexGain = std::function<std::complex<double>(double k_east, double k_north)>;

/// The plane a + b·east + c·north fitted (or the mean, b = c = 0) before the FFT.
struct Trend {
  double centre = 0;       ///< value at the grid's centre
  double east_per_m = 0;   ///< ∂/∂east (value per metre)
  double north_per_m = 0;  ///< ∂/∂north (value per metre)
};

/// filterGrid's residuals under several gains at once: the gaps filled, the trend removed and
/// the data padded and transformed forward once, then one inverse FFT per gain (the
/// transforms' THG and analytic signal need ∂x, ∂y and ∂z of one grid).
struct FilteredGrids {
  std::vector<gridding::Grid> grids;  ///< one per gain, the trend not added; NaN where the input is
  Trend trend;
};
FilteredGrids filterGrids(const gridding::Grid& grid, const std::vector<ComplexGain>& gains,
                          double pad_m, Detrend detrend, const Progress* progress = nullptr);

/// Adds the trend back to every cell (NaN cells stay NaN).
void addTrend(gridding::Grid& grid, const Trend& trend);

/// A profile continued `height_m` up under the 2D assumption (the field does not vary across
/// the track, so exp(−|k| h) applies to the along-track wavenumber alone). `distance_m` is the
/// along-track distance, strictly increasing; samples may be irregular (they are resampled to
/// the median spacing and the result interpolated back to them). NaN values are ignored and
/// stay NaN. Throws Error for mismatched lengths, non-increasing distances, fewer than two
/// values or a negative or non-finite height.
std::vector<double> continueProfileUpward(const std::vector<double>& distance_m,
                                          const std::vector<double>& value, double height_m,
                                          const ContinuationOptions& options = {});

}  // namespace auvmag::continuation
