#include "project/project.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numeric>
#include <set>
#include <sstream>

#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/text_position.hpp"
#include "gridding/interpolate.hpp"
#include "pipeline/transforms.hpp"
#include "project/cleaning_json.hpp"
#include "project/detection_json.hpp"

namespace auvmag::project {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A key's place in the text: its first quoted occurrence (the DOM keeps no positions).
void keyPlace(const std::string& text, const std::string& key, std::size_t& line,
              std::size_t& column) {
  const std::string leaf = key.substr(key.rfind('.') + 1);
  const std::size_t at = text.find("\"" + leaf + "\"");
  if (at != std::string::npos) lineColumnAt(text, at, line, column);
}

[[noreturn]] void fail(const std::string& text, const std::string& file, const std::string& key,
                       const std::string& what) {
  std::size_t line = 0, column = 0;
  keyPlace(text, key, line, column);
  throw InputError(file, line, column, "key \"" + key + "\": " + what);
}

class Reader {
 public:
  Reader(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  void onlyKeys(const json& object, const std::string& parent,
                std::initializer_list<const char*> allowed) const {
    if (!object.is_object()) fail(text_, file_, parent, "expected an object");
    const std::set<std::string> ok(allowed.begin(), allowed.end());
    for (const auto& item : object.items()) {
      if (!ok.count(item.key())) {
        std::string list;
        for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
        fail(text_, file_, join(parent, item.key()), "unknown key (expected one of: " + list + ")");
      }
    }
  }

  std::string string(const json& o, const std::string& parent, const char* key,
                     const std::string& fallback) const {
    if (!o.contains(key) || o[key].is_null()) return fallback;
    if (!o[key].is_string()) fail(text_, file_, join(parent, key), "expected a string");
    return o[key].get<std::string>();
  }

  double number(const json& o, const std::string& parent, const char* key, double fallback,
                double min, double max) const {
    if (!o.contains(key)) return fallback;
    if (!o[key].is_number()) fail(text_, file_, join(parent, key), "expected a number");
    const double v = o[key].get<double>();
    if (!(v >= min && v <= max)) {
      fail(text_, file_, join(parent, key), "must be between " + trim(min) + " and " + trim(max));
    }
    return v;
  }

  /// "file:line:column: key \"a.b\"", for a value only later work can refuse.
  std::string origin(const std::string& key) const {
    std::size_t line = 0, column = 0;
    keyPlace(text_, key, line, column);
    return formatLocation(file_, line, column) + ": key \"" + key + "\"";
  }

  bool boolean(const json& o, const std::string& parent, const char* key, bool fallback) const {
    if (!o.contains(key)) return fallback;
    if (!o[key].is_boolean()) fail(text_, file_, join(parent, key), "expected true or false");
    return o[key].get<bool>();
  }

  std::vector<std::string> strings(const json& o, const std::string& parent,
                                   const char* key) const {
    std::vector<std::string> out;
    if (!o.contains(key)) return out;
    if (!o[key].is_array()) fail(text_, file_, join(parent, key), "expected a list of strings");
    for (const auto& v : o[key]) {
      if (!v.is_string()) fail(text_, file_, join(parent, key), "expected a list of strings");
      out.push_back(v.get<std::string>());
    }
    return out;
  }

  [[noreturn]] void bad(const std::string& key, const std::string& what) const {
    fail(text_, file_, key, what);
  }

 private:
  static std::string join(const std::string& parent, const std::string& key) {
    return parent.empty() ? key : parent + "." + key;
  }
  static std::string trim(double v) {
    std::ostringstream s;
    s << v;
    return s.str();
  }

  const std::string& text_;
  const std::string& file_;
};

std::string resolve(const fs::path& base, const std::string& p) {
  if (p.empty()) return p;
  const fs::path path(p);
  return (path.is_absolute() ? path : base / path).lexically_normal().string();
}

}  // namespace

namespace {

const json& section(const json& j, const char* key) {
  static const json empty = json::object();
  return j.contains(key) ? j[key] : empty;
}

std::vector<calibration::TimeInterval> readIntervals(const Reader& r, const json& cal,
                                                     const char* key) {
  std::vector<calibration::TimeInterval> out;
  for (const auto& text_interval : r.strings(cal, "calibration", key)) {
    try {
      out.push_back(calibration::parseInterval(text_interval));
    } catch (const Error& e) {
      r.bad(std::string("calibration.") + key, e.what());
    }
  }
  return out;
}

constexpr int kMaxFomId = 1000000;

// Two intervals as project.json writes them: to the millisecond.
bool sameInterval(const calibration::TimeInterval& a, const calibration::TimeInterval& b) {
  return std::abs(a.start_s - b.start_s) < 5e-4 && std::abs(a.end_s - b.end_s) < 5e-4;
}

// FoMs without a number (0 in `ids`) are numbered on from the highest, in time order.
void numberOn(const std::vector<calibration::TimeInterval>& all, std::vector<int>& ids) {
  std::vector<std::size_t> order(all.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return all[a].start_s < all[b].start_s; });
  int next = 1 + std::max(0, ids.empty() ? 0 : *std::max_element(ids.begin(), ids.end()));
  for (std::size_t k : order)
    if (ids[k] == 0) ids[k] = next++;
}

// calibration.fom_ids numbers the listed FoMs. A FoM it does not name (every FoM of a file
// written before the key existed) is numbered on from the highest, in time order: an old
// project shows the numbers the workstation always gave it, 1, 2, … by start time.
void readFomIds(const Reader& r, const json& cal, Project& p) {
  std::vector<calibration::TimeInterval> all = p.calibration.foms;
  all.insert(all.end(), p.unused_foms.begin(), p.unused_foms.end());
  std::vector<int> ids(all.size(), 0);
  std::set<int> taken;
  const std::string key = "calibration.fom_ids";
  if (cal.contains("fom_ids")) {
    const json& given = cal["fom_ids"];
    if (!given.is_object()) r.bad(key, "expected an object of \"START/END\": FoM number");
    for (const auto& item : given.items()) {
      const std::string quoted = "\"" + item.key() + "\"";
      calibration::TimeInterval interval;
      try {
        interval = calibration::parseInterval(item.key());
      } catch (const Error& e) {
        r.bad(key, e.what());
      }
      const json& v = item.value();
      if (!v.is_number_integer() || v.get<long long>() < 1 || v.get<long long>() > kMaxFomId)
        r.bad(key, quoted + ": expected a whole number from 1 to " + std::to_string(kMaxFomId));
      const int id = v.get<int>();
      if (!taken.insert(id).second)
        r.bad(key, "FoM number " + std::to_string(id) + " is given twice");
      std::size_t k = 0;
      while (k < all.size() && (ids[k] != 0 || !sameInterval(all[k], interval))) ++k;
      if (k == all.size())
        r.bad(key, quoted + " is not one of calibration.foms or calibration.unused_foms");
      ids[k] = id;
    }
  }
  numberOn(all, ids);
  const auto used_end = ids.begin() + static_cast<std::ptrdiff_t>(p.calibration.foms.size());
  p.fom_ids.assign(ids.begin(), used_end);
  p.unused_fom_ids.assign(used_end, ids.end());
}

void readCalibration(const Reader& r, const json& j, const fs::path& base, Project& p) {
  const json& cal = section(j, "calibration");
  if (cal.contains("params")) {
    // Applied as it is: a fitting key beside it would be silently ignored.
    r.onlyKeys(cal, "calibration", {"params"});
    p.calibration.params = resolve(base, r.string(cal, "calibration", "params", ""));
    if (p.calibration.params.empty()) r.bad("calibration.params", "expected a params.json path");
    return;
  }
  r.onlyKeys(cal, "calibration",
             {"foms", "unused_foms", "fom_ids", "reference", "loss", "huber_nT", "strategy",
              "offset_limit_factor", "poor_noise_factor", "accept_failed"});
  p.unused_foms = readIntervals(r, cal, "unused_foms");
  if (cal.contains("foms") && cal["foms"].is_string()) {
    if (cal["foms"].get<std::string>() != "detect") {
      r.bad("calibration.foms", "expected a list of \"START/END\" intervals or \"detect\"");
    }
    p.calibration.detect_foms = true;
  } else {
    p.calibration.foms = readIntervals(r, cal, "foms");
  }
  readFomIds(r, cal, p);
  const std::string reference = r.string(cal, "calibration", "reference", "igrf");
  if (reference != "igrf" && reference != "column") {
    r.bad("calibration.reference", "expected \"igrf\" or \"column\"");
  }
  p.calibration.reference =
      reference == "column" ? calibration::Reference::Column : calibration::Reference::Igrf;
  const std::string loss = r.string(cal, "calibration", "loss", "none");
  if (loss != "none" && loss != "huber")
    r.bad("calibration.loss", "expected \"none\" or \"huber\"");
  p.calibration.fit.loss =
      loss == "huber" ? calibration::RobustLoss::Huber : calibration::RobustLoss::None;
  p.calibration.fit.huber_nT =
      r.number(cal, "calibration", "huber_nT", p.calibration.fit.huber_nT, 1e-6, 1e6);
  calibration::FitOptions& fit = p.calibration.fit;
  fit.offset_limit_factor =
      r.number(cal, "calibration", "offset_limit_factor", fit.offset_limit_factor, 1e-3, 1e3);
  fit.poor_noise_factor =
      r.number(cal, "calibration", "poor_noise_factor", fit.poor_noise_factor, 1e-3, 1e6);
  p.calibration.accept_failed = r.boolean(cal, "calibration", "accept_failed", false);
  try {
    p.calibration.strategy =
        calibration::parseStrategy(r.string(cal, "calibration", "strategy", "joint"));
  } catch (const Error& e) {
    r.bad("calibration.strategy", e.what());
  }
}

void readProcessing(const Reader& r, const json& j, const fs::path& base, Project& p) {
  const json& proc = section(j, "processing");
  r.onlyKeys(proc, "processing", {"lowpass_Hz", "order", "detect_profiles", "base_station"});
  processing::FilterOptions& filter = p.processing.options.filter;
  filter.lowpass_Hz = r.number(proc, "processing", "lowpass_Hz", filter.lowpass_Hz, 1e-6, 1e3);
  if (proc.contains("lowpass_Hz")) filter.lowpass_origin = r.origin("processing.lowpass_Hz");
  filter.order = static_cast<int>(r.number(proc, "processing", "order", filter.order, 1, 10));
  p.processing.options.detect_profiles = r.boolean(proc, "processing", "detect_profiles", false);
  p.processing.base_station = resolve(base, r.string(proc, "processing", "base_station", ""));

  const json& xo = section(j, "crossovers");
  r.onlyKeys(xo, "crossovers", {"fields"});
  if (xo.contains("fields")) p.crossovers.fields = r.strings(xo, "crossovers", "fields");
}

void readGrid(const Reader& r, const json& j, Project& p) {
  const json& grid = section(j, "grid");
  r.onlyKeys(grid, "grid", {"field", "cell_m", "method", "max_distance_m", "thinning"});
  gridding::GridOptions& g = p.grid.options;
  p.grid.field = r.string(grid, "grid", "field", p.grid.field);
  g.cell_m = r.number(grid, "grid", "cell_m", g.cell_m, 0.01, 1e5);
  try {
    g.method =
        gridding::parseMethod(r.string(grid, "grid", "method", gridding::methodName(g.method)));
  } catch (const Error& e) {
    r.bad("grid.method", e.what());
  }
  g.max_distance_m = r.number(grid, "grid", "max_distance_m", 0.0, 0.0, 1e6);
  try {
    g.thinning = gridding::parseThinning(
        r.string(grid, "grid", "thinning", gridding::thinningName(g.thinning)));
  } catch (const Error& e) {
    r.bad("grid.thinning", e.what());
  }
}

void readOutputs(const Reader& r, const json& j, const fs::path& base, Project& p) {
  const json& out = section(j, "outputs");
  r.onlyKeys(out, "outputs",
             {"dir", "params", "processed", "crossovers", "crossovers_summary", "grid",
              "geopackage", "corrections", "targets"});
  p.outputs.dir = resolve(base, r.string(out, "outputs", "dir", "out"));
  const fs::path dir(p.outputs.dir);
  const Project::Outputs standard = standardOutputs("");
  auto product = [&](const char* key, const std::string& fallback) {
    const std::string name = r.string(out, "outputs", key, fallback);
    return name.empty() ? name : resolve(dir, name);
  };
  p.outputs.params = product("params", standard.params);
  p.outputs.processed = product("processed", standard.processed);
  p.outputs.crossovers = product("crossovers", standard.crossovers);
  p.outputs.crossovers_summary = product("crossovers_summary", standard.crossovers_summary);
  p.outputs.grid = product("grid", standard.grid);
  p.outputs.geopackage = product("geopackage", standard.geopackage);
  p.outputs.corrections = product("corrections", standard.corrections);
  p.outputs.targets = product("targets", standard.targets);
}

void readLevelling(const Reader& r, const json& j, Project& p) {
  if (!j.contains("levelling")) return;
  const json& lev = section(j, "levelling");
  r.onlyKeys(lev, "levelling", {"model", "hold_profile", "micro"});
  p.levelling.enabled = true;
  try {
    p.levelling.options.model = levelling::parseModel(
        r.string(lev, "levelling", "model", levelling::modelName(levelling::LevelModel::Constant)));
  } catch (const Error& e) {
    r.bad("levelling.model", e.what());
  }
  p.levelling.options.hold_profile = r.string(lev, "levelling", "hold_profile", "");
  const json& micro = section(lev, "micro");
  r.onlyKeys(micro, "levelling.micro", {"enabled", "cutoff_across_m", "cutoff_along_m"});
  levelling::MicroLevelling& m = p.levelling.micro;
  m.enabled = r.boolean(micro, "levelling.micro", "enabled", false);
  m.cutoff_across_m =
      r.number(micro, "levelling.micro", "cutoff_across_m", m.cutoff_across_m, 0.01, 1e6);
  m.cutoff_along_m =
      r.number(micro, "levelling.micro", "cutoff_along_m", m.cutoff_along_m, 0.01, 1e6);
}

// Absent or an empty list: no transforms.
void readTransforms(const Reader& r, const json& j, Project& p) {
  const json& t = section(j, "transforms");
  r.onlyKeys(t, "transforms", {"ops"});
  for (const std::string& name : r.strings(t, "transforms", "ops")) {
    transforms::Transform op{};
    try {
      op = transforms::parseTransform(name);
    } catch (const Error& e) {
      r.bad("transforms.ops", e.what());
    }
    std::vector<transforms::Transform>& ops = p.transforms.ops;
    if (std::find(ops.begin(), ops.end(), op) != ops.end())
      r.bad("transforms.ops", "\"" + name + "\" is listed twice");
    ops.push_back(op);
  }
}

}  // namespace

