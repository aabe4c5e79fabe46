// The spike filter on hand-worked series, then on a simulated dive with spikes injected at
// 0.1 % of the samples: what it finds, what it leaves alone, and that the anomaly after
// cleaning is the spike-free run's.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <vector>

#include "cleaning/cleaning.hpp"
#include "processing/process.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"

using namespace auvmag;
using namespace auvmag::cleaning;

namespace {

std::vector<double> ramp(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 48000.0 + 0.5 * static_cast<double>(i);
  return v;
}

DespikeSettings settings(double threshold_nT, int width) {
  DespikeSettings s;
  s.threshold_nT = threshold_nT;
  s.width_samples = width;
  return s;
}

}  // namespace

TEST_CASE("despike: a 3-sample spike on a ramp is found, sample for sample") {
  std::vector<double> v = ramp(40);
  v[15] += 20, v[16] += 35, v[17] += 12;
  // Window 11: at sample 15 the median of the ramp's 8 clean samples and 3 spikes is the
  // ramp's own value, so the residuals are 20, 35, 12 nT and every other one ≤ 1.5 nT.
  const auto spikes = findSpikes(v, settings(5, 5));
  CHECK(spikes == std::vector<std::size_t>{15, 16, 17});
  v[30] -= 6;
  CHECK(findSpikes(v, settings(5, 5)) == std::vector<std::size_t>{15, 16, 17, 30});
  // A threshold above the smallest departure leaves it out.
  CHECK(findSpikes(v, settings(15, 5)) == std::vector<std::size_t>{15, 16});
}

TEST_CASE("despike: a 10-sample bump wider than width_samples is signal") {
  std::vector<double> v = ramp(60);
  for (std::size_t i = 20; i < 30; ++i) v[i] += 40;
  CHECK(findSpikes(v, settings(5, 5)).empty());
  // The same bump with width 10 is a spike run.
  CHECK(findSpikes(v, settings(5, 10)).size() == 10);
}

TEST_CASE("despike: NaN samples are never spikes and not neighbours") {
  std::vector<double> v(30, 100.0);
  v[10] = NAN, v[11] = NAN, v[12] = 150, v[13] = NAN;
  // Samples 12 and 14 are neighbours once the NaN are skipped; the median about 12 is 100.
  CHECK(findSpikes(v, settings(5, 2)) == std::vector<std::size_t>{12});
  // At the series' ends the window stays inside the series.
  v[0] = 90;
  CHECK(findSpikes(v, settings(5, 2)) == std::vector<std::size_t>{0, 12});
  CHECK(findSpikes(std::vector<double>(5, NAN), settings(5, 2)).empty());
  CHECK_THROWS_WITH(findSpikes(v, settings(0, 2)), Catch::Contains("threshold_nT"));
  CHECK_THROWS_WITH(findSpikes(v, settings(5, 0)), Catch::Contains("width_samples"));
}

TEST_CASE("despike: spikes of 5-500 nT at 0.1 % of a simulated dive") {
  simulation::SimulationConfig config = simulation::preset("nemosens");
  // A quiet sensor: the preset's thruster tones (up to 2.7 nT at 1.6 and 3.1 Hz) are faster
  // than any running median follows, so a 5 nT spike would not stand out of them.
  config.sensor.noise_sigma_nT = {0.3, 0.3, 0.3};
  config.sensor.tones.clear();
  const auto dive = simulation::simulate(config, 5);
  calibration::CalibrationParams params;
  params.params = dive.truth.olsen;
  const std::size_t n = dive.log.size();

  io::DiveLog spiked = dive.log;
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<std::size_t> where(0, n - 1);
  std::uniform_real_distribution<double> log_amp(std::log(5.0), std::log(500.0));
  std::vector<bool> injected(n, false);
  std::size_t count = 0;
  while (count < n / 1000) {
    const std::size_t i = where(rng);
    if (injected[i] || (i > 0 && injected[i - 1]) || (i + 1 < n && injected[i + 1])) continue;
    // Along the measured vector, so |H_mes| (and tmi_cal, to 0.1 %) grows by the amplitude.
    const double a = std::exp(log_amp(rng)) * (count % 2 ? 1 : -1);
    const double h = std::sqrt(spiked.mag_x_nT[i] * spiked.mag_x_nT[i] +
                               spiked.mag_y_nT[i] * spiked.mag_y_nT[i] +
                               spiked.mag_z_nT[i] * spiked.mag_z_nT[i]);
    for (auto* c : {&spiked.mag_x_nT, &spiked.mag_y_nT, &spiked.mag_z_nT}) (*c)[i] *= 1 + a / h;
    injected[i] = true;
    ++count;
  }

  processing::ProcessOptions options;
  options.cleaning.despike = {settings(2.5, 3)};
  const auto clean = processing::processLog(dive.log, params, {});
  const auto cleaned = processing::processLog(spiked, params, options);
  const auto& flag = cleaned.survey.flag;
  REQUIRE(flag.size() == n);
  std::size_t hit = 0, false_alarm = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool spike = flag[i] & kFlagSpike;
    hit += injected[i] && spike;
    false_alarm += !injected[i] && spike;
  }
  double ss = 0;
  std::size_t m = 0;
  const auto& a = cleaned.survey.field("anomaly");
  const auto& b = clean.survey.field("anomaly");
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(a[i]) && std::isfinite(b[i])) ss += (a[i] - b[i]) * (a[i] - b[i]), ++m;
  }
  const double rms = std::sqrt(ss / static_cast<double>(m));
  const double found = static_cast<double>(hit) / static_cast<double>(count);
  const double false_rate = static_cast<double>(false_alarm) / static_cast<double>(n - count);
  WARN(count << " spikes injected in " << n << " samples: " << 100 * found << " % found, "
             << 100 * false_rate << " % of clean samples flagged; anomaly RMS vs the spike-free "
             << "run " << rms << " nT over " << m << " samples");
  CHECK(found >= 0.98);
  CHECK(false_rate < 0.001);
  CHECK(cleaned.report.cleaning.spikes_found == std::vector<std::size_t>{hit + false_alarm});
  // Every sample keeps an anomaly where the spike-free run has one: spikes are interpolated.
  CHECK(m == clean.report.samples_on_profiles);
  CHECK(rms < 0.05);
}
