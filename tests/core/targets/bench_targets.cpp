// Picking plus inversion of 100 targets on the day-long dive (issue 15: < 2 s): 770,316
// samples, `simulate --preset nemosens --seed 7 --lines 60 --line-length 1700 --tie-lines 6`,
// calibrated, processed and gridded at 1.5 m (or the processed.csv named by
// AUVMAG_TARGETS_BENCH_PROCESSED). Its analytic signal holds far more than 100 maxima above
// 6 × the noise (tie lines and line ends), so the threshold is set at the 100th strongest.
//   Picks+fits      pickMaxima, the bucket index over the samples, fitDipole per pick (the
//                   model through the processing's low-pass, as detectTargets fits it);
//   Picks+fits/scan the same with each pick's samples found by a scan over all samples, the
//                   plain way (the peer);
//   Detect          detectTargets end to end (analytic signal, Euler's derivatives, side
//                   lobes, chains) at the same threshold.
// The ratio of the first two is printed at the end.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "detection_dive.hpp"
#include "simulation/presets.hpp"
#include "targets/detect.hpp"
#include "targets/dipole_fit.hpp"
#include "targets/fit_samples.hpp"
#include "targets/pick.hpp"
#include "transforms/transforms.hpp"

namespace {

using namespace auvmag;

struct Inputs {
  processing::ProcessedSurvey survey;
  gridding::Grid grid, analytic_signal;
  std::vector<double> east_m, north_m;
  std::vector<std::uint8_t> usable;
  Eigen::Vector3d field_unit = Eigen::Vector3d::UnitZ();
  double threshold_nT_per_m = 0;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    Inputs d;
    if (const char* path = std::getenv("AUVMAG_TARGETS_BENCH_PROCESSED")) {
      d.survey = processing::readProcessedCsv(path);
      d.grid = pipeline::grid(d.survey, pipeline::GridSettings{});
    } else {
      simulation::SimulationConfig c = simulation::preset("nemosens");
      c.survey.lines = 60;
      c.survey.line_length_m = 1700;
      c.survey.tie_lines = 6;
      testing::DetectionDive dive = testing::runChain(c, 7);
      d.survey = std::move(dive.survey);
      d.grid = std::move(dive.grid);
    }
    d.analytic_signal =
        transforms::transformGrid(targets::hanningSmoothed(d.grid), transforms::Transform::As);
    const auto all = targets::pickMaxima(d.analytic_signal, 0, 6, 4);
    d.threshold_nT_per_m = all.picks.at(100).as_nT_per_m;
    gridding::toUtm({d.grid.utm_zone, d.grid.northern}, d.survey.lat_deg, d.survey.lon_deg,
                    d.east_m, d.north_m);
    const std::vector<double>& anomaly = d.survey.field("anomaly");
    for (std::size_t i = 0; i < d.survey.size(); ++i)
      d.usable.push_back(d.survey.line[i] >= 0 && d.survey.flag[i] == 0 &&
                         std::isfinite(anomaly[i]));
    const auto dir = transforms::mainFieldDirection(d.grid, d.survey.time_s[d.survey.size() / 2]);
    const double inc = dir.inclination_deg * M_PI / 180, dec = dir.declination_deg * M_PI / 180;
    d.field_unit = {std::cos(inc) * std::cos(dec), std::cos(inc) * std::sin(dec), std::sin(inc)};
    std::printf("%zu samples, %d x %d cells, %zu maxima above 6 x noise, threshold %.3f nT/m\n",
                d.survey.size(), d.grid.cols, d.grid.rows, all.picks.size(), d.threshold_nT_per_m);
    return d;
  }();
  return in;
}

/// The pick's samples as detectTargets gathers them: with the run-in of the processing's
/// default low-pass (0.3 Hz, order 3), which the model goes through.
targets::DipoleSamples samplesOf(const Inputs& d, const std::vector<std::size_t>& idx) {
  static const targets::FitSampler sampler(d.survey, d.east_m, d.north_m, d.survey.field("anomaly"),
                                           processing::FilterOptions{});
  return sampler.samples(idx);
}

void pickAndFit(benchmark::State& state, bool scan) {
  const Inputs& d = inputs();
  constexpr double kRadius_m = 12;
  std::size_t fits = 0, samples = 0, converged = 0;
  for (auto _ : state) {
    fits = samples = converged = 0;
    const auto picked = targets::pickMaxima(d.analytic_signal, d.threshold_nT_per_m, 6, 4);
    const targets::SampleIndex index(d.east_m, d.north_m, d.usable, kRadius_m);
    for (std::size_t k = 0; k < picked.picks.size() && k < 100; ++k) {
      const targets::Pick& p = picked.picks[k];
      std::vector<std::size_t> idx;
      if (scan) {
        for (std::size_t i = 0; i < d.east_m.size(); ++i)
          if (d.usable[i] &&
              std::hypot(d.east_m[i] - p.east_m, d.north_m[i] - p.north_m) <= kRadius_m)
            idx.push_back(i);
      } else {
        idx = index.within(p.east_m, p.north_m, kRadius_m);
      }
      samples += idx.size();
      if (idx.size() < 20) continue;
      const auto fit = targets::fitDipole(samplesOf(d, idx), d.field_unit, p.east_m, p.north_m);
      ++fits;
      converged += fit.converged ? 1 : 0;
    }
  }
  state.counters["fits"] = static_cast<double>(fits);
  state.counters["converged"] = static_cast<double>(converged);
  state.counters["samples_per_pick"] = static_cast<double>(samples) / 100;
}

void BM_PicksFits(benchmark::State& state) { pickAndFit(state, false); }
void BM_PicksFitsScan(benchmark::State& state) { pickAndFit(state, true); }

void BM_Detect(benchmark::State& state) {
  const Inputs& d = inputs();
  targets::DetectionOptions o;
  o.threshold_nT_per_m = d.threshold_nT_per_m;
  std::size_t n = 0;
  for (auto _ : state) n = targets::detectTargets(d.survey, d.grid, o).targets.size();
  state.counters["targets"] = static_cast<double>(n);
}

BENCHMARK(BM_PicksFits)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_PicksFitsScan)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_Detect)->Unit(benchmark::kMillisecond)->Iterations(1);

/// The console's table, then the scan's time against the index's.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) real_ms_.push_back(r.GetAdjustedRealTime());
    ConsoleReporter::ReportRuns(runs);
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    if (real_ms_.size() < 2) return;
    std::printf("100 picks and fits: %.0f ms with the bucket index, %.0f ms scanning (%.1f x)\n",
                real_ms_[0], real_ms_[1], real_ms_[1] / real_ms_[0]);
  }

 private:
  std::vector<double> real_ms_;
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