Project::Outputs standardOutputs(const std::string& dir) {
  const auto in = [&](const char* name) {
    return dir.empty() ? std::string(name) : (fs::path(dir) / name).string();
  };
  return {dir,
          in("params.json"),
          in("processed.csv"),
          in("crossovers.csv"),
          in("crossovers_summary.json"),
          in("anomaly.tif"),
          in("survey.gpkg"),
          in("corrections.csv"),
          in("targets.csv")};
}

Project readProject(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the project file " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseProject(buffer.str(), path);
}

Project parseProject(const std::string& text, const std::string& path) {
  const json j = parseJsonText<json>(text, path);
  const Reader r(text, path);
  r.onlyKeys(j, "",
             {"survey", "logs", "format", "max_gap_s", "max_field_nT", "max_skipped_pct", "strict",
              "targets", "calibration", "processing", "cleaning", "crossovers", "levelling", "grid",
              "transforms", "target_detection", "outputs"});
  const fs::path base = fs::absolute(fs::path(path)).parent_path();

  Project p;
  p.path = path;
  for (const auto& log : r.strings(j, "", "logs")) p.logs.push_back(resolve(base, log));
  if (p.logs.empty()) r.bad("logs", "a project needs at least one dive log");
  p.read.format = resolve(base, r.string(j, "", "format", ""));
  p.read.max_gap_s = r.number(j, "", "max_gap_s", p.read.max_gap_s, 1e-6, 1e6);
  p.read.max_field_nT = r.number(j, "", "max_field_nT", p.read.max_field_nT, 1.0, 1e12);
  p.read.max_skipped_pct = r.number(j, "", "max_skipped_pct", p.read.max_skipped_pct, 0.0, 100.0);
  p.read.strict = r.boolean(j, "", "strict", false);
  p.targets = resolve(base, r.string(j, "", "targets", ""));

  const json& survey = section(j, "survey");
  r.onlyKeys(survey, "survey", {"name", "client", "vehicle", "sensor"});
  p.survey = {r.string(survey, "survey", "name", ""), r.string(survey, "survey", "client", ""),
              r.string(survey, "survey", "vehicle", ""), r.string(survey, "survey", "sensor", "")};
  readCalibration(r, j, base, p);
  readProcessing(r, j, base, p);
  if (j.contains("cleaning"))
    p.processing.options.cleaning = readCleaning(j["cleaning"], text, path, "cleaning");
  readLevelling(r, j, p);
  readGrid(r, j, p);
  readTransforms(r, j, p);
  if (j.contains("target_detection"))
    p.target_detection = readTargetDetection(j["target_detection"], text, path);
  readOutputs(r, j, base, p);
  return p;
}

