#pragma once
// Min/max decimation for time-series plots (the PlotJuggler approach): a pixel column shows the
// extreme values of the samples it covers, so a dive of ~10^6 samples draws ~one vertical line per
// column instead of every point, and no spike is lost.

#include <cstddef>
#include <limits>
#include <vector>

namespace auvmag::display {

/// Extremes of the finite samples of a range; min and max are NaN when count is 0.
struct MinMax {
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  std::size_t count = 0;
};

/// Exact range min/max/count over one series, built once in O(n). Memory: a pyramid of block
/// extremes over blocks of kBlock samples (≈ n/4 doubles) plus one cumulative finite count per
/// block. Non-finite values (NaN = no value) are skipped. The decimator keeps a pointer to
/// `values`: the vector must outlive it and must not change (rebuild after a change).
class MinMaxDecimator {
 public:
  static constexpr std::size_t kBlock = 16;
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  MinMaxDecimator() = default;
  explicit MinMaxDecimator(const std::vector<double>& values);

  std::size_t size() const { return values_ ? values_->size() : 0; }
  const std::vector<double>& values() const;

  /// Extremes over samples [begin, end) (clamped to the series); O(kBlock + log n).
  MinMax range(std::size_t begin, std::size_t end) const;
  /// Number of finite samples in [begin, end); O(kBlock).
  std::size_t finiteCount(std::size_t begin, std::size_t end) const;
  /// Index of the first / last finite sample in [begin, end), npos if none; O(kBlock + log n).
  std::size_t firstFinite(std::size_t begin, std::size_t end) const;
  std::size_t lastFinite(std::size_t begin, std::size_t end) const;

 private:
  MinMax scan(std::size_t begin, std::size_t end) const;

  const std::vector<double>* values_ = nullptr;
  struct Bounds {
    double min, max;  // +inf, -inf when nothing in the span is finite
  };
  // levels_[0][b] bounds block b; level k+1 merges pairs of level k. Min and max side by side:
  // one cache line per lookup on a view of ~10^6 samples.
  std::vector<std::vector<Bounds>> levels_;
  // finite_before_[b]: finite samples in blocks [0, b); one entry more than there are blocks.
  std::vector<std::size_t> finite_before_;
};

/// Maps pixel columns to time: column c covers [t0_s + c·seconds_per_column,
/// t0_s + (c+1)·seconds_per_column).
struct PixelColumns {
  double t0_s = 0;
  double seconds_per_column = 1;
  int columns = 0;
};

/// What one pixel column of a series shows.
struct ColumnExtent {
  double min = std::numeric_limits<double>::quiet_NaN();  ///< NaN: nothing to draw (a gap)
  double max = std::numeric_limits<double>::quiet_NaN();
  double first = std::numeric_limits<double>::quiet_NaN();  ///< first / last finite value
  double last = std::numeric_limits<double>::quiet_NaN();
  std::size_t count = 0;        ///< finite samples in the column
  std::size_t first_index = 0;  ///< indices of `first` and `last` (valid when count > 0)
  std::size_t last_index = 0;
  /// The line from the previous drawn column's last sample to this column's first sample may be
  /// drawn: they are consecutive samples (no NaN between) no more than gap_s apart.
  bool joins_previous = false;
};

/// Sample index where each column starts, plus one past the last column (columns + 1 entries):
/// the first sample with time ≥ the column's start. Series sharing a time vector share these.
std::vector<std::size_t> columnBoundaries(const std::vector<double>& time_s,
                                          const PixelColumns& columns);

/// Per-column extremes of a series (time_s sorted, strictly increasing, same length as the
/// decimator's values). Two finite samples are joined only if no sample between them is NaN and
/// they are at most gap_s apart; the first drawn column joins nothing.
std::vector<ColumnExtent> columnExtents(const std::vector<double>& time_s,
                                        const MinMaxDecimator& decimator,
                                        const PixelColumns& columns, double gap_s);
/// The same with boundaries from columnBoundaries(time_s, columns).
std::vector<ColumnExtent> columnExtents(const std::vector<double>& time_s,
                                        const MinMaxDecimator& decimator,
                                        const std::vector<std::size_t>& boundaries, double gap_s);

/// True if samples i < j (both finite) may be joined by a line: j == i + 1 and
/// time_s[j] − time_s[i] ≤ gap_s.
bool samplesJoin(const std::vector<double>& time_s, std::size_t i, std::size_t j, double gap_s);

/// Median spacing of a sorted time vector (NaN for fewer than two samples).
double medianInterval(const std::vector<double>& time_s);

}  // namespace auvmag::display
