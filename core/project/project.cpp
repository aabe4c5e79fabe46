#include "project/project.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "calibration/fom_detect.hpp"
#include "calibration/fom_quality.hpp"
#include "calibration/params_json.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/progress.hpp"
#include "common/text_position.hpp"
#include "crossovers/crossovers.hpp"
#include "export/geopackage.hpp"
#include "export/geotiff.hpp"
#include "gridding/interpolate.hpp"
#include "processing/iaga2002.hpp"
#include "processing/processed_csv.hpp"

namespace auvmag::project {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// A key's place in the text: its first quoted occurrence (the DOM keeps no positions).
[[noreturn]] void fail(const std::string& text, const std::string& file, const std::string& key,
                       const std::string& what) {
  const std::string leaf = key.substr(key.rfind('.') + 1);
  std::size_t line = 0, column = 0;
  const std::size_t at = text.find("\"" + leaf + "\"");
  if (at != std::string::npos) lineColumnAt(text, at, line, column);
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
      fail(text_, file_, join(parent, key),
           "must be between " + trim(min) + " and " + trim(max));
    }
    return v;
  }

  bool boolean(const json& o, const std::string& parent, const char* key, bool fallback) const {
    if (!o.contains(key)) return fallback;
    if (!o[key].is_boolean()) fail(text_, file_, join(parent, key), "expected true or false");
    return o[key].get<bool>();
  }

  std::vector<std::string> strings(const json& o, const std::string& parent, const char* key) const {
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

Project readProject(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the project file " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  const json j = parseJsonText<json>(text, path);
  const Reader r(text, path);
  r.onlyKeys(j, "", {"survey", "logs", "format", "max_gap_s", "strict", "targets", "calibration",
                     "processing", "crossovers", "grid", "outputs"});
  const fs::path base = fs::absolute(fs::path(path)).parent_path();

  Project p;
  p.path = path;
  for (const auto& log : r.strings(j, "", "logs")) p.logs.push_back(resolve(base, log));
  if (p.logs.empty()) r.bad("logs", "a project needs at least one dive log");
  p.read.format_file = resolve(base, r.string(j, "", "format", ""));
  p.read.max_gap_s = r.number(j, "", "max_gap_s", p.read.max_gap_s, 1e-6, 1e6);
  p.read.strict = r.boolean(j, "", "strict", false);
  p.targets = resolve(base, r.string(j, "", "targets", ""));

  const json empty = json::object();
  const json& survey = j.contains("survey") ? j["survey"] : empty;
  r.onlyKeys(survey, "survey", {"name", "client", "vehicle", "sensor"});
  p.survey = {r.string(survey, "survey", "name", ""), r.string(survey, "survey", "client", ""),
              r.string(survey, "survey", "vehicle", ""), r.string(survey, "survey", "sensor", "")};
  const json& cal = j.contains("calibration") ? j["calibration"] : empty;
  r.onlyKeys(cal, "calibration",
             {"foms", "unused_foms", "reference", "loss", "huber_nT", "strategy"});
  for (const auto& text_interval : r.strings(cal, "calibration", "unused_foms")) {
    try {
      p.unused_foms.push_back(calibration::parseInterval(text_interval));
    } catch (const Error& e) {
      r.bad("calibration.unused_foms", e.what());
    }
  }
  if (cal.contains("foms") && cal["foms"].is_string()) {
    if (cal["foms"].get<std::string>() != "detect") {
      r.bad("calibration.foms", "expected a list of \"START/END\" intervals or \"detect\"");
    }
    p.detect_foms = true;
  } else {
    for (const auto& text_interval : r.strings(cal, "calibration", "foms")) {
      try {
        p.foms.push_back(calibration::parseInterval(text_interval));
      } catch (const Error& e) {
        r.bad("calibration.foms", e.what());
      }
    }

  }
  const std::string reference = r.string(cal, "calibration", "reference", "igrf");
  if (reference != "igrf" && reference != "column") {
    r.bad("calibration.reference", "expected \"igrf\" or \"column\"");
  }
  p.reference = reference == "column" ? calibration::Reference::Column : calibration::Reference::Igrf;
  const std::string loss = r.string(cal, "calibration", "loss", "none");
  if (loss != "none" && loss != "huber") r.bad("calibration.loss", "expected \"none\" or \"huber\"");
  p.fit.loss = loss == "huber" ? calibration::RobustLoss::Huber : calibration::RobustLoss::None;
  p.fit.huber_scale_nT = r.number(cal, "calibration", "huber_nT", p.fit.huber_scale_nT, 1e-6, 1e6);
  try {
    p.strategy = calibration::parseStrategy(r.string(cal, "calibration", "strategy", "joint"));
  } catch (const Error& e) {
    r.bad("calibration.strategy", e.what());
  }

  const json& proc = j.contains("processing") ? j["processing"] : empty;
  r.onlyKeys(proc, "processing", {"lowpass_Hz", "order", "detect_profiles", "base_station"});
  p.process.filter.cutoff_Hz =
      r.number(proc, "processing", "lowpass_Hz", p.process.filter.cutoff_Hz, 1e-6, 1e3);
  p.process.filter.order =
      static_cast<int>(r.number(proc, "processing", "order", p.process.filter.order, 1, 10));
  p.process.detect_profiles = r.boolean(proc, "processing", "detect_profiles", false);
  p.base_station = resolve(base, r.string(proc, "processing", "base_station", ""));

  const json& xo = j.contains("crossovers") ? j["crossovers"] : empty;
  r.onlyKeys(xo, "crossovers", {"fields"});
  if (xo.contains("fields")) p.crossover_fields = r.strings(xo, "crossovers", "fields");

  const json& grid = j.contains("grid") ? j["grid"] : empty;
  r.onlyKeys(grid, "grid", {"field", "cell_m", "method", "max_distance_m"});
  p.grid_field = r.string(grid, "grid", "field", p.grid_field);
  p.cell_m = r.number(grid, "grid", "cell_m", p.cell_m, 0.01, 1e5);
  p.grid_method = r.string(grid, "grid", "method", p.grid_method);
  try {
    gridding::parseMethod(p.grid_method);
  } catch (const Error& e) {
    r.bad("grid.method", e.what());
  }
  p.max_distance_m = r.number(grid, "grid", "max_distance_m", 0.0, 0.0, 1e6);

  const json& out = j.contains("outputs") ? j["outputs"] : empty;
  r.onlyKeys(out, "outputs", {"dir", "params", "processed", "crossovers", "crossovers_summary",
                              "grid", "geopackage"});
  p.out_dir = resolve(base, r.string(out, "outputs", "dir", "out"));
  const fs::path dir(p.out_dir);
  auto product = [&](const char* key, const char* fallback) {
    const std::string name = r.string(out, "outputs", key, fallback);
    return name.empty() ? name : resolve(dir, name);
  };
  p.params_json = product("params", "params.json");
  p.processed_csv = product("processed", "processed.csv");
  p.crossovers_csv = product("crossovers", "crossovers.csv");
  p.crossovers_summary_json = product("crossovers_summary", "crossovers_summary.json");
  p.grid_tif = product("grid", "anomaly.tif");
  p.geopackage = product("geopackage", "survey.gpkg");
  return p;
}

namespace {

std::string relativeTo(const fs::path& base, const std::string& p) {
  if (p.empty()) return p;
  const fs::path relative = fs::path(p).lexically_relative(base);
  return relative.empty() ? p : relative.generic_string();
}

}  // namespace

std::vector<exporting::CrossoverRecord> crossoverRecords(const crossovers::CrossoverResult& r) {
  std::vector<exporting::CrossoverRecord> out;
  out.reserve(r.crossings.size());
  for (const auto& c : r.crossings) {
    out.push_back({c.time_a_s, c.time_b_s, r.line_names[c.line_a], r.line_names[c.line_b],
                   c.lat_deg, c.lon_deg, c.value_a, c.value_b, c.difference()});
  }
  return out;
}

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
  if (!p.read.format_file.empty()) j["format"] = rel(p.read.format_file);
  j["max_gap_s"] = p.read.max_gap_s;
  j["strict"] = p.read.strict;
  if (!p.targets.empty()) j["targets"] = rel(p.targets);

  ordered cal;
  if (p.detect_foms) {
    cal["foms"] = "detect";
  } else {
    cal["foms"] = ordered::array();
    for (const auto& f : p.foms) cal["foms"].push_back(calibration::formatInterval(f));
  }
  if (!p.unused_foms.empty()) {
    cal["unused_foms"] = ordered::array();
    for (const auto& f : p.unused_foms) cal["unused_foms"].push_back(calibration::formatInterval(f));
  }
  cal["reference"] = p.reference == calibration::Reference::Column ? "column" : "igrf";
  cal["loss"] = p.fit.loss == calibration::RobustLoss::Huber ? "huber" : "none";
  cal["huber_nT"] = p.fit.huber_scale_nT;
  cal["strategy"] = calibration::strategyName(p.strategy);
  j["calibration"] = cal;

  ordered proc;
  proc["lowpass_Hz"] = p.process.filter.cutoff_Hz;
  proc["order"] = p.process.filter.order;
  proc["detect_profiles"] = p.process.detect_profiles;
  if (!p.base_station.empty()) proc["base_station"] = rel(p.base_station);
  j["processing"] = proc;

  j["crossovers"]["fields"] = p.crossover_fields;
  j["grid"] = {{"field", p.grid_field},
               {"cell_m", p.cell_m},
               {"method", p.grid_method},
               {"max_distance_m", p.max_distance_m}};

  const fs::path out_dir = fs::absolute(p.out_dir.empty() ? base / "out" : fs::path(p.out_dir));
  ordered out;
  out["dir"] = relativeTo(base, out_dir.lexically_normal().string());
  const auto product = [&](const char* key, const std::string& path) {
    out[key] = path.empty() ? std::string() : relativeTo(out_dir, fs::absolute(path).lexically_normal().string());
  };
  product("params", p.params_json);
  product("processed", p.processed_csv);
  product("crossovers", p.crossovers_csv);
  product("crossovers_summary", p.crossovers_summary_json);
  product("grid", p.grid_tif);
  product("geopackage", p.geopackage);
  j["outputs"] = out;
  return j.dump(2) + "\n";
}