namespace {

std::string relativeTo(const fs::path& base, const std::string& p) {
  if (p.empty()) return p;
  const fs::path relative = fs::path(p).lexically_relative(base);
  return relative.empty() ? p : relative.generic_string();
}

// calibration's keys of a fit (every key but params).
void fittingJson(const Project& p, nlohmann::ordered_json& cal) {
  using ordered = nlohmann::ordered_json;
  if (p.calibration.detect_foms) {
    cal["foms"] = "detect";
  } else {
    cal["foms"] = ordered::array();
    for (const auto& f : p.calibration.foms) cal["foms"].push_back(calibration::formatInterval(f));
  }
  if (!p.unused_foms.empty()) {
    cal["unused_foms"] = ordered::array();
    for (const auto& f : p.unused_foms)
      cal["unused_foms"].push_back(calibration::formatInterval(f));
  }
  std::vector<calibration::TimeInterval> all = p.calibration.foms;
  all.insert(all.end(), p.unused_foms.begin(), p.unused_foms.end());
  std::vector<int> ids(all.size(), 0);
  if (p.fom_ids.size() == p.calibration.foms.size() &&
      p.unused_fom_ids.size() == p.unused_foms.size()) {
    std::copy(p.fom_ids.begin(), p.fom_ids.end(), ids.begin());
    std::copy(p.unused_fom_ids.begin(), p.unused_fom_ids.end(),
              ids.begin() + static_cast<std::ptrdiff_t>(p.fom_ids.size()));
  }
  numberOn(all, ids);
  if (!all.empty()) {
    cal["fom_ids"] = ordered::object();
    for (std::size_t k = 0; k < all.size(); ++k)
      cal["fom_ids"][calibration::formatInterval(all[k])] = ids[k];
  }
  cal["reference"] = p.calibration.reference == calibration::Reference::Column ? "column" : "igrf";
  cal["loss"] = p.calibration.fit.loss == calibration::RobustLoss::Huber ? "huber" : "none";
  cal["huber_nT"] = p.calibration.fit.huber_nT;
  cal["strategy"] = calibration::strategyName(p.calibration.strategy);
  cal["offset_limit_factor"] = p.calibration.fit.offset_limit_factor;
  cal["poor_noise_factor"] = p.calibration.fit.poor_noise_factor;
  if (p.calibration.accept_failed) cal["accept_failed"] = true;
}

}  // namespace

