// 100 dipole fits of ~300 samples each (5 lines of 9 m at 0.15 m), as the picking of 100
// targets would hand them over (issue 15: picking plus inversion of 100 targets < 2 s), with
// the closed-form Jacobian (what fitDipole uses) beside Ceres' automatic derivatives and
// central numeric differences of the same residuals on the same data, and the closed form
// with the model through tmi_filt's 0.3 Hz low-pass (the anomaly low-passed as processLog
// does, 7.5 m of each line kept as the filter's run-in); the ratios are printed at the end.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "dipole_survey.hpp"
#include "processing/butterworth.hpp"
#include "targets/dipole_fit_internal.hpp"

namespace {

using namespace auvmag;

struct Target {
  targets::DipoleModel truth;
  targets::DipoleSamples samples;
  bool strong = false;  ///< peak anomaly ≥ 10 × the noise: the issue's accuracy applies
};

const Eigen::Vector3d kField = testing::fieldUnit(60, 1);
/// By targets::detail::Differentiation, then the low-passed closed form.
const char* const kNames[] = {"analytic", "automatic", "numeric", "low-passed"};
constexpr int kLowPassed = 3;
/// 1.5 periods of 0.3 Hz at 1.5 m/s, as the detection gathers it.
constexpr double kRunIn_m = targets::kLowPassRunIn_periods / 0.3 * 1.5;

/// The samples low-passed as processLog does, those beyond the ±4.5 m lines the run-in.
void lowPass(const targets::DipoleModel& truth, targets::DipoleSamples& s) {
  s.anomaly_nT = processing::lowPassSegments(s.time_s, s.anomaly_nT, processing::FilterOptions{});
  s.lowpass.lowpass_Hz = 0.3;
  s.fitted.resize(s.size());
  for (std::size_t i = 0; i < s.size(); ++i)
    s.fitted[i] = std::abs(s.east_m[i] - truth.east_m) <= 4.5;
}

const std::vector<Target>& inputs(bool low_passed) {
  static const auto make = [](bool filtered) {
    std::vector<Target> v;
    for (unsigned k = 0; k < 100; ++k) {
      const double moment = 1 + 299.0 * std::fmod(0.618 * k, 1.0);
      Target t;
      t.truth = testing::buriedDipole(moment, -60 + 1.3 * k, 37.0 * k, kField);
      testing::DipoleSurveyPlan plan;
      plan.half_length_m = filtered ? 4.5 + kRunIn_m : 4.5;
      plan.noise_nT = 0.1 + 0.9 * std::fmod(0.37 * k, 1.0);
      plan.seed = k + 1;
      plan.source_north_m = std::fmod(0.77 * k, 5.0) - 2.5;
      t.samples = testing::dipoleSurvey(t.truth, plan);
      if (filtered) lowPass(t.truth, t.samples);
      double peak_nT = 0;
      for (std::size_t i = 0; i < t.samples.size(); ++i) {
        peak_nT = std::max(peak_nT, std::abs(targets::modelledAnomaly_nT(
                                        t.truth, t.samples.east_m[i], t.samples.north_m[i],
                                        t.samples.depth_m[i])));
      }
      t.strong = peak_nT >= 10 * plan.noise_nT;
      v.push_back(std::move(t));
    }
    return v;
  };
  static const std::vector<Target> plain = make(false), filtered = make(true);
  return low_passed ? filtered : plain;
}

void BM_Fit100(benchmark::State& state) {
  const bool low_passed = state.range(0) == kLowPassed;
  const auto how = low_passed ? targets::detail::Differentiation::Analytic
                              : static_cast<targets::detail::Differentiation>(state.range(0));
  state.SetLabel(kNames[state.range(0)]);
  double worst_h_m = 0, worst_depth_m = 0, samples = 0;
  int converged = 0, strong = 0, within = 0;
  for (auto _ : state) {
    worst_h_m = worst_depth_m = samples = 0;
    converged = strong = within = 0;
    for (const Target& t : inputs(low_passed)) {
      // The pick 1 m off the source, as the analytic signal's maximum would be.
      const auto fit = targets::detail::fitDipoleWith(t.samples, kField, t.truth.east_m + 0.7,
                                                      t.truth.north_m - 0.7, 20, how);
      const double h_m =
          std::hypot(fit.model.east_m - t.truth.east_m, fit.model.north_m - t.truth.north_m);
      const double depth_m = std::abs(fit.model.depth_m - t.truth.depth_m);
      const double moment = fit.model.moment_ned_Am2.norm() / t.truth.moment_ned_Am2.norm();
      worst_h_m = std::max(worst_h_m, h_m);
      worst_depth_m = std::max(worst_depth_m, depth_m);
      converged += fit.converged ? 1 : 0;
      strong += t.strong ? 1 : 0;
      // The accuracy: 0.5 m horizontally and in depth, 20 % in moment.
      within += t.strong && h_m < 0.5 && depth_m < 0.5 && std::abs(moment - 1) < 0.2 ? 1 : 0;
      samples += static_cast<double>(fit.n_samples) / 100;
    }
  }
  state.counters["samples_per_fit"] = samples;
  state.counters["converged"] = converged;
  state.counters["strong"] = strong;
  state.counters["strong_within"] = within;
  state.counters["worst_h_m"] = worst_h_m;
  state.counters["worst_depth_m"] = worst_depth_m;
}
BENCHMARK(BM_Fit100)->DenseRange(0, kLowPassed)->Unit(benchmark::kMillisecond);

/// The console's table, then each differentiation's time against the analytic one's.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      times_ms_.push_back({r.GetAdjustedRealTime(), r.GetAdjustedCPUTime()});
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (times_ms_.size() != 4) return;
    std::printf("100 fits, real (CPU) ms:");
    for (std::size_t k = 0; k < 4; ++k) {
      std::printf(" %s %.1f (%.1f) = %.2f (%.2f) x analytic%s", kNames[k], times_ms_[k].first,
                  times_ms_[k].second, times_ms_[k].first / times_ms_[0].first,
                  times_ms_[k].second / times_ms_[0].second, k < 3 ? ";" : "\n");
    }
  }

 private:
  std::vector<std::pair<double, double>> times_ms_;  ///< real, CPU, by Differentiation
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