void writeProject(const Project& project, const std::string& project_path) {
  const std::string text = projectJsonText(project, project_path);
  writeFileAtomically(project_path, [&](std::ostream& out) { out << text; });
}

RunReport runProject(const Project& p, const Progress* progress) {
  RunReport report;
  std::error_code ec;
  fs::create_directories(p.out_dir, ec);
  if (ec) throw Error("cannot create the output folder " + p.out_dir + ": " + ec.message());

  const Progress read_progress = stageProgress(progress, 0.0, 0.25);
  io::DiveLog log = io::readDiveLog(p.logs, p.read, &read_progress);
  report.warnings = log.report.warnings;

  // Calibrate.
  if (progress) progress->update(0.25, "calibrating");
  if (p.foms.empty() && !p.detect_foms) {
    throw Error(p.path + ": calibration.foms names no manoeuvre: list the intervals "
                         "(\"START/END\", ISO 8601) or use \"detect\"");
  }
  report.foms = p.foms;
  if (p.detect_foms) {
    for (const auto& q : calibration::detectFoms(log)) report.foms.push_back(q.interval);
    if (report.foms.empty()) {
      throw Error(p.path + ": calibration.foms is \"detect\" but no manoeuvre was found in the "
                           "logs; name the intervals instead");
    }
  }
  std::vector<calibration::FitSamples> samples;
  std::vector<calibration::FomQuality> quality;
  for (const auto& interval : report.foms) {
    samples.push_back(calibration::extractSamples(log, interval, p.reference, p.fit.min_samples));
    quality.push_back(calibration::assessFom(log, interval));
  }
  report.calibration = calibration::calibrateFoms(samples, p.fit, p.strategy, progress);
  if (!report.calibration.final_fit.isSolutionUsable()) {
    throw Error("the calibration failed: " + report.calibration.final_fit.message);
  }
  const std::string params_text = calibration::paramsJsonText(
      report.calibration, report.foms, p.reference, log.report.files, &quality);
  if (!p.params_json.empty()) {
    writeFileAtomically(p.params_json, [&](std::ostream& o) { o << params_text; });
    report.written.push_back(p.params_json);
  }
  const calibration::CalibrationParams params =
      calibration::parseParamsJson(params_text, p.params_json.empty() ? "params" : p.params_json);

  // Process.
  processing::BaseStationSeries base;
  processing::ProcessOptions options = p.process;
  if (!p.base_station.empty()) {
    base = processing::readIaga2002(p.base_station);
    options.base_station = &base;
  }
  const Progress process_progress = stageProgress(progress, 0.35, 0.6);
  processing::ProcessResult processed =
      processing::processLog(log, params, options, &process_progress);
  report.processing = processed.report;
  report.warnings.insert(report.warnings.end(), processed.report.warnings.begin(),
                         processed.report.warnings.end());
  if (!p.processed_csv.empty()) {
    if (progress) progress->update(0.6, "writing processed.csv");
    processing::writeProcessedCsv(p.processed_csv, processed.survey);
    report.written.push_back(p.processed_csv);
  }

  // Crossovers, one table per field; the CSV and the GeoPackage layer are of the grid's field.
  if (progress) progress->update(0.65, "crossovers");
  crossovers::CrossoverResult grid_field_crossings;
  json summaries = json::array();
  for (const auto& field : p.crossover_fields) {
    crossovers::CrossoverResult result = crossovers::findCrossovers(processed.survey, field);
    CrossoverTable table{crossovers::summarize(result), crossovers::perProfile(result)};
    const auto& s = table.summary;
    summaries.push_back({{"field", field},
                         {"count", s.count},
                         {"std_nT", jsonNumber<json>(s.std_nT)},
                         {"max_abs_nT", jsonNumber<json>(s.max_abs_nT)},
                         {"mean_nT", jsonNumber<json>(s.mean_nT)}});
    report.crossovers.push_back(std::move(table));
    if (field == p.grid_field) grid_field_crossings = std::move(result);
  }
  if (grid_field_crossings.field.empty()) {
    grid_field_crossings = crossovers::findCrossovers(processed.survey, p.grid_field);
  }
  if (!p.crossovers_csv.empty()) {
    crossovers::writeCrossoversCsv(p.crossovers_csv, grid_field_crossings);
    report.written.push_back(p.crossovers_csv);
  }
  if (!p.crossovers_summary_json.empty()) {
    const std::string text = summaries.dump(2) + "\n";
    writeFileAtomically(p.crossovers_summary_json, [&](std::ostream& o) { o << text; });
    report.written.push_back(p.crossovers_summary_json);
  }

  // Grid and GIS products.
  gridding::GridOptions grid_options;
  grid_options.cell_m = p.cell_m;
  grid_options.method = gridding::parseMethod(p.grid_method);
  grid_options.max_distance_m = p.max_distance_m;
  const Progress grid_progress = stageProgress(progress, 0.7, 0.95);
  gridding::Grid grid =
      gridding::gridGeographic(processed.survey.lat_deg, processed.survey.lon_deg,
                               processed.survey.field(p.grid_field), grid_options, &grid_progress);
  report.grid_cols = grid.cols;
  report.grid_rows = grid.rows;
  report.grid_epsg = grid.epsg();
  if (!p.grid_tif.empty()) {
    exporting::GeoTiffOptions tiff;
    tiff.band_description = p.grid_field;
    exporting::writeGeoTiff(p.grid_tif, grid, tiff);
    report.written.push_back(p.grid_tif);
  }
  if (!p.geopackage.empty()) {
    if (progress) progress->update(0.95, "writing GeoPackage");
    const auto rows = crossoverRecords(grid_field_crossings);
    exporting::GeoPackageOptions gpkg;
    gpkg.epsg = grid.epsg();
    exporting::writeGeoPackage(p.geopackage, processed.survey, &rows, gpkg);
    report.written.push_back(p.geopackage);
  }
  if (progress) progress->update(1.0, "done");
  report.log = std::move(log);
  report.fom_samples = std::move(samples);
  report.fom_quality = std::move(quality);
  report.params_json_text = params_text;
  report.survey = std::move(processed.survey);
  report.grid = std::move(grid);
  return report;
}

}  // namespace auvmag::project
