#include "run_campaign.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "calibration/params_json.hpp"
#include "common/error.hpp"
#include "common/format.hpp"
#include "project/campaign.hpp"
#include "terminal_progress.hpp"

namespace auvmag::cli {
namespace {

const char* sourceName(const project::Dive& d) {
  switch (d.calibration_source) {
    case project::CalibrationSource::FromDive:
      return "from dive";
    case project::CalibrationSource::Params:
      return "params.json";
    case project::CalibrationSource::Own:
      break;
  }
  return "own FoMs";
}

std::string sourceText(const project::Dive& d) {
  if (d.calibration_source == project::CalibrationSource::FromDive)
    return std::string(sourceName(d)) + " " + d.calibration_dive;
  return sourceName(d);
}

// The dive's crossover STD of its gridded field, from its crossovers_summary.json.
double diveCrossoverStd_nT(const project::Project& p) {
  std::ifstream in(p.outputs.crossovers_summary);
  if (!in) return NAN;
  try {
    for (const auto& s : nlohmann::json::parse(in))
      if (s.value("field", "") == p.grid.field && s["std_nT"].is_number())
        return s["std_nT"].get<double>();
  } catch (const nlohmann::json::exception&) {
  }
  return NAN;
}

// The paper's Table 1 per dive: the FoMs of the params.json each dive applied, mean STD of
// the field against the reference before and after.
void printDiveTable(const project::Campaign& c, const project::MergeReport& m) {
  std::printf("\nDives\n %-12s %10s  %-16s %5s  %-22s %s\n", "dive", "samples", "calibration",
              "FoMs", "FoM STD raw -> cal (nT)", "crossover STD (nT)");
  for (std::size_t i = 0; i < c.dives.size(); ++i) {
    const project::Project& p = c.dives[i].project;
    const calibration::CalibrationParams params = calibration::readParamsJson(p.outputs.params);
    double raw = 0, cal = 0;
    for (const calibration::FomRecord& f : params.foms) {
      raw += f.std_raw_nT / double(params.foms.size());
      cal += f.std_cal_nT / double(params.foms.size());
    }
    const std::string stds = formatFixed(raw, 2, "-") + " -> " + formatFixed(cal, 2, "-");
    std::printf(" %-12s %10zu  %-16s %5zu  %-22s %s (%s)\n", c.dives[i].name.c_str(),
                i < m.dive_samples.size() ? m.dive_samples[i] : 0, sourceText(c.dives[i]).c_str(),
                params.foms.size(), stds.c_str(),
                formatFixed(diveCrossoverStd_nT(p), 2, "-").c_str(), p.grid.field.c_str());
  }
}

void printSummaryRow(const char* part, const crossovers::CrossoverSummary& s) {
  std::printf(" %-11s %-6s %7zu %10s %12s %10s\n", s.field.c_str(), part, s.count,
              formatFixed(s.std_nT, 2, "-").c_str(), formatFixed(s.max_abs_nT, 2, "-").c_str(),
              formatFixed(s.mean_nT, 2, "-").c_str());
}

// The paper's Table 2 over the campaign, each field's crossings also split by dive.
void printCampaignTable(const project::MergeReport& m) {
  std::printf("\nCampaign crossovers (Oehler et al. 2024 Table 2 style)\n");
  std::printf(" %-11s %-6s %7s %10s %12s %10s\n", "field", "pairs", "count", "STD (nT)",
              "max |d| (nT)", "mean (nT)");
  for (const project::CampaignCrossoverTable& t : m.split) {
    printSummaryRow("all", t.all);
    printSummaryRow("intra", t.intra_dive);
    printSummaryRow("inter", t.inter_dive);
  }
  if (m.levelling)
    std::printf("levelled across the campaign: %zu profiles\n",
                m.levelling->result.corrections.size());
  std::printf("\nmosaic %d x %d cells of %.2f m, EPSG:%d\n", m.mosaic.cols, m.mosaic.rows,
              m.mosaic.cell_m, m.mosaic.epsg());
}

void printMerge(const project::Campaign& c, const project::MergeReport& m) {
  for (const auto& w : m.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  printDiveTable(c, m);
  printCampaignTable(m);
  for (const auto& f : m.written) std::printf("wrote %s\n", f.c_str());
}

}  // namespace

void runCampaignFile(
    const std::string& path, const CampaignOptions& o, bool quiet,
    const std::function<void(const project::Project&, const project::RunReport&)>& print_dive) {
  if (!o.dive.empty() && o.merge) throw UsageError("give --dive or --merge, not both");
  const project::Campaign c = project::readCampaign(path);
  if (o.list_dives) {
    for (const project::Dive& d : c.dives) std::printf("%s\n", d.name.c_str());
    return;
  }
  TerminalProgress bar(quiet);
  if (!o.dive.empty()) {
    const std::size_t i = project::resolveDive(c, o.dive);
    const project::RunReport r = project::runDive(c, i, &bar.progress());
    bar.finish();
    std::printf("dive %s (%zu of %zu), calibration: %s\n", c.dives[i].name.c_str(), i + 1,
                c.dives.size(), sourceText(c.dives[i]).c_str());
    print_dive(c.dives[i].project, r);
    return;
  }
  if (o.merge) {
    const project::MergeReport m = project::mergeCampaign(c, &bar.progress());
    bar.finish();
    printMerge(c, m);
    return;
  }
  const project::CampaignReport r = project::runCampaign(c, o.threads, &bar.progress());
  bar.finish();
  for (std::size_t i = 0; i < r.dives.size(); ++i)
    for (const auto& w : r.dives[i].warnings)
      std::fprintf(stderr, "warning: %s: %s\n", c.dives[i].name.c_str(), w.c_str());
  printMerge(c, r.merge);
}

}  // namespace auvmag::cli