std::string projectJsonText(const Project& p, const std::string& project_path) {
  const fs::path base = fs::absolute(fs::path(project_path)).parent_path();
  const auto rel = [&](const std::string& path) {
    return path.empty() ? path : relativeTo(base, fs::absolute(path).lexically_normal().string());
  };
  using ordered = nlohmann::ordered_json;
  ordered j;
  if (!p.survey.empty()) {
    j["survey"] = {{"name", p.survey.name},
                   {"client", p.survey.client},
                   {"vehicle", p.survey.vehicle},
                   {"sensor", p.survey.sensor}};
  }
  j["logs"] = ordered::array();
  for (const auto& log : p.logs) j["logs"].push_back(rel(log));
  if (!p.read.format.empty()) j["format"] = rel(p.read.format);
  j["max_gap_s"] = p.read.max_gap_s;
  j["max_field_nT"] = p.read.max_field_nT;
  j["max_skipped_pct"] = p.read.max_skipped_pct;
  j["strict"] = p.read.strict;
  if (!p.targets.empty()) j["targets"] = rel(p.targets);

  ordered cal;
  if (!p.calibration.params.empty()) {
    cal["params"] = rel(p.calibration.params);
  } else {
    fittingJson(p, cal);
  }
  j["calibration"] = cal;

  ordered proc;
  proc["lowpass_Hz"] = p.processing.options.filter.lowpass_Hz;
  proc["order"] = p.processing.options.filter.order;
  proc["detect_profiles"] = p.processing.options.detect_profiles;
  if (!p.processing.base_station.empty()) proc["base_station"] = rel(p.processing.base_station);
  j["processing"] = proc;
  const cleaning::CleaningSettings& clean = p.processing.options.cleaning;
  if (!clean.empty() || !clean.kept_spikes_s.empty()) j["cleaning"] = cleaningJson(clean);

  j["crossovers"]["fields"] = p.crossovers.fields;
  if (p.levelling.enabled) {
    const levelling::MicroLevelling& m = p.levelling.micro;
    j["levelling"] = {{"model", levelling::modelName(p.levelling.options.model)},
                      {"hold_profile", p.levelling.options.hold_profile},
                      {"micro",
                       {{"enabled", m.enabled},
                        {"cutoff_across_m", m.cutoff_across_m},
                        {"cutoff_along_m", m.cutoff_along_m}}}};
  }
  j["grid"] = {{"field", p.grid.field},
               {"cell_m", p.grid.options.cell_m},
               {"method", gridding::methodName(p.grid.options.method)},
               {"max_distance_m", p.grid.options.max_distance_m},
               {"thinning", gridding::thinningName(p.grid.options.thinning)}};
  for (transforms::Transform op : p.transforms.ops)
    j["transforms"]["ops"].push_back(transforms::transformName(op));
  if (writesTargetDetection(p.target_detection))
    j["target_detection"] = targetDetectionJson(p.target_detection);

  const fs::path out_dir =
      fs::absolute(p.outputs.dir.empty() ? base / "out" : fs::path(p.outputs.dir));
  ordered out;
  out["dir"] = relativeTo(base, out_dir.lexically_normal().string());
  const auto product = [&](const char* key, const std::string& path) {
    out[key] = path.empty() ? std::string()
                            : relativeTo(out_dir, fs::absolute(path).lexically_normal().string());
  };
  product("params", p.outputs.params);
  product("processed", p.outputs.processed);
  product("crossovers", p.outputs.crossovers);
  product("crossovers_summary", p.outputs.crossovers_summary);
  product("grid", p.outputs.grid);
  product("geopackage", p.outputs.geopackage);
  product("corrections", p.outputs.corrections);
  product("targets", p.outputs.targets);
  j["outputs"] = out;
  return j.dump(2) + "\n";
}

