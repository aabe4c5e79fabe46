#include "project/campaign_status.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/json_text.hpp"
#include "project/manifest.hpp"

namespace auvmag::project {
namespace {

namespace fs = std::filesystem;

// The text of a file, or nullopt when there is none (a dive not run yet).
std::optional<std::string> optionalText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

double numberOrNaN(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>()
                                          : std::numeric_limits<double>::quiet_NaN();
}

crossovers::CrossoverSummary summaryOf(const nlohmann::json& j, const std::string& path) {
  if (!j.is_object()) throw InputError(path, 0, 0, "each summary must be an object");
  crossovers::CrossoverSummary s;
  s.field = j.value("field", "");
  s.count = j.value("count", std::size_t{0});
  s.std_nT = numberOrNaN(j, "std_nT");
  s.max_abs_nT = numberOrNaN(j, "max_abs_nT");
  s.mean_nT = numberOrNaN(j, "mean_nT");
  return s;
}

void addProblem(DiveProductStatus& status, const std::string& problem) {
  status.problem += (status.problem.empty() ? "" : "; ") + problem;
}

// A crossovers_summary.json's list (none when there is no file).
std::vector<crossovers::CrossoverSummary> readSummaries(const std::string& path) {
  const auto text = path.empty() ? std::nullopt : optionalText(path);
  if (!text) return {};
  const nlohmann::json j = parseJsonText<nlohmann::json>(*text, path);
  if (!j.is_array()) throw InputError(path, 0, 0, "crossovers_summary.json must hold a list");
  std::vector<crossovers::CrossoverSummary> out;
  for (const auto& entry : j) out.push_back(summaryOf(entry, path));
  return out;
}

}  // namespace

DiveProductStatus readDiveProductStatus(const Dive& dive) {
  DiveProductStatus status;
  const Project& p = dive.project;
  const std::string manifest = manifestPath(p);
  try {
    if (const auto text = optionalText(manifest)) {
      const nlohmann::json j = parseJsonText<nlohmann::json>(*text, manifest);
      if (!j.is_object()) throw InputError(manifest, 0, 0, "run.json must hold an object");
      status.run_status = j.value("status", "");
      status.run_error = j.value("error", "");
    }
  } catch (const Error& e) {
    addProblem(status, e.what());
  }
  if (p.outputs.params.empty() || !fs::exists(p.outputs.params)) return status;
  try {
    const calibration::CalibrationParams params = calibration::readParamsJson(p.outputs.params);
    if (params.has_quality) status.quality = params.quality;
    status.foms = params.foms;
    if (!params.foms.empty()) status.mean_fom_std_raw_nT = status.mean_fom_std_cal_nT = 0;
    for (const calibration::FomRecord& f : params.foms) {
      status.mean_fom_std_raw_nT += f.std_raw_nT / static_cast<double>(params.foms.size());
      status.mean_fom_std_cal_nT += f.std_cal_nT / static_cast<double>(params.foms.size());
    }
  } catch (const Error& e) {
    addProblem(status, e.what());
  }
  try {
    for (const crossovers::CrossoverSummary& s : readSummaries(p.outputs.crossovers_summary))
      if (s.field == p.grid.field) status.crossovers = s;
  } catch (const Error& e) {
    addProblem(status, e.what());
  }
  return status;
}

std::vector<CampaignCrossoverTable> readMergeCrossoverTables(const Campaign& campaign) {
  const std::string& path = campaign.outputs.crossovers_summary;
  const auto text = path.empty() ? std::nullopt : optionalText(path);
  if (!text) return {};
  const nlohmann::json j = parseJsonText<nlohmann::json>(*text, path);
  if (!j.is_array()) throw InputError(path, 0, 0, "crossovers_summary.json must hold a list");
  std::vector<CampaignCrossoverTable> out;
  for (const auto& entry : j) {
    CampaignCrossoverTable t;
    t.all = summaryOf(entry, path);
    t.field = t.all.field;
    if (entry.contains("intra_dive")) t.intra_dive = summaryOf(entry["intra_dive"], path);
    if (entry.contains("inter_dive")) t.inter_dive = summaryOf(entry["inter_dive"], path);
    t.intra_dive.field = t.inter_dive.field = t.field;
    out.push_back(t);
  }
  return out;
}

}  // namespace auvmag::project
