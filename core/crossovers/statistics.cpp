#include "crossovers/statistics.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <ostream>

#include "common/atomic_file.hpp"
#include "common/format.hpp"
#include "common/json_text.hpp"
#include "common/statistics.hpp"
#include "common/time.hpp"

namespace auvmag::crossovers {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double mean(const std::vector<double>& d) {
  if (d.empty()) return kNaN;
  double s = 0;
  for (double v : d) s += v;
  return s / static_cast<double>(d.size());
}

}  // namespace

CrossoverSummary summarize(const CrossoverResult& result) {
  std::vector<double> d;
  d.reserve(result.crossings.size());
  double max_abs = kNaN;
  for (const Crossing& x : result.crossings) {
    d.push_back(x.difference());
    max_abs = std::isnan(max_abs) ? std::abs(d.back()) : std::max(max_abs, std::abs(d.back()));
  }
  CrossoverSummary s;
  s.field = result.field;
  s.count = d.size();
  s.std_nT = sampleStd(d);
  s.max_abs_nT = max_abs;
  s.mean_nT = mean(d);
  s.skipped_nan = result.skipped_nan;
  return s;
}

std::vector<ProfileCrossoverStats> perProfile(const CrossoverResult& result) {
  std::vector<std::vector<double>> seen(result.line_names.size());
  for (const Crossing& x : result.crossings) {
    seen[static_cast<std::size_t>(x.line_a)].push_back(x.difference());
    seen[static_cast<std::size_t>(x.line_b)].push_back(-x.difference());
  }
  std::vector<ProfileCrossoverStats> out;
  for (std::size_t k = 0; k < seen.size(); ++k) {
    const std::vector<double>& d = seen[k];
    if (d.empty()) continue;
    double ss = 0;
    for (double v : d) ss += v * v;
    out.push_back({result.line_names[k], d.size(), mean(d), sampleStd(d),
                   std::sqrt(ss / static_cast<double>(d.size()))});
  }
  return out;
}

void writeCrossoversCsv(const std::string& path, const CrossoverResult& result) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "time_a,time_b,line_a,line_b,lat,lon,value_a,value_b,difference\n";
    for (const Crossing& x : result.crossings) {
      char nums[160];
      // 1e-9° ≈ 0.1 mm; nT to 1e-6 keeps the exact differences of synthetic data.
      std::snprintf(nums, sizeof nums, "%.9f,%.9f,%.6f,%.6f,%.6f", x.lat_deg, x.lon_deg, x.value_a,
                    x.value_b, x.difference());
      out << formatIsoTime(x.time_a_s, 6) << ',' << formatIsoTime(x.time_b_s, 6) << ','
          << result.line_names[static_cast<std::size_t>(x.line_a)] << ','
          << result.line_names[static_cast<std::size_t>(x.line_b)] << ',' << nums << '\n';
    }
  });
}

namespace {

nlohmann::ordered_json summaryJson(const CrossoverSummary& s) {
  nlohmann::ordered_json j;
  j["field"] = s.field;
  j["count"] = s.count;
  j["std_nT"] = jsonNumber<nlohmann::ordered_json>(s.std_nT);
  j["max_abs_nT"] = jsonNumber<nlohmann::ordered_json>(s.max_abs_nT);
  j["mean_nT"] = jsonNumber<nlohmann::ordered_json>(s.mean_nT);
  j["skipped_nan"] = s.skipped_nan;
  return j;
}

}  // namespace

void writeSummaryJson(const std::string& path, const CrossoverSummary& s) {
  const std::string text = summaryJson(s).dump(2) + "\n";
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

std::string summariesJsonText(const std::vector<CrossoverSummary>& summaries) {
  nlohmann::ordered_json list = nlohmann::ordered_json::array();
  for (const auto& s : summaries) list.push_back(summaryJson(s));
  return list.dump(2) + "\n";
}

void writePerProfileCsv(const std::string& path, const std::vector<ProfileCrossoverStats>& stats) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out << "line,n,mean_nT,std_nT,rms_nT\n";
    for (const auto& p : stats) {
      out << p.line << ',' << p.n << ',' << formatFixed(p.mean_nT, 6) << ','
          << formatFixed(p.std_nT, 6) << ',' << formatFixed(p.rms_nT, 6) << '\n';
    }
  });
}

}  // namespace auvmag::crossovers
