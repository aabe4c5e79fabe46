// Tie-line levelling of a day-long dive's crossings (issue 14: < 0.1 s), beside GMT's
// x2sys_solve on the same COE table in the same run. The survey is processed.csv named by
// AUVMAG_LEVEL_BENCH_PROCESSED (e.g. the day-long dive /tmp/big/dive run with a levelling
// key), else one of the same structure in memory: 60 lines of 1,700 m and 6 ties at 10 Hz.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "level_survey.hpp"
#include "levelling/levelling.hpp"

namespace {

using namespace auvmag;

struct Input {
  processing::ProcessedSurvey survey;
  std::vector<double> residual, t0_s;
  crossovers::CrossoverResult crossings;
};

const Input& input() {
  static const Input in = [] {
    Input i;
    if (const char* path = std::getenv("AUVMAG_LEVEL_BENCH_PROCESSED")) {
      i.survey = processing::readProcessedCsv(path);
    } else {
      testing::LevelSurveyPlan plan;
      plan.lines = 60, plan.ties = 6, plan.length_m = 1700, plan.rate_Hz = 10;
      plan.drift_sd_nT_per_s = 0.002;
      i.survey = testing::makeLevelSurvey(plan).survey;
    }
    i.residual = levelling::levellingResidual(i.survey);
    i.t0_s = levelling::profileStartTimes(i.survey);
    const processing::ProcessedSurvey& s = i.survey;
    i.crossings = crossovers::findCrossovers(
        {&s.time_s, &s.lat_deg, &s.lon_deg, &s.line, &s.line_names, &i.residual}, "residual");
    return i;
  }();
  return in;
}

void counters(benchmark::State& state, const levelling::LevelResult* r = nullptr) {
  state.counters["samples"] = double(input().survey.size());
  state.counters["crossings"] = double(input().crossings.crossings.size());
  if (r) {
    state.counters["std_before_nT"] = r->before.std_nT;
    state.counters["std_after_nT"] = r->after.std_nT;
  }
}

void BM_Solve(benchmark::State& state) {
  const auto model =
      state.range(0) ? levelling::LevelModel::Drift : levelling::LevelModel::Constant;
  levelling::LevelResult r;
  for (auto _ : state) {
    r = levelling::solveLevelling(input().crossings, input().t0_s, {model, ""});
    benchmark::DoNotOptimize(r.corrections.data());
  }
  counters(state, &r);
}

// The whole step: crossings of the residual, the solve, anomaly_lev.
void BM_LevelSurvey(benchmark::State& state) {
  for (auto _ : state) {
    auto lev = levelling::levelSurvey(input().survey, {});
    benchmark::DoNotOptimize(lev.anomaly_lev_nT.data());
  }
  counters(state);
}

// gmt x2sys_init once, then x2sys_solve timed as a process (its start-up included).
void BM_GmtX2sysSolve(benchmark::State& state) {
  if (std::system("command -v gmt >/dev/null 2>&1") != 0) {
    state.SkipWithError("gmt not on PATH");
    return;
  }
  const bool drift = state.range(0) != 0;
  const std::filesystem::path dir = std::filesystem::path(AUVMAG_BENCH_WORK_DIR) / "x2sys_solve";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  {
    std::ofstream(dir / "lev.def") << "# auvmag\n#x2sys -XY\nx\ta\tN\t0\t1\t0\t%g\n"
                                   << "y\ta\tN\t0\t1\t0\t%g\nz\ta\tN\t0\t1\t0\t%g\n";
    std::ofstream coe(dir / "coe.txt");
    coe.precision(17);
    coe << "# Tag: LEV z\n";
    const auto& r = input().crossings;
    for (const auto& c : r.crossings) {
      if (drift)
        coe << c.time_a_s - input().t0_s[std::size_t(c.line_a)] << ' '
            << c.time_b_s - input().t0_s[std::size_t(c.line_b)] << ' ';
      coe << c.difference() << ' ' << r.line_names[std::size_t(c.line_a)] << ' '
          << r.line_names[std::size_t(c.line_b)] << '\n';
    }
  }
  const std::string env = "cd '" + dir.string() + "' && X2SYS_HOME='" + dir.string() + "' ";
  if (std::system((env + "gmt x2sys_init LEV -Dlev.def -F >/dev/null 2>&1").c_str()) != 0) {
    state.SkipWithError("gmt x2sys_init failed");
    return;
  }
  const std::string solve = env + "gmt x2sys_solve coe.txt -Cz -TLEV " + (drift ? "-Et" : "-Ec") +
                            " >solve.txt 2>/dev/null";
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    if (std::system(solve.c_str()) != 0) state.SkipWithError("gmt x2sys_solve failed");
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  counters(state);
}

}  // namespace

BENCHMARK(BM_Solve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GmtX2sysSolve)->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LevelSurvey)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
