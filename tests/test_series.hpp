#pragma once
// Synthetic series for the tests of the plots and of their decimation: evenly spaced Unix times
// and a sine over them, held by shared_ptr as TimeSeriesView takes them.

#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

#include "common/units.hpp"

namespace auvmag::testing {

/// The first sample's time: 2026-06-09 10:13:20 UTC.
constexpr double kSeriesT0_s = 1781000000.0;

inline std::shared_ptr<std::vector<double>> times(std::size_t n, double rate_Hz,
                                                  double t0_s = kSeriesT0_s) {
  auto t = std::make_shared<std::vector<double>>(n);
  for (std::size_t i = 0; i < n; ++i) (*t)[i] = t0_s + static_cast<double>(i) / rate_Hz;
  return t;
}

/// offset + amplitude · sin(2π (t − kSeriesT0_s) / period_s) at each time.
inline std::shared_ptr<std::vector<double>> sine(const std::vector<double>& t, double period_s,
                                                 double amplitude = 1, double offset = 0) {
  auto v = std::make_shared<std::vector<double>>(t.size());
  for (std::size_t i = 0; i < t.size(); ++i)
    (*v)[i] = offset + amplitude * std::sin(2 * kPi * (t[i] - kSeriesT0_s) / period_s);
  return v;
}

}  // namespace auvmag::testing