void writeProject(const Project& project, const std::string& project_path) {
  const std::string text = projectJsonText(project, project_path);
  writeFileAtomically(project_path, [&](std::ostream& out) { out << text; });
}

std::vector<NamedPath> projectInputs(const Project& p) {
  std::vector<NamedPath> in{{p.path, "the project file"}};
  for (std::size_t i = 0; i < p.logs.size(); ++i) {
    in.push_back({p.logs[i], "logs[" + std::to_string(i) + "]"});
  }
  in.push_back({p.read.format, "format"});
  in.push_back({p.processing.base_station, "processing.base_station"});
  in.push_back({p.targets, "targets"});
  in.push_back({p.calibration.params, "calibration.params"});
  return in;
}

std::vector<NamedPath> projectOutputs(const Project& p) {
  const Project::Outputs& o = p.outputs;
  std::vector<NamedPath> out{
      {o.params, "outputs.params"},
      {o.processed, "outputs.processed"},
      {o.crossovers, "outputs.crossovers"},
      {o.crossovers_summary, "outputs.crossovers_summary"},
      {o.grid, "outputs.grid"},
      {o.geopackage, "outputs.geopackage"},
      {o.corrections, "outputs.corrections"},
      {o.targets, "outputs.targets"},
      {(std::filesystem::path(o.dir) / "run.json").string(), "run.json in outputs.dir"}};
  for (const std::string& path : transformProducts(p))
    out.push_back({path, "transforms.ops (beside outputs.grid)"});
  return out;
}

std::vector<std::string> transformProducts(const Project& p) {
  std::vector<std::string> out;
  if (p.outputs.grid.empty()) return out;
  for (transforms::Transform op : p.transforms.ops)
    out.push_back(pipeline::transformPath(p.outputs.grid, op));
  return out;
}

}  // namespace auvmag::project
