// A processed dive of `auvmag simulate` gridded with each thinning: the grid's time and its
// error against the simulator's truth (truth.csv's anomaly_nT, row for row with processed.csv)
// at every sample whose four surrounding cell centres have a value (bilinear between them),
// about the mean difference: processing leaves the anomaly a constant off the truth (the
// main field's and calibration's level), the same for every grid.
//   bench_grid_truth PROCESSED.csv TRUTH.csv [CELL_M=1.5] [none|block-median ...]

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "gridding/interpolate.hpp"
#include "gridding/utm.hpp"
#include "processing/processed_csv.hpp"

using namespace auvmag;

namespace {

std::vector<double> truthAnomaly(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<double> anomaly;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::string cell;
    for (int k = 0; k < 4 && std::getline(row, cell, ','); ++k) {
    }
    anomaly.push_back(std::stod(cell));  // time, f_true_nT, igrf_f_nT, anomaly_nT
  }
  return anomaly;
}

/// The grid bilinearly at (e, n) between the four cell centres around it; NaN if one has none.
double bilinear(const gridding::Grid& g, double e, double n) {
  const double fx = (e - g.west_m) / g.cell_m - 0.5, fy = (g.north_m - n) / g.cell_m - 0.5;
  const int c = static_cast<int>(std::floor(fx)), r = static_cast<int>(std::floor(fy));
  if (c < 0 || r < 0 || c + 1 >= g.cols || r + 1 >= g.rows) return NAN;
  const double tx = fx - c, ty = fy - r;
  return (1 - ty) * ((1 - tx) * g.at(c, r) + tx * g.at(c + 1, r)) +
         ty * ((1 - tx) * g.at(c, r + 1) + tx * g.at(c + 1, r + 1));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s PROCESSED.csv TRUTH.csv [CELL_M] [THINNING...]\n", argv[0]);
    return 2;
  }
  const processing::ProcessedSurvey survey = processing::readProcessedCsv(argv[1]);
  const std::vector<double> truth = truthAnomaly(argv[2]);
  if (truth.size() != survey.size()) {
    std::fprintf(stderr, "%zu truth rows for %zu samples\n", truth.size(), survey.size());
    return 1;
  }
  gridding::GridOptions o;
  o.cell_m = argc > 3 ? std::atof(argv[3]) : 1.5;
  std::vector<std::string> thinnings(argv + std::min(argc, 4), argv + argc);
  if (thinnings.empty()) thinnings = {"none", "block-median"};
  const gridding::UtmZone zone = gridding::surveyZone(survey.lat_deg, survey.lon_deg);
  std::vector<double> east_m, north_m;
  gridding::toUtm(zone, survey.lat_deg, survey.lon_deg, east_m, north_m);
  const std::vector<double>& anomaly = survey.field("anomaly");
  for (const std::string& word : thinnings) {
    o.thinning = gridding::parseThinning(word);
    const auto t0 = std::chrono::steady_clock::now();
    const gridding::Grid g = gridding::gridPoints(east_m, north_m, anomaly, o);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<double> errors;
    for (std::size_t i = 0; i < survey.size(); ++i) {
      if (!std::isfinite(anomaly[i])) continue;
      const double v = bilinear(g, east_m[i], north_m[i]);
      if (std::isfinite(v)) errors.push_back(v - truth[i]);
    }
    double mean = 0;
    for (double e : errors) mean += e / static_cast<double>(errors.size());
    double sum2 = 0;
    for (double& e : errors) {
      e = std::abs(e - mean);
      sum2 += e * e;
    }
    std::sort(errors.begin(), errors.end());
    std::printf(
        "%-13s grid %7.2f s  %zu cells filled  error vs truth at %zu samples, about its mean "
        "%.3f nT: rms %.4f nT, median %.4f, p99 %.4f, max %.3f\n",
        word.c_str(), seconds, gridding::filledCells(g), errors.size(), mean,
        std::sqrt(sum2 / static_cast<double>(errors.size())), errors[errors.size() / 2],
        errors[errors.size() * 99 / 100], errors.back());
  }
  return 0;
}
