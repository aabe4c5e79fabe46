#include "display/min_max_decimator.hpp"

#include <algorithm>
#include <cmath>

#include "common/statistics.hpp"

namespace auvmag::display {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Extremes {
  double min = kInf;
  double max = -kInf;
  std::size_t count = 0;
};

// Branch-free so that NaN runs cost no mispredictions; min stays +inf when nothing is finite.
Extremes extremes(const double* begin, const double* end) {
  Extremes e;
  for (const double* p = begin; p != end; ++p) {
    const double v = *p;
    const bool finite = std::isfinite(v);
    e.count += finite;
    e.min = finite && v < e.min ? v : e.min;
    e.max = finite && v > e.max ? v : e.max;
  }
  return e;
}

// Index of the first time ≥ t_s at or after `from`: a galloping search, since consecutive pixel
// columns lie close together in the series.
std::size_t firstAtOrAfter(const std::vector<double>& time_s, std::size_t from, double t_s) {
  const std::size_t n = time_s.size();
  std::size_t step = 1;
  std::size_t lo = from;
  while (from + step < n && time_s[from + step] < t_s) {
    lo = from + step;
    step *= 2;
  }
  const std::size_t hi = std::min(n, from + step + 1);
  return static_cast<std::size_t>(std::lower_bound(time_s.begin() + static_cast<std::ptrdiff_t>(lo),
                                                   time_s.begin() + static_cast<std::ptrdiff_t>(hi),
                                                   t_s) -
                                  time_s.begin());
}

}  // namespace

MinMaxDecimator::MinMaxDecimator(const std::vector<double>& values) : values_(&values) {
  const std::size_t n = values.size();
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<Bounds> base(blocks);
  finite_before_.assign(blocks + 1, 0);
  for (std::size_t b = 0; b < blocks; ++b) {
    const Extremes e =
        extremes(values.data() + b * kBlock, values.data() + std::min(n, (b + 1) * kBlock));
    base[b] = {e.min, e.max};
    finite_before_[b + 1] = finite_before_[b] + e.count;
  }
  levels_.push_back(std::move(base));
  while (levels_.back().size() > 1) {
    const std::vector<Bounds>& lower = levels_.back();
    std::vector<Bounds> upper((lower.size() + 1) / 2);
    for (std::size_t j = 0; j < upper.size(); ++j) {
      const Bounds& a = lower[2 * j];
      const Bounds& b = lower[std::min(2 * j + 1, lower.size() - 1)];
      upper[j] = {std::min(a.min, b.min), std::max(a.max, b.max)};
    }
    levels_.push_back(std::move(upper));
  }
}

const std::vector<double>& MinMaxDecimator::values() const {
  static const std::vector<double> empty;
  return values_ ? *values_ : empty;
}

MinMax MinMaxDecimator::scan(std::size_t begin, std::size_t end) const {
  const Extremes e = extremes(values_->data() + begin, values_->data() + end);
  MinMax r;
  r.count = e.count;
  if (r.count > 0) {
    r.min = e.min;
    r.max = e.max;
  }
  return r;
}

MinMax MinMaxDecimator::range(std::size_t begin, std::size_t end) const {
  end = std::min(end, size());
  if (begin >= end) return {};
  const std::size_t first_block = (begin + kBlock - 1) / kBlock;
  const std::size_t end_block = end / kBlock;
  if (first_block >= end_block) return scan(begin, end);

  const MinMax head = scan(begin, first_block * kBlock);
  const MinMax tail = scan(end_block * kBlock, end);
  double mn = head.count > 0 ? head.min : kInf;
  double mx = head.count > 0 ? head.max : -kInf;
  if (tail.count > 0) {
    mn = std::min(mn, tail.min);
    mx = std::max(mx, tail.max);
  }
  // Bottom-up walk over whole blocks: at each level take the odd ends, then halve.
  std::size_t lo = first_block;
  std::size_t hi = end_block;
  for (std::size_t level = 0; lo < hi; ++level, lo /= 2, hi /= 2) {
    const std::vector<Bounds>& bounds = levels_[level];
    if (lo & 1) {
      mn = std::min(mn, bounds[lo].min);
      mx = std::max(mx, bounds[lo].max);
      ++lo;
    }
    if (hi & 1) {
      --hi;
      mn = std::min(mn, bounds[hi].min);
      mx = std::max(mx, bounds[hi].max);
    }
  }
  MinMax r;
  r.count = head.count + tail.count + finite_before_[end_block] - finite_before_[first_block];
  if (r.count > 0) {
    r.min = mn;
    r.max = mx;
  }
  return r;
}

std::size_t MinMaxDecimator::finiteCount(std::size_t begin, std::size_t end) const {
  end = std::min(end, size());
  if (begin >= end) return 0;
  auto finite_before = [this](std::size_t i) {
    const std::size_t block = i / kBlock;
    return finite_before_[block] + scan(block * kBlock, i).count;
  };
  return finite_before(end) - finite_before(begin);
}

