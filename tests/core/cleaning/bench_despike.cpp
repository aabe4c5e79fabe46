// Despike of a day-long dive's 770,316 samples (docs/spec.md §4.3, issue 14: < 0.1 s), and
// the plain reference it is measured against: the same running median by std::nth_element
// on a copy of every window.

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "cleaning/cleaning.hpp"

namespace {

constexpr std::size_t kSamples = 770316;

// A slow field with noise and a spike every thousand samples.
const std::vector<double>& series() {
  static const std::vector<double> v = [] {
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0.0, 0.3);
    std::vector<double> x(kSamples);
    for (std::size_t i = 0; i < kSamples; ++i) {
      const double t = static_cast<double>(i) / 10.0;
      x[i] = 47000 + 30 * std::sin(t / 50.0) + 5 * std::sin(t / 7.0) + noise(rng);
      if (i % 1000 == 500) x[i] += 50;
    }
    return x;
  }();
  return v;
}

void BM_FindSpikes(benchmark::State& state) {
  auvmag::cleaning::DespikeSettings s;
  s.threshold_nT = 2.5;
  s.width_samples = static_cast<int>(state.range(0));
  std::size_t found = 0;
  for (auto _ : state) {
    const auto spikes = auvmag::cleaning::findSpikes(series(), s);
    found = spikes.size();
    benchmark::DoNotOptimize(spikes.data());
  }
  state.counters["samples"] = static_cast<double>(kSamples);
  state.counters["spikes"] = static_cast<double>(found);
}
BENCHMARK(BM_FindSpikes)->Arg(3)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

// The peer: a fresh nth_element over each window, O(window) a sample with a larger constant.
void BM_NaiveMedianPeer(benchmark::State& state) {
  const auto width = static_cast<std::size_t>(state.range(0));
  const std::vector<double>& x = series();
  const std::size_t length = 2 * width + 1;
  std::size_t found = 0;
  for (auto _ : state) {
    std::vector<double> window(length);
    found = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const std::size_t start = std::min(i >= width ? i - width : 0, x.size() - length);
      std::copy(x.begin() + static_cast<std::ptrdiff_t>(start),
                x.begin() + static_cast<std::ptrdiff_t>(start + length), window.begin());
      std::nth_element(window.begin(), window.begin() + static_cast<std::ptrdiff_t>(width),
                       window.end());
      found += std::abs(x[i] - window[width]) > 2.5;
    }
    benchmark::DoNotOptimize(found);
  }
  state.counters["samples"] = static_cast<double>(kSamples);
  state.counters["spikes"] = static_cast<double>(found);
}
BENCHMARK(BM_NaiveMedianPeer)->Arg(3)->Arg(5)->Arg(10)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
