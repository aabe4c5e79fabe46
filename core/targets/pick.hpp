#pragma once
// The picking of target detection (docs/spec.md §17.4): local maxima of the analytic-signal
// grid above a threshold with a minimum separation, and for each pick the along-track samples
// around it, found through a bucket grid over the samples (a day-long dive has ~10⁶ of them).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "gridding/grid.hpp"

namespace auvmag::targets {

/// One local maximum of the analytic signal.
struct Pick {
  int col = 0, row = 0;
  double east_m = 0, north_m = 0;  ///< the cell's centre
  double as_nT_per_m = 0;
};

struct PickResult {
  std::vector<Pick> picks;  ///< by decreasing analytic signal
  double noise_nT_per_m = 0;
  double threshold_nT_per_m = 0;
};

/// The grid through the 3 × 3 Hanning window (weights 1-2-1 × 1-2-1, over the finite cells;
/// NaN cells stay NaN). Its gain cos²(π k / 2 k_N) is 0 at the Nyquist wavenumber, where the
/// FFT derivatives of a sharp anomaly ring along the grid's rows and columns (a cross of
/// false maxima through a strong target); the picks' positions are not shifted.
gridding::Grid hanningSmoothed(const gridding::Grid& grid);

/// 1.4826 × the MAD of the grid's finite cells (nT/m for an analytic signal); NaN without any.
double robustNoise(const gridding::Grid& grid);

/// The cells greater than their eight neighbours and above the threshold (threshold_nT_per_m,
/// or noise_factor × robustNoise when it is 0); of two picks closer than min_separation_m the
/// higher wins.
PickResult pickMaxima(const gridding::Grid& analytic_signal, double threshold_nT_per_m,
                      double noise_factor, double min_separation_m);

/// The usable samples (positions east/north in m) in square buckets, for the samples within a
/// radius of a point in time proportional to the samples there rather than the survey's.
class SampleIndex {
 public:
  /// usable[i] false (or a NaN position) leaves sample i out. The positions must outlive it.
  SampleIndex(const std::vector<double>& east_m, const std::vector<double>& north_m,
              const std::vector<std::uint8_t>& usable, double bucket_m);

  /// Indices of the usable samples within radius_m of (east_m, north_m), ascending.
  std::vector<std::size_t> within(double east_m, double north_m, double radius_m) const;

 private:
  const std::vector<double>& east_m_;
  const std::vector<double>& north_m_;
  double bucket_m_ = 1, west_m_ = 0, south_m_ = 0;
  long cols_ = 0, rows_ = 0;
  /// Samples by bucket: bucket b holds order_[start_[b] .. start_[b + 1]).
  std::vector<std::size_t> start_, order_;
};

}  // namespace auvmag::targets