std::size_t MinMaxDecimator::firstFinite(std::size_t begin, std::size_t end) const {
  end = std::min(end, size());
  if (begin >= end) return npos;
  const std::vector<double>& v = *values_;
  const std::size_t head_end = std::min(end, (begin + kBlock - 1) / kBlock * kBlock);
  for (std::size_t i = begin; i < head_end; ++i)
    if (std::isfinite(v[i])) return i;
  if (head_end >= end) return npos;
  const std::size_t block = head_end / kBlock;
  // The first block at or after `block` holding a finite sample is where the cumulative count
  // first rises above its value at `block`.
  const auto rise =
      std::upper_bound(finite_before_.begin() + static_cast<std::ptrdiff_t>(block) + 1,
                       finite_before_.end(), finite_before_[block]);
  if (rise == finite_before_.end()) return npos;
  const std::size_t found = static_cast<std::size_t>(rise - finite_before_.begin()) - 1;
  const std::size_t stop = std::min(end, (found + 1) * kBlock);
  for (std::size_t i = found * kBlock; i < stop; ++i)
    if (std::isfinite(v[i])) return i;
  return npos;
}

std::size_t MinMaxDecimator::lastFinite(std::size_t begin, std::size_t end) const {
  end = std::min(end, size());
  if (begin >= end) return npos;
  const std::vector<double>& v = *values_;
  const std::size_t tail_begin = std::max(begin, end / kBlock * kBlock);
  for (std::size_t i = end; i > tail_begin; --i)
    if (std::isfinite(v[i - 1])) return i - 1;
  const std::size_t end_block = end / kBlock;
  // The smallest m with the same cumulative count as end_block: block m − 1 holds the last
  // finite sample before end_block.
  const auto first_equal = std::lower_bound(
      finite_before_.begin(), finite_before_.begin() + static_cast<std::ptrdiff_t>(end_block) + 1,
      finite_before_[end_block]);
  const std::size_t m = static_cast<std::size_t>(first_equal - finite_before_.begin());
  if (m == 0 || m * kBlock <= begin) return npos;
  const std::size_t stop = std::max(begin, (m - 1) * kBlock);
  for (std::size_t i = m * kBlock; i > stop; --i)
    if (std::isfinite(v[i - 1])) return i - 1;
  return npos;
}

bool samplesJoin(const std::vector<double>& time_s, std::size_t i, std::size_t j, double gap_s) {
  return j == i + 1 && j < time_s.size() && time_s[j] - time_s[i] <= gap_s;
}

std::vector<std::size_t> columnBoundaries(const std::vector<double>& time_s,
                                          const PixelColumns& columns) {
  std::vector<std::size_t> boundaries(static_cast<std::size_t>(std::max(0, columns.columns)) + 1);
  std::size_t i = static_cast<std::size_t>(
      std::lower_bound(time_s.begin(), time_s.end(), columns.t0_s) - time_s.begin());
  boundaries[0] = i;
  for (std::size_t c = 1; c < boundaries.size(); ++c) {
    i = firstAtOrAfter(time_s, i,
                       columns.t0_s + static_cast<double>(c) * columns.seconds_per_column);
    boundaries[c] = i;
  }
  return boundaries;
}

std::vector<ColumnExtent> columnExtents(const std::vector<double>& time_s,
                                        const MinMaxDecimator& decimator,
                                        const PixelColumns& columns, double gap_s) {
  return columnExtents(time_s, decimator, columnBoundaries(time_s, columns), gap_s);
}

std::vector<ColumnExtent> columnExtents(const std::vector<double>& time_s,
                                        const MinMaxDecimator& decimator,
                                        const std::vector<std::size_t>& boundaries, double gap_s) {
  std::vector<ColumnExtent> out(boundaries.empty() ? 0 : boundaries.size() - 1);
  if (out.empty() || decimator.size() != time_s.size()) return out;
  const std::vector<double>& values = decimator.values();
  std::size_t previous_last = MinMaxDecimator::npos;
  for (std::size_t c = 0; c < out.size(); ++c) {
    const std::size_t lo = boundaries[c];
    const std::size_t hi = boundaries[c + 1];
    const MinMax mm = decimator.range(lo, hi);
    if (mm.count == 0) continue;
    ColumnExtent& e = out[c];
    e.min = mm.min;
    e.max = mm.max;
    e.count = mm.count;
    e.first_index = decimator.firstFinite(lo, hi);
    e.last_index = decimator.lastFinite(lo, hi);
    e.first = values[e.first_index];
    e.last = values[e.last_index];
    e.joins_previous = previous_last != MinMaxDecimator::npos &&
                       samplesJoin(time_s, previous_last, e.first_index, gap_s);
    previous_last = e.last_index;
  }
  return out;
}

double medianInterval(const std::vector<double>& time_s) {
  if (time_s.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> dt(time_s.size() - 1);
  for (std::size_t i = 1; i < time_s.size(); ++i) dt[i - 1] = time_s[i] - time_s[i - 1];
  return upperMedian(std::move(dt));
}

}  // namespace auvmag::display
