// `auvmag process` end to end on a day-long dive: a NemoSens survey of 60 lines of 1700 m and
// 6 tie lines (~770,000 samples at 10 Hz, written once to the bench work dir as log.csv with a
// params.json calibrated on its manoeuvre), read, calibrated, IGRF, filtered, profiled,
// levelled and written. Counters give the per-stage split (seconds per iteration). Arg 0 takes
// the profiles from the log's line column, arg 1 finds them from the track.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "calibration/fom.hpp"
#include "calibration/multi_fom.hpp"
#include "calibration/params_json.hpp"
#include "io/dive_log.hpp"
#include "processing/process.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

struct Inputs {
  std::string log, params, out;
};

const Inputs& inputs() {
  static const Inputs in = [] {
    const std::string dir = std::string(AUVMAG_BENCH_WORK_DIR) + "/process";
    fs::create_directories(dir);
    Inputs p{dir + "/log.csv", dir + "/params.json", dir + "/processed.csv"};
    if (fs::exists(p.log) && fs::exists(p.params)) return p;
    auto config = auvmag::simulation::preset("nemosens");
    config.survey.lines = 60;
    config.survey.line_length_m = 1700;
    config.survey.tie_lines = 6;
    const auto dive = auvmag::simulation::simulate(config, 1);
    {
      std::ofstream out(p.log + ".part", std::ios::binary);
      auvmag::simulation::writeLogCsv(dive, out);
    }
    std::vector<auvmag::calibration::FitSamples> foms;
    std::vector<auvmag::calibration::TimeInterval> intervals;
    for (const auto& f : dive.truth.foms) {
      intervals.push_back({f.start_s, f.end_s});
      foms.push_back(auvmag::calibration::extractSamples(dive.log, intervals.back(),
                                                         auvmag::calibration::Reference::Igrf));
    }
    const auto r =
        auvmag::calibration::calibrateFoms(foms, {}, auvmag::calibration::Strategy::Joint);
    auvmag::calibration::writeParamsJson(p.params, r, intervals,
                                         auvmag::calibration::Reference::Igrf, {p.log});
    fs::rename(p.log + ".part", p.log);
    return p;
  }();
  return in;
}

void BM_ProcessEndToEnd(benchmark::State& state) {
  const Inputs& in = inputs();
  auvmag::processing::ProcessOptions options;
  options.detect_profiles = state.range(0) == 1;
  std::map<std::string, double> stage_s;
  std::size_t samples = 0, profiles = 0;
  for (auto _ : state) {
    auto t0 = Clock::now();
    const auto params = auvmag::calibration::readParamsJson(in.params);
    const auto log = auvmag::io::readDiveLog({in.log});
    stage_s["read"] += std::chrono::duration<double>(Clock::now() - t0).count();
    auto r = auvmag::processing::processLog(log, params, options);
    for (const auto& [name, s] : r.report.stage_s) stage_s[name] += s;
    t0 = Clock::now();
    auvmag::processing::writeProcessedCsv(in.out, r.survey);
    stage_s["write"] += std::chrono::duration<double>(Clock::now() - t0).count();
    samples = r.report.samples;
    profiles = r.report.profiles;
  }
  for (const auto& [name, s] : stage_s) {
    state.counters[name + "_s"] = benchmark::Counter(s / static_cast<double>(state.iterations()));
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["profiles"] = static_cast<double>(profiles);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * samples));
}
BENCHMARK(BM_ProcessEndToEnd)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
