// Reading speed and memory of readDiveLog on a 750,000-row docs/spec.md §1 log (~90 MB), against a
// plain std::getline + split + std::stod reader of the same file and against the floor of
// reading its bytes and counting its lines (the ratios are what matter: absolute numbers
// depend on the machine).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/time.hpp"
#include "io/dive_log.hpp"

namespace {

constexpr std::size_t kRows = 750'000;

std::string benchLog() {
  const std::string dir = AUVMAG_BENCH_WORK_DIR;
  std::filesystem::create_directories(dir);
  const std::string path = dir + "/io_read_750k.csv";
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && std::filesystem::file_size(path, ec) > 85'000'000)
    return path;
  // Streamed row by row: the generator never holds the file in memory.
  const std::string tmp = path + ".part";
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw std::runtime_error("cannot write " + tmp);
  std::fputs("time,lat,lon,depth,altitude,heading,pitch,roll,mag_x,mag_y,mag_z,line\n", f);
  const double t0 = auvmag::parseIsoTime("2022-10-12T09:00:00Z").value();
  for (std::size_t i = 0; i < kRows; ++i) {
    const double s = static_cast<double>(i) * 0.05;  // 20 Hz
    const std::string time = auvmag::formatIsoTime(t0 + s, 3);
    std::fprintf(f, "%s,%.8f,%.8f,%.3f,%.3f,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,%zu\n", time.c_str(),
                 43.1 + 1e-6 * std::sin(s * 1e-3) + 1e-7 * static_cast<double>(i % 1000),
                 5.9 + 2e-7 * static_cast<double>(i % 5000), 50 + 5 * std::sin(s * 0.01),
                 20 + 2 * std::cos(s * 0.01), std::fmod(s * 0.7, 360.0), 2 * std::sin(s * 0.1),
                 3 * std::cos(s * 0.13), 20000 + 300 * std::sin(s * 0.02),
                 -1500 + 200 * std::cos(s * 0.03), 42000 + 100 * std::sin(s * 0.05), i / 20000);
  }
  std::fclose(f);
  std::filesystem::rename(tmp, path);
  return path;
}

long statusKb(const char* key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  const std::string prefix = std::string(key) + ":";
  while (std::getline(status, line))
    if (line.rfind(prefix, 0) == 0) return std::stol(line.substr(prefix.size()));
  return -1;
}

// Resets VmHWM to the current RSS (Linux ≥ 4.0) so the peak of one read can be measured.
void resetPeak() {
  std::ofstream clear("/proc/self/clear_refs");
  clear << "5";
}

// Arg 0: every channel; 1: process's (time, lat, lon, depth, altitude, mag_x/y/z, line).
void BM_readDiveLog(benchmark::State& state) {
  using auvmag::io::Channel;
  auvmag::io::ReadOptions options;
  if (state.range(0) == 1)
    options.channels =
        auvmag::io::channelSet({Channel::lat, Channel::lon, Channel::depth, Channel::altitude,
                                Channel::mag_x, Channel::mag_y, Channel::mag_z, Channel::line});
  const std::string path = benchLog();
  double held_bytes = 0;
  const double bytes = static_cast<double>(std::filesystem::file_size(path));
  double peak_growth_kb = 0;
  std::size_t rows = 0;
  for (auto _ : state) {
    const long before = statusKb("VmRSS");
    resetPeak();
    auvmag::io::DiveLog log = auvmag::io::readDiveLog({path}, options);
    const long peak = statusKb("VmHWM");
    peak_growth_kb = std::max(peak_growth_kb, static_cast<double>(peak - before));
    rows = log.size();
    held_bytes = static_cast<double>(log.heldBytes());
    if (rows != kRows || log.report.rows_skipped != 0) state.SkipWithError("wrong row count");
    benchmark::DoNotOptimize(log.mag_x_nT.data());
  }
  state.counters["rows/s"] = benchmark::Counter(static_cast<double>(rows) * state.iterations(),
                                                benchmark::Counter::kIsRate);
  state.counters["MB/s"] =
      benchmark::Counter(bytes * state.iterations() / 1e6, benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
  state.counters["file_MB"] = bytes / 1e6;
  state.counters["peak_MB"] = peak_growth_kb * 1024 / 1e6;
  state.counters["mem/file"] = peak_growth_kb * 1024 / bytes;
  state.counters["B/sample"] = peak_growth_kb * 1024 / static_cast<double>(rows);
  // What the loaded log holds (DiveLog::heldBytes), beside the read's peak above.
  state.counters["held_B/sample"] = held_bytes / static_cast<double>(rows);
}
BENCHMARK(BM_readDiveLog)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(3);

// The reference: what a straightforward reader does.
void BM_getlineStodReference(benchmark::State& state) {
  const std::string path = benchLog();
  const double bytes = static_cast<double>(std::filesystem::file_size(path));
  std::size_t rows = 0;
  for (auto _ : state) {
    std::ifstream in(path);
    std::string line;
    std::getline(in, line);
    std::vector<std::vector<double>> columns(12);
    rows = 0;
    while (std::getline(in, line)) {
      std::stringstream fields(line);
      std::string field;
      std::size_t c = 0;
      while (std::getline(fields, field, ',')) {
        columns[c].push_back(c == 0 ? auvmag::parseIsoTime(field).value_or(NAN) : std::stod(field));
        ++c;
      }
      ++rows;
    }
    benchmark::DoNotOptimize(columns.data());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
  state.counters["rows/s"] = benchmark::Counter(static_cast<double>(rows) * state.iterations(),
                                                benchmark::Counter::kIsRate);
  state.counters["MB/s"] =
      benchmark::Counter(bytes * state.iterations() / 1e6, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_getlineStodReference)->Unit(benchmark::kMillisecond)->Iterations(1);

// The floor: the file's bytes read in large blocks and its lines counted, as `wc -l` does,
// with no field split or number parsed.
void BM_lineCountFloor(benchmark::State& state) {
  const std::string path = benchLog();
  const double bytes = static_cast<double>(std::filesystem::file_size(path));
  std::size_t rows = 0;
  std::vector<char> block(1 << 22);
  for (auto _ : state) {
    std::FILE* f = std::fopen(path.c_str(), "rb");
    rows = 0;
    std::size_t got = 0;
    while ((got = std::fread(block.data(), 1, block.size(), f)) > 0)
      for (const char *p = block.data(), *end = p + got;
           (p = static_cast<const char*>(std::memchr(p, '\n', end - p))) != nullptr; ++p)
        ++rows;
    std::fclose(f);
    benchmark::DoNotOptimize(rows);
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes) * state.iterations());
  state.counters["rows/s"] = benchmark::Counter(static_cast<double>(rows) * state.iterations(),
                                                benchmark::Counter::kIsRate);
}
BENCHMARK(BM_lineCountFloor)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
