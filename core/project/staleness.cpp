#include "project/staleness.hpp"

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/sha256.hpp"
#include "project/manifest.hpp"

namespace auvmag::project {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

std::string absolutePath(const std::string& path) {
  return fs::absolute(path).lexically_normal().string();
}

std::string digestOf(const std::string& path, const FileDigests& known) {
  if (path.empty()) return "";
  const auto it = known.find(absolutePath(path));
  return it != known.end() ? it->second : sha256FileHex(path);
}

std::string hashJson(const json& j) { return sha256Hex(j.dump()); }

// The settings as project.json writes them, so that a key added there is stamped too; paths
// are replaced by the contents they name, so a moved project keeps its products.
json ownParts(const Project& p, Step step, const FileDigests& known) {
  const json all = json::parse(projectJsonText(p, p.path.empty() ? "project.json" : p.path));
  json own;
  switch (step) {
    case Step::Calibration:
      own = all["calibration"];
      own.erase("unused_foms");  // kept for the analyst, never fitted
      own.erase("fom_ids");      // the workstation's names for the FoMs; run ignores them
      if (own.contains("params")) {
        own.erase("params");
        own["params_sha256"] = digestOf(p.calibration.params, known);
      }
      break;
    case Step::Processing:
      own = all["processing"];
      own.erase("base_station");
      own["base_station_sha256"] = digestOf(p.processing.base_station, known);
      // Written only when there is cleaning, so a project without it keeps its stamps.
      if (all.contains("cleaning")) own["cleaning"] = all["cleaning"];
      // anomaly_lev is a column of processed.csv; micro-levelling acts on the grid alone.
      if (all.contains("levelling")) {
        own["levelling"] = all["levelling"];
        own["levelling"].erase("micro");
      }
      break;
    case Step::Crossovers:
      own = all["crossovers"];
      // crossovers.csv holds the crossings of the gridded field.
      own["grid_field"] = all["grid"]["field"];
      break;
    case Step::Grid:
      own = all["grid"];
      if (all.contains("levelling")) own["micro_levelling"] = all["levelling"]["micro"];
      // Written only with ops, so a project without transforms keeps its stamps.
      if (all.contains("transforms")) own["transforms"] = all["transforms"];
      break;
    case Step::Targets:
      // Off, it makes nothing: its settings kept for later do not matter.
      own["enabled"] = p.target_detection.enabled;
      if (!p.target_detection.enabled) break;
      own = all["target_detection"];
      // targets.csv's known_target column; the grid is in the upstream stamp.
      // A known targets file gone is the run's error, not the stamp's.
      own["known_targets_sha256"] =
          fs::exists(p.targets) ? digestOf(p.targets, known) : std::string();
      own["grid_field"] = all["grid"]["field"];
      break;
  }
  return own;
}

std::string readStamp(const Project& p, const FileDigests& known) {
  json j;
  j["logs"] = json::array();
  for (const auto& log : p.logs) j["logs"].push_back(digestOf(log, known));
  j["format"] = digestOf(p.read.format, known);
  j["max_gap_s"] = p.read.max_gap_s;
  j["max_field_nT"] = p.read.max_field_nT;
  j["max_skipped_pct"] = p.read.max_skipped_pct;
  j["strict"] = p.read.strict;
  return hashJson(j);
}

Step parseStep(const std::string& name, const std::string& file) {
  for (Step s : kSteps)
    if (name == stepName(s)) return s;
  throw InputError(file, 0, 0, "unknown step \"" + name + "\" in \"steps\"");
}

}  // namespace

const char* stepName(Step step) {
  switch (step) {
    case Step::Calibration:
      return "calibration";
    case Step::Processing:
      return "processing";
    case Step::Crossovers:
      return "crossovers";
    case Step::Grid:
      return "grid";
    case Step::Targets:
      return "targets";
  }
  return "";
}

FileDigests hashInputFiles(const Project& p) {
  FileDigests digests;
  std::vector<std::string> files = p.logs;
  files.push_back(p.read.format);
  files.push_back(p.processing.base_station);
  for (const auto& f : files)
    if (!f.empty()) digests[absolutePath(f)] = sha256FileHex(f);
  return digests;
}

