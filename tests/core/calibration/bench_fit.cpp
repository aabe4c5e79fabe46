// bench_calibration_fit: the Olsen9 fit on a 30,000-sample manoeuvre (25 min at 20 Hz,
// figure-8-like attitudes, 1 nT noise), against the reference peer reference_fit.py
// (scipy.optimize.least_squares, method='lm', analytic Jacobian) on the same samples.
// Targets: < 50 ms, ≥ 10× faster than the peer's fit alone, and the whole `auvmag calibrate`
// command ≥ 5× faster than the whole script.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/fit.hpp"
#include "synthetic_fom.hpp"

using namespace auvmag::calibration;
using namespace auvmag::calibration::testing;

namespace {

const FitSamples& samples() {
  static const FitSamples s = makeSamples(Geometry::Figure8, 30000, trueParams(), 1.0, 2024);
  return s;
}

double g_fit_s = 0;  // the C++ fit time, measured in this run, for the ratio

void BM_FitOlsen9(benchmark::State& state) {
  FitOptions options;
  options.compute_covariance = state.range(0) != 0;
  FitResult r;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    r = fitOlsen9(samples(), options);
    const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (options.compute_covariance && (g_fit_s == 0 || dt < g_fit_s)) g_fit_s = dt;
    benchmark::DoNotOptimize(r);
  }
  state.counters["samples"] = double(samples().size());
  state.counters["iterations"] = r.iterations;
  state.counters["residual_std_nT"] = r.residual_std_nT;
  state.counters["max_param_err_S"] = (r.params.S - trueParams().S).cwiseAbs().maxCoeff();
  state.counters["max_param_err_O_nT"] = (r.params.O_nT - trueParams().O_nT).cwiseAbs().maxCoeff();
}
BENCHMARK(BM_FitOlsen9)->Arg(1)->Arg(0)->ArgName("covariance")->Unit(benchmark::kMillisecond);

void BM_ReferencePeerScipy(benchmark::State& state) {
  namespace fs = std::filesystem;
  fs::create_directories(AUVMAG_BENCH_WORK_DIR);
  const std::string csv = std::string(AUVMAG_BENCH_WORK_DIR) + "/calibration_fit_samples.csv";
  {
    std::ofstream out(csv);
    out << "mag_x,mag_y,mag_z,f_ref\n";
    out.precision(17);
    for (std::size_t i = 0; i < samples().size(); ++i) {
      const auto& h = samples().h_mes_nT[i];
      out << h.x() << ',' << h.y() << ',' << h.z() << ',' << samples().f_ref_nT[i] << '\n';
    }
  }
  const std::string cmd = std::string("/usr/bin/python3 ") + AUVMAG_REFERENCE_FIT_PY + " " + csv;
  double best_fit_s = 1e300, best_script_s = 1e300, rms = 0;
  for (auto _ : state) {
    FILE* pipe = popen(cmd.c_str(), "r");
    if (pipe == nullptr) {
      state.SkipWithError("cannot run /usr/bin/python3");
      return;
    }
    std::string text;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe) != nullptr) text += buf;
    if (pclose(pipe) != 0 || text.empty()) {
      state.SkipWithError("reference_fit.py failed (python3-scipy installed?)");
      return;
    }
    const auto j = nlohmann::json::parse(text);
    best_fit_s = std::min(best_fit_s, j["fit_s"].get<double>());
    best_script_s = std::min(best_script_s, j["script_s"].get<double>());
    rms = j["rms_nT"].get<double>();
  }
  state.counters["scipy_fit_ms"] = 1e3 * best_fit_s;
  state.counters["scipy_script_ms"] = 1e3 * best_script_s;
  state.counters["scipy_rms_nT"] = rms;
  if (g_fit_s > 0) {
    state.counters["auvmag_fit_ms"] = 1e3 * g_fit_s;
    state.counters["speedup_vs_scipy"] = best_fit_s / g_fit_s;
  }
}
BENCHMARK(BM_ReferencePeerScipy)->Iterations(3)->Unit(benchmark::kMillisecond);

double runTimed(const std::string& cmd) {
  const auto t0 = std::chrono::steady_clock::now();
  const int rc = std::system((cmd + " > /dev/null").c_str());
  const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return rc == 0 ? dt : -1.0;
}

// The whole `auvmag calibrate` command (read the log, fit, write params.json) against the whole
// Python script (interpreter start, imports, CSV read, fit), both as processes, wall time.
void BM_WholeCommandVsScript(benchmark::State& state) {
  const std::string dir = AUVMAG_BENCH_WORK_DIR;
  std::filesystem::create_directories(dir);
  const std::string log = dir + "/calibration_fit_log.csv",
                    csv = dir + "/calibration_fit_samples.csv";
  {
    std::ofstream out(log), raw(csv);
    out << "time,mag_x,mag_y,mag_z,f_ref\n";
    raw << "mag_x,mag_y,mag_z,f_ref\n";
    out.precision(17);
    raw.precision(17);
    for (std::size_t i = 0; i < samples().size(); ++i) {
      const auto& h = samples().h_mes_nT[i];
      out << 1714554000.0 + 0.05 * i << ',' << h.x() << ',' << h.y() << ',' << h.z() << ','
          << samples().f_ref_nT[i] << '\n';
      raw << h.x() << ',' << h.y() << ',' << h.z() << ',' << samples().f_ref_nT[i] << '\n';
    }
  }
  const std::string auvmag = std::string(AUVMAG_CLI) + " -q calibrate " + log +
                             " --fom 2024-05-01T09:00:00Z/2024-05-01T09:24:59.95Z"
                             " --reference column --out " +
                             dir + "/calibration_fit_params.json";
  const std::string python = std::string("/usr/bin/python3 ") + AUVMAG_REFERENCE_FIT_PY + " " + csv;
  double best_auvmag = 1e300, best_python = 1e300;
  for (auto _ : state) {
    const double a = runTimed(auvmag), p = runTimed(python);
    if (a < 0 || p < 0) {
      state.SkipWithError("auvmag calibrate or reference_fit.py failed");
      return;
    }
    best_auvmag = std::min(best_auvmag, a);
    best_python = std::min(best_python, p);
  }
  state.counters["auvmag_command_ms"] = 1e3 * best_auvmag;
  state.counters["python_script_ms"] = 1e3 * best_python;
  state.counters["speedup"] = best_python / best_auvmag;
}
BENCHMARK(BM_WholeCommandVsScript)->Iterations(3)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
