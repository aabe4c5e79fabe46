// The spike filter on hand-worked series, then on a simulated dive with spikes injected at
// 0.1 % of the samples: what it finds, what it leaves alone, and that the anomaly after
// cleaning is the spike-free run's.
#include <algorithm>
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

namespace {

struct SpikeRun {
  std::size_t injected = 0, hit = 0, false_alarm = 0, clean_samples = 0;
  std::size_t found = 0;  ///< CleaningReport::spikes_found
  std::size_t compared = 0, on_profiles = 0;
  double rms_nT = 0;  ///< anomaly, cleaned spiked dive against the spike-free one
};

// One dive with spikes at 0.1 % of its samples, despiked, against the same dive unspiked.
SpikeRun spikedDive(std::uint64_t seed) {
  simulation::SimulationConfig config = simulation::preset("nemosens");
  // A quiet sensor: the preset's thruster tones (up to 2.7 nT at 1.6 and 3.1 Hz) are faster
  // than any running median follows, so a 5 nT spike would not stand out of them.
  config.sensor.noise_sigma_nT = {0.3, 0.3, 0.3};
  config.sensor.tones.clear();
  const auto dive = simulation::simulate(config, seed);
  calibration::CalibrationParams params;
  params.params = dive.truth.olsen;
  const std::size_t n = dive.log.size();

  io::DiveLog spiked = dive.log;
  std::mt19937_64 rng(seed + 100);
  std::uniform_int_distribution<std::size_t> where(0, n - 1);
  std::uniform_real_distribution<double> log_amp(std::log(5.0), std::log(500.0));
  std::vector<bool> injected(n, false);
  SpikeRun r;
  while (r.injected < n / 1000) {
    const std::size_t i = where(rng);
    if (injected[i] || (i > 0 && injected[i - 1]) || (i + 1 < n && injected[i + 1])) continue;
    // Along the measured vector, so |H_mes| (and tmi_cal, to 0.1 %) grows by the amplitude.
    const double a = std::exp(log_amp(rng)) * (r.injected % 2 ? 1 : -1);
    const double h = std::sqrt(spiked.mag_x_nT[i] * spiked.mag_x_nT[i] +
                               spiked.mag_y_nT[i] * spiked.mag_y_nT[i] +
                               spiked.mag_z_nT[i] * spiked.mag_z_nT[i]);
    for (auto* c : {&spiked.mag_x_nT, &spiked.mag_y_nT, &spiked.mag_z_nT}) (*c)[i] *= 1 + a / h;
    injected[i] = true;
    ++r.injected;
  }

  processing::ProcessOptions options;
  options.cleaning.despike = {settings(2.5, 3)};
  const auto clean = processing::processLog(dive.log, params, {});
  const auto cleaned = processing::processLog(spiked, params, options);
  const auto& flag = cleaned.survey.flag;
  REQUIRE(flag.size() == n);
  for (std::size_t i = 0; i < n; ++i) {
    const bool spike = flag[i] & kFlagSpike;
    r.hit += injected[i] && spike;
    r.false_alarm += !injected[i] && spike;
  }
  r.clean_samples = n - r.injected;
  r.found = cleaned.report.cleaning.spikes_found.at(0);
  double ss = 0;
  const auto& a = cleaned.survey.field("anomaly");
  const auto& b = clean.survey.field("anomaly");
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isfinite(a[i]) && std::isfinite(b[i]))
      ss += (a[i] - b[i]) * (a[i] - b[i]), ++r.compared;
  }
  r.rms_nT = std::sqrt(ss / static_cast<double>(r.compared));
  r.on_profiles = clean.report.samples_on_profiles;
  return r;
}

}  // namespace

TEST_CASE("despike: spikes of 5-500 nT at 0.1 % of three simulated dives") {
  SpikeRun all;
  for (const std::uint64_t seed : {5, 6, 7}) {
    const SpikeRun r = spikedDive(seed);
    WARN("seed " << seed << ": " << r.hit << " of " << r.injected << " spikes found, "
                 << r.false_alarm << " of " << r.clean_samples
                 << " clean samples flagged; anomaly RMS vs the spike-free run " << r.rms_nT
                 << " nT over " << r.compared << " samples");
    CHECK(r.found == r.hit + r.false_alarm);
    // Every sample keeps an anomaly where the spike-free run has one: spikes are interpolated.
    CHECK(r.compared == r.on_profiles);
    CHECK(r.rms_nT < 0.05);
    all.injected += r.injected, all.hit += r.hit;
    all.false_alarm += r.false_alarm, all.clean_samples += r.clean_samples;
  }
  CHECK(static_cast<double>(all.hit) >= 0.98 * static_cast<double>(all.injected));
  CHECK(static_cast<double>(all.false_alarm) < 0.001 * static_cast<double>(all.clean_samples));
}

TEST_CASE("despike: the analyst's kept and added spikes, and excluded spikes left out") {
  simulation::SimulationConfig config = simulation::preset("nemosens");
  config.sensor.noise_sigma_nT = {0.3, 0.3, 0.3};
  config.sensor.tones.clear();
  const auto dive = simulation::simulate(config, 9);
  calibration::CalibrationParams params;
  params.params = dive.truth.olsen;
  io::DiveLog log = dive.log;
  // Two 100 nT spikes on a survey line, a third clean sample to be marked by hand.
  const std::size_t line_start = static_cast<std::size_t>(
      std::lower_bound(log.time_s.begin(), log.time_s.end(), dive.truth.lines.at(2).start_s) -
      log.time_s.begin());
  const std::size_t kept = line_start + 300, found = line_start + 600, added = line_start + 900;
  for (const std::size_t i : {kept, found}) {
    for (auto* c : {&log.mag_x_nT, &log.mag_y_nT, &log.mag_z_nT}) (*c)[i] *= 1 + 100.0 / 47000;
  }
  processing::ProcessOptions options;
  options.cleaning.despike = {settings(2.5, 3)};
  options.cleaning.despike[0].action = FlagAction::Exclude;
  // Half a sample interval off still names the sample.
  options.cleaning.kept_spikes_s = {log.time_s[kept] + 0.04};
  options.cleaning.added_spikes_s = {log.time_s[added]};
  options.cleaning.added_spikes_action = FlagAction::Interpolate;
  const auto r = processing::processLog(log, params, options);
  const auto& s = r.survey;
  const auto& c = r.report.cleaning;
  CHECK(c.spikes_kept == 1);
  CHECK(c.spikes_added == 1);
  CHECK(c.spikes_found.at(0) >= 2);
  CHECK((s.flag[kept] & kFlagSpike) == 0);
  CHECK((s.flag[found] & kFlagSpike) != 0);
  CHECK((s.flag[added] & kFlagSpike) != 0);
  // Excluded: no filtered field, no anomaly; interpolated: both, and the "after" series holds
  // the interpolation; kept: the spike goes into the filter.
  CHECK(std::isnan(s.field("tmi_filt")[found]));
  CHECK(std::isnan(s.field("anomaly")[found]));
  CHECK(std::isnan(r.cleaned_nT[found]));
  CHECK(std::isfinite(s.field("anomaly")[added]));
  CHECK(r.cleaned_nT[added] ==
        Approx(0.5 * (s.field("tmi_cal")[added - 1] + s.field("tmi_cal")[added + 1])));
  CHECK(r.cleaned_nT[kept] == s.field("tmi_cal")[kept]);
}