Step upstreamStep(Step step) {
  switch (step) {
    case Step::Calibration:
    case Step::Processing:
      return Step::Calibration;
    case Step::Crossovers:
    case Step::Grid:
      return Step::Processing;
    case Step::Targets:
      return Step::Grid;
  }
  return Step::Calibration;
}

const StepStamp& ProjectStamps::of(Step step) const {
  return steps.at(static_cast<std::size_t>(step));
}

ProjectStamps stampProject(const Project& p, const FileDigests& known) {
  ProjectStamps stamps;
  stamps.read_sha256 = readStamp(p, known);
  for (Step step : kSteps) {
    StepStamp s;
    s.step = step;
    s.own_sha256 = hashJson(ownParts(p, step, known));
    const std::string& upstream =
        step == Step::Calibration ? stamps.read_sha256 : stamps.of(upstreamStep(step)).sha256;
    s.sha256 = sha256Hex(upstream + s.own_sha256);
    stamps.steps.push_back(s);
  }
  return stamps;
}

std::vector<std::string> stepProducts(const Project& p, Step step) {
  std::vector<std::string> all;
  switch (step) {
    case Step::Calibration:
      all = {p.outputs.params};
      break;
    case Step::Processing:
      all = {p.outputs.processed};
      if (p.levelling.enabled) all.push_back(p.outputs.corrections);
      break;
    case Step::Crossovers:
      all = {p.outputs.crossovers, p.outputs.crossovers_summary};
      break;
    case Step::Grid:
      all = {p.outputs.grid, p.outputs.geopackage};
      for (const std::string& f : transformProducts(p)) all.push_back(f);
      break;
    case Step::Targets:
      // The targets layers go into the grid step's GeoPackage.
      if (p.target_detection.enabled) all = {p.outputs.targets};
      break;
  }
  std::vector<std::string> out;
  for (const auto& f : all)
    if (!f.empty()) out.push_back(f);
  return out;
}

std::vector<RecordedStep> readRecordedSteps(const Project& p) {
  const std::string path = manifestPath(p);
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::stringstream text;
  text << in.rdbuf();
  const nlohmann::json j = parseJsonText<nlohmann::json>(text.str(), path);
  if (!j.is_object() || j.value("status", "") != "complete" || !j.contains("steps")) return {};
  std::vector<RecordedStep> out;
  for (const auto& s : j["steps"]) {
    if (!s.is_object()) throw InputError(path, 0, 0, "\"steps\" must hold objects");
    RecordedStep r;
    r.step = parseStep(s.value("step", ""), path);
    r.read_sha256 = s.value("read_sha256", "");
    r.own_sha256 = s.value("own_sha256", "");
    r.sha256 = s.value("sha256", "");
    r.products = s.value("products", std::vector<std::string>{});
    out.push_back(r);
  }
  return out;
}

std::vector<StepStatus> assessProducts(const Project& p, const ProjectStamps& now,
                                       const std::vector<RecordedStep>& recorded) {
  std::vector<StepStatus> out;
  for (Step step : kSteps) {
    StepStatus status;
    status.step = step;
    status.products = stepProducts(p, step);
    const RecordedStep* rec = nullptr;
    for (const auto& r : recorded)
      if (r.step == step) rec = &r;
    const StepStamp& stamp = now.of(step);
    const bool upstream_current =
        step == Step::Calibration ||
        out[static_cast<std::size_t>(upstreamStep(step))].freshness == Freshness::Current;
    bool files_there = rec != nullptr;
    if (rec) {
      for (const auto& f : rec->products)
        files_there = files_there && fs::exists(fs::path(p.outputs.dir) / f);
    }
    if (!rec)
      status.freshness = Freshness::NotRecorded;
    else if (rec->read_sha256 != now.read_sha256)
      status.freshness = Freshness::InputsChanged;
    else if (rec->own_sha256 != stamp.own_sha256)
      status.freshness = Freshness::SettingsChanged;
    else if (!upstream_current || rec->sha256 != stamp.sha256)
      status.freshness = Freshness::UpstreamStale;
    else if (!files_there)
      status.freshness = Freshness::ProductMissing;
    else
      status.freshness = Freshness::Current;
    out.push_back(status);
  }
  return out;
}

}  // namespace auvmag::project
