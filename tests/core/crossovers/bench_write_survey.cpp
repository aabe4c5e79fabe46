// Writes the crossover benchmark's survey (bench_survey.hpp) for bench_vs_x2sys.sh:
//   DIR/processed.csv      docs/spec.md §4 layout, for `auvmag crossovers`
//   DIR/tracks/<line>.xo   one profile per file, "time x y z" (s from the survey start, UTM
//                          zone 31 metres, nT), for GMT's x2sys_cross
// Usage: bench_crossovers_write_survey DIR [LINES [TIES]]
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "bench_survey.hpp"
#include "common/time.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s DIR [LINES [TIES]]\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  auvmag::bench::BenchSurveyPlan plan;
  if (argc > 2) plan.lines = std::atoi(argv[2]);
  if (argc > 3) plan.ties = std::atoi(argv[3]);
  const auvmag::bench::BenchSurvey b = auvmag::bench::makeBenchSurvey(plan);
  const auto& s = b.survey;
  std::filesystem::create_directories(dir + "/tracks");

  // processed.csv carries times to the millisecond: both tools get the same rounded times.
  const double t0 = s.time_s.front();
  auto msRounded = [&](std::size_t i) { return std::round((s.time_s[i] - t0) * 1000) / 1000; };
  std::FILE* csv = std::fopen((dir + "/processed.csv").c_str(), "w");
  if (!csv) return 1;
  std::fprintf(csv, "time,lat,lon,depth,line,tmi_raw,tmi_cal,tmi_filt,igrf_f,anomaly\n");
  std::FILE* track = nullptr;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::string& name = s.line_names[static_cast<std::size_t>(s.line[i])];
    if (i == 0 || s.line[i] != s.line[i - 1]) {
      if (track) std::fclose(track);
      track = std::fopen((dir + "/tracks/" + name + ".xo").c_str(), "w");
      if (!track) return 1;
    }
    const double a = s.fields[0][i];
    std::fprintf(csv, "%s,%.10f,%.10f,%.2f,%s,%.6f,%.6f,%.6f,%.6f,%.6f\n",
                 auvmag::formatIsoTime(t0 + msRounded(i), 3).c_str(), s.lat_deg[i], s.lon_deg[i],
                 s.depth_m[i], name.c_str(), 48000 + a, 48000 + a, 48000 + a, 48000.0, a);
    std::fprintf(track, "%.3f %.4f %.4f %.6f\n", msRounded(i), b.x_m[i], b.y_m[i], a);
  }
  if (track) std::fclose(track);
  std::fclose(csv);
  std::printf("%zu samples, %zu profiles\n", s.size(), s.line_names.size());
  return 0;
}
