// core/display: MinMaxDecimator is exact against a brute-force scan, and the per-column extents
// and gaps the plots draw are right.

#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "display/min_max_decimator.hpp"
#include "test_series.hpp"

using auvmag::display::ColumnExtent;
using auvmag::display::MinMax;
using auvmag::display::MinMaxDecimator;
using auvmag::display::PixelColumns;
using auvmag::testing::sine;
using auvmag::testing::times;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kT0 = auvmag::testing::kSeriesT0_s;

MinMax bruteForce(const std::vector<double>& v, std::size_t begin, std::size_t end) {
  MinMax r;
  for (std::size_t i = begin; i < end && i < v.size(); ++i) {
    if (!std::isfinite(v[i])) continue;
    if (r.count == 0 || v[i] < r.min) r.min = v[i];
    if (r.count == 0 || v[i] > r.max) r.max = v[i];
    ++r.count;
  }
  return r;
}

bool sameValue(double a, double b) { return (std::isnan(a) && std::isnan(b)) || a == b; }

}  // namespace

TEST_CASE("MinMaxDecimator range queries equal a brute-force scan") {
  std::mt19937_64 rng(20261213);
  std::normal_distribution<double> noise(0.0, 30.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const std::size_t n = 100003;  // not a multiple of the block size
  std::vector<double> v(n);
  double walk = 48000;
  for (std::size_t i = 0; i < n; ++i) {
    walk += noise(rng) * 0.1;
    v[i] = walk + noise(rng);
  }
  // NaN runs of 1 … 400 samples, some spanning several blocks.
  for (int run = 0; run < 300; ++run) {
    const auto start = static_cast<std::size_t>(u(rng) * n);
    const auto length = 1 + static_cast<std::size_t>(u(rng) * u(rng) * 400);
    for (std::size_t i = start; i < std::min(n, start + length); ++i) v[i] = kNaN;
  }
  const MinMaxDecimator decimator(v);
  REQUIRE(decimator.size() == n);

  std::size_t mismatches = 0;
  std::size_t empty_ranges = 0;
  for (int q = 0; q < 10000; ++q) {
    auto a = static_cast<std::size_t>(u(rng) * (n + 1));
    // Mix long ranges with short ones that start and end inside one block.
    const auto length = q % 3 == 0 ? static_cast<std::size_t>(u(rng) * 40)
                                   : static_cast<std::size_t>(u(rng) * (n + 1));
    const std::size_t b = std::min(n, a + length);
    const MinMax fast = decimator.range(a, b);
    const MinMax slow = bruteForce(v, a, b);
    if (slow.count == 0) ++empty_ranges;
    std::size_t first = MinMaxDecimator::npos, last = MinMaxDecimator::npos;
    for (std::size_t i = a; i < b; ++i)
      if (std::isfinite(v[i])) {
        if (first == MinMaxDecimator::npos) first = i;
        last = i;
      }
    if (!sameValue(fast.min, slow.min) || !sameValue(fast.max, slow.max) ||
        fast.count != slow.count || decimator.finiteCount(a, b) != slow.count ||
        decimator.firstFinite(a, b) != first || decimator.lastFinite(a, b) != last)
      ++mismatches;
  }
  CHECK(mismatches == 0);
  CHECK(empty_ranges > 0);  // some queries fell inside NaN runs

  const MinMax whole = decimator.range(0, n);
  const MinMax expected = bruteForce(v, 0, n);
  CHECK(whole.min == expected.min);
  CHECK(whole.max == expected.max);
  CHECK(whole.count == expected.count);
  CHECK(decimator.range(0, n + 1000).count == expected.count);  // clamped to the series
  CHECK(decimator.range(500, 500).count == 0);
  CHECK(std::isnan(decimator.range(500, 500).min));
}

TEST_CASE("MinMaxDecimator on empty and all-NaN series") {
  const std::vector<double> empty;
  const MinMaxDecimator e(empty);
  CHECK(e.range(0, 10).count == 0);
  CHECK(e.firstFinite(0, 10) == MinMaxDecimator::npos);
  const std::vector<double> nans(1000, kNaN);
  const MinMaxDecimator d(nans);
  CHECK(d.range(0, 1000).count == 0);
  CHECK(std::isnan(d.range(0, 1000).max));
  CHECK(d.firstFinite(0, 1000) == MinMaxDecimator::npos);
  CHECK(d.lastFinite(0, 1000) == MinMaxDecimator::npos);
}

TEST_CASE("per-column extents equal a brute-force scan of each column") {
  const auto t = times(20000, 10.0);
  const auto v = sine(*t, 37.0, 12.5, 100.0);
  const MinMaxDecimator decimator(*v);
  const PixelColumns columns{kT0 + 13.37, 1.7, 1000};  // 17 samples a column, unaligned
  const std::vector<ColumnExtent> ext = auvmag::display::columnExtents(*t, decimator, columns, 0.5);
  REQUIRE(ext.size() == 1000);
  std::size_t mismatches = 0;
  for (int c = 0; c < columns.columns; ++c) {
    const double a = columns.t0_s + c * columns.seconds_per_column;
    const double b = columns.t0_s + (c + 1) * columns.seconds_per_column;
    std::vector<double> in;
    for (std::size_t i = 0; i < t->size(); ++i)
      if ((*t)[i] >= a && (*t)[i] < b) in.push_back((*v)[i]);
    const ColumnExtent& e = ext[static_cast<std::size_t>(c)];
    const MinMax slow = bruteForce(in, 0, in.size());
    if (e.count != in.size() || e.min != slow.min || e.max != slow.max || e.first != in.front() ||
        e.last != in.back() || e.joins_previous != (c > 0))
      ++mismatches;
  }
  CHECK(mismatches == 0);
  CHECK(ext[0].count == 17);
}

TEST_CASE("per-column extents mark empty columns and break lines at time gaps and NaN") {
  // 10 Hz, then a 20 s gap after sample 999; NaN at samples 1500 … 1519.
  auto t = times(3000, 10.0);
  for (std::size_t i = 1000; i < t->size(); ++i) (*t)[i] += 20.0;
  std::vector<double> v(t->size(), 1.0);
  for (std::size_t i = 1500; i < 1520; ++i) v[i] = kNaN;
  const MinMaxDecimator decimator(v);
  const double gap_s = 5 * auvmag::display::medianInterval(*t);
  CHECK(gap_s == Approx(0.5));
  // One column per second from kT0.
  const PixelColumns columns{kT0, 1.0, 320};
  const auto ext = auvmag::display::columnExtents(*t, decimator, columns, gap_s);
  CHECK(ext[99].count == 10);
  CHECK(ext[99].joins_previous);
  for (int c = 100; c < 120; ++c) {  // inside the time gap: nothing to draw
    CHECK(ext[static_cast<std::size_t>(c)].count == 0);
    CHECK(std::isnan(ext[static_cast<std::size_t>(c)].min));
  }
  CHECK(ext[120].count == 10);
  CHECK_FALSE(ext[120].joins_previous);  // across the 20 s gap
  CHECK(ext[121].joins_previous);
  // Samples 1500 … 1519 (times +150 … +152 s after the gap shift → columns 170, 171) are NaN.
  CHECK(ext[170].count == 0);
  CHECK(ext[171].count == 0);
  CHECK_FALSE(ext[172].joins_previous);  // the line does not bridge the NaN run
  CHECK(ext[173].joins_previous);

  CHECK(auvmag::display::samplesJoin(*t, 10, 11, gap_s));
  CHECK_FALSE(auvmag::display::samplesJoin(*t, 999, 1000, gap_s));
  CHECK_FALSE(auvmag::display::samplesJoin(*t, 10, 12, gap_s));
}
