#include "calibration/params_json.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calibration/olsen9_units.hpp"
#include "common/atomic_file.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/time.hpp"
#include "common/units.hpp"

namespace auvmag::calibration {
namespace {

// Insertion order, so the docs/spec.md §3 keys come first as a reader expects them.
using json = nlohmann::ordered_json;
json paramsObject(const FitResult& fit) {
  json j = displayJson<json>(fit.params);
  j["sigma"] = displayJson<json>(fit.sigma);
  return j;
}

json statsObject(const TimeInterval& interval, const ResidualStats& st, std::size_t skipped) {
  return {{"start", formatIsoTime(interval.start_s, 3)},
          {"end", formatIsoTime(interval.end_s, 3)},
          {"samples", st.samples},
          {"skipped_nan", skipped},
          {"std_raw_nT", jsonNumber<json>(st.std_raw_nT)},
          {"std_cal_nT", jsonNumber<json>(st.std_cal_nT)},
          {"p2p_raw_nT", jsonNumber<json>(st.p2p_raw_nT)},
          {"p2p_cal_nT", jsonNumber<json>(st.p2p_cal_nT)},
          {"heading_effect_raw_nT", jsonNumber<json>(st.heading_effect_raw_nT)},
          {"heading_effect_cal_nT", jsonNumber<json>(st.heading_effect_cal_nT)},
          {"heading_effect_removed_pct", jsonNumber<json>(st.heading_effect_removed_pct)}};
}

json solverObject(const FitResult& fit) {
  return {{"termination", toString(fit.termination)},
          {"message", fit.message},
          {"iterations", fit.iterations},
          {"usable", fit.isSolutionUsable()},
          {"brief_report", fit.briefReport()},
          {"samples", fit.samples},
          {"skipped_nan", fit.skipped_nan},
          {"residual_std_nT", jsonNumber<json>(fit.residual_std_nT)},
          {"initial_cost", jsonNumber<json>(fit.initial_cost)},
          {"final_cost", jsonNumber<json>(fit.final_cost)}};
}

json observabilityObject(const Observability& o) {
  json held = json::array();
  for (int k = 0; k < 9; ++k) {
    if (o.held[k]) held.push_back(Olsen9::kNames[k]);
  }
  json sv = json::array(), cs = json::array();
  for (double v : o.relative_singular_values) sv.push_back(jsonNumber<json>(v));
  for (double v : o.combination_sigma) cs.push_back(jsonNumber<json>(v));
  json scale = json::array();
  for (double v : Observability::kEffectScale) scale.push_back(v);
  json directions = json::array();
  for (const auto& v : o.held_directions) {
    json d = json::array();
    for (int k = 0; k < 9; ++k) d.push_back(v[k]);
    directions.push_back(d);
  }
  return {{"relative_singular_values", sv},
          {"held_directions", directions},
          {"combination_sigma", cs},
          {"parameter_scale", scale},
          {"held", held},
          {"sphere_coverage", o.sphere_coverage},
          {"sphere_cells", Observability::kSphereCells},
          {"max_angle_from_mean_deg", o.max_angle_from_mean_deg}};
}

json matrix(const Eigen::MatrixXd& m) {
  json rows = json::array();
  for (int i = 0; i < m.rows(); ++i) {
    json row = json::array();
    for (int j = 0; j < m.cols(); ++j) row.push_back(jsonNumber<json>(m(i, j)));
    rows.push_back(row);
  }
  return rows;
}

json qualityObject(const FomQuality& q) {
  json hist = json::array();
  for (std::size_t c : q.heading_histogram) hist.push_back(c);
  const auto positional = [&](double v) { return q.has_position ? jsonNumber<json>(v) : json(); };
  return {{"start", formatIsoTime(q.interval.start_s, 3)},
          {"end", formatIsoTime(q.interval.end_s, 3)},
          {"heading_coverage_deg", q.heading_coverage_deg},
          {"heading_source", q.heading_source},
          {"heading_histogram", hist},
          {"duration_s", q.duration_s},
          {"samples", q.samples},
          {"footprint_m", positional(q.footprint_m)},
          {"extent_east_m", positional(q.extent_east_m)},
          {"extent_north_m", positional(q.extent_north_m)},
          {"depth_min_m", jsonNumber<json>(q.depth_min_m)},
          {"depth_max_m", jsonNumber<json>(q.depth_max_m)},
          {"pitch_min_deg", jsonNumber<json>(q.pitch_min_deg)},
          {"pitch_max_deg", jsonNumber<json>(q.pitch_max_deg)},
          {"roll_min_deg", jsonNumber<json>(q.roll_min_deg)},
          {"roll_max_deg", jsonNumber<json>(q.roll_max_deg)},
          {"igrf_range_nT", jsonNumber<json>(q.igrf_range_nT)},
          {"igrf_gradient_nT_per_m", jsonNumber<json>(q.igrf_gradient_nT_per_m)},
          {"sphere_coverage", q.sphere_coverage},
          {"max_angle_from_mean_deg", q.max_angle_from_mean_deg}};
}

[[noreturn]] void bad(const std::string& name, const std::string& key, const std::string& what) {
  throw InputError(name, 0, 0, "key \"" + key + "\": " + what);
}

// `path` is the key's full name for messages ("sigma.S", "foms[2].start").
const json& require(const json& j, const std::string& name, const std::string& path) {
  const std::size_t dot = path.rfind('.');
  const std::string key = dot == std::string::npos ? path : path.substr(dot + 1);
  const auto it = j.find(key);
  if (it == j.end()) bad(name, path, "missing");
  return *it;
}

double finiteNumber(const json& v, const std::string& name, const std::string& key) {
  if (!v.is_number()) bad(name, key, "expected a number");
  const double d = v.get<double>();
  if (!std::isfinite(d)) bad(name, key, "expected a finite number");
  return d;
}

Eigen::Vector3d readVec3(const json& j, const std::string& name, const std::string& key) {
  if (!j.is_array() || j.size() != 3) bad(name, key, "expected an array of 3 numbers");
  Eigen::Vector3d v;
  for (int k = 0; k < 3; ++k) v[k] = finiteNumber(j[k], name, key);
  return v;
}

// The groups "S", "u_deg" and "O_nT" of `j`; `prefix` completes their names in messages.
Olsen9 readDisplayGroups(const json& j, const std::string& name, const std::string& prefix) {
  Eigen::Matrix<double, 9, 1> values;
  for (int group = 0; group < Olsen9::kSize; group += 3) {
    const std::string key = prefix + displayGroup(group);
    values.segment<3>(group) = readVec3(require(j, name, key), name, key);
  }
  return fromDisplayValues(values);
}

double optionalNumber(const json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::numeric_limits<double>::quiet_NaN();
  return it->get<double>();
}

json verdictObject(const FitQuality& q) {
  return {{"verdict", verdictName(q.verdict)},
          {"reasons", q.reasons},
          {"raw_rms_nT", jsonNumber<json>(q.raw_rms_nT)},
          {"sphere_rms_nT", jsonNumber<json>(q.sphere_rms_nT)},
          {"calibrated_rms_nT", jsonNumber<json>(q.calibrated_rms_nT)},
          {"noise_nT", jsonNumber<json>(q.noise_nT)}};
}

// Optional: files written before the verdict existed have none.
void readVerdict(const json& j, const std::string& name, CalibrationParams& c) {
  const auto it = j.find("quality");
  if (it == j.end()) return;
  const json& q = *it;
  if (!q.is_object()) bad(name, "quality", "expected an object with verdict and reasons");
  const json& verdict = require(q, name, "quality.verdict");
  if (!verdict.is_string()) bad(name, "quality.verdict", "expected good, poor or failed");
  try {
    c.quality.verdict = parseVerdict(verdict.get<std::string>());
  } catch (const Error& e) {
    bad(name, "quality.verdict", e.what());
  }
  const json& reasons = require(q, name, "quality.reasons");
  if (!reasons.is_array()) bad(name, "quality.reasons", "expected an array of strings");
  for (const auto& r : reasons) {
    if (!r.is_string()) bad(name, "quality.reasons", "expected an array of strings");
    c.quality.reasons.push_back(r.get<std::string>());
  }
  c.quality.raw_rms_nT = optionalNumber(q, "raw_rms_nT");
  c.quality.sphere_rms_nT = optionalNumber(q, "sphere_rms_nT");
  c.quality.calibrated_rms_nT = optionalNumber(q, "calibrated_rms_nT");
  c.quality.noise_nT = optionalNumber(q, "noise_nT");
  c.has_quality = true;
}

}  // namespace

std::string fomQualityJsonText(const FomQuality& quality) { return qualityObject(quality).dump(2); }

std::string paramsJsonText(const MultiFomResult& result, const std::vector<TimeInterval>& intervals,
                           Reference reference, const std::vector<std::string>& inputs,
                           const std::vector<FomQuality>* quality) {
  if (intervals.size() != result.per_fom.size() ||
      (quality != nullptr && quality->size() != intervals.size())) {
    throw Error("params.json: one interval (and quality) per FoM is needed");
  }
  const FitResult& fit = result.final_fit;
  json j;
  j["model"] = "olsen9";
  json p = paramsObject(fit);
  j["S"] = p["S"];
  j["u_deg"] = p["u_deg"];
  j["O_nT"] = p["O_nT"];
  j["sigma"] = p["sigma"];
  j["reference"] = referenceName(reference);
  j["foms"] = json::array();
  for (std::size_t i = 0; i < intervals.size(); ++i) {
    json f = statsObject(intervals[i], result.final_stats[i], result.per_fom[i].fit.skipped_nan);
    if (quality != nullptr) f["quality"] = qualityObject((*quality)[i]);
    j["foms"].push_back(f);
  }
  std::vector<std::string> warnings = fit.warnings;
  warnings.insert(warnings.end(), result.warnings.begin(), result.warnings.end());
  j["warnings"] = warnings;
  j["quality"] = verdictObject(fit.quality);

  j["correlation"] = {{"parameters", Olsen9::kNames}, {"matrix", matrix(fit.correlation)}};
  j["observability"] = observabilityObject(fit.observability);
  j["solver"] = solverObject(fit);
  j["software"] = {{"name", "auvmag"}, {"version", AUVMAG_VERSION}};
  j["inputs"] = inputs;
  j["strategy"] = strategyName(result.strategy);
  j["solution"] = solutionName(result);
  j["used_foms"] = json::array();
  for (int i : result.used_foms) j["used_foms"].push_back(i + 1);
  j["selected"] = result.selected + 1;
  j["per_fom"] = json::array();
  for (std::size_t i = 0; i < result.per_fom.size(); ++i) {
    const FomFit& f = result.per_fom[i];
    json e = paramsObject(f.fit);
    e["start"] = formatIsoTime(intervals[i].start_s, 3);
    e["end"] = formatIsoTime(intervals[i].end_s, 3);
    e["samples"] = f.fit.samples;
    e["std_raw_nT"] = jsonNumber<json>(f.stats.std_raw_nT);
    e["std_cal_nT"] = jsonNumber<json>(f.stats.std_cal_nT);
    e["flagged"] = f.flagged;
    e["flag_reason"] = f.flag_reason;
    e["warnings"] = f.fit.warnings;
    e["quality"] = verdictObject(f.fit.quality);
    e["observability"] = observabilityObject(f.fit.observability);
    e["solver"] = solverObject(f.fit);
    j["per_fom"].push_back(e);
  }
  j["cross_validation"] = {
      {"description",
       "std_nT[i][j]: STD (nT) of F_cal - F_ref on FoM j+1 with the parameters fitted on FoM i+1"},
      {"std_nT", matrix(result.cross_std_nT)}};
  return j.dump(2) + "\n";
}

void writeParamsJson(const std::string& path, const MultiFomResult& result,
                     const std::vector<TimeInterval>& intervals, Reference reference,
                     const std::vector<std::string>& inputs,
                     const std::vector<FomQuality>* quality) {
  const std::string text = paramsJsonText(result, intervals, reference, inputs, quality);
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

CalibrationParams parseParamsJson(const std::string& text, const std::string& name) {
  const json j = parseJsonText<json>(text, name);
  if (!j.is_object()) throw InputError(name, 0, 0, "expected a JSON object");
  const json& model = require(j, name, "model");
  if (!model.is_string() || model.get<std::string>() != "olsen9") {
    bad(name, "model", "expected \"olsen9\"");
  }
  CalibrationParams c;
  c.params = readDisplayGroups(j, name, "");
  for (int k = 0; k < 3; ++k) {
    if (!(c.params.S[k] > 0.0)) bad(name, "S", "sensitivities must be positive");
  }
  for (int k = 0; k < 3; ++k) {
    if (!(std::abs(c.params.u_rad[k]) < 0.5 * kPi)) {
      bad(name, "u_deg",
          "non-orthogonality angles must lie within ±90° (u" + std::to_string(k + 1) + " is " +
              std::to_string(radToDeg(c.params.u_rad[k])) + "°)");
    }
  }
  const double s2 = std::sin(c.params.u_rad[1]), s3 = std::sin(c.params.u_rad[2]);
  if (!(s2 * s2 + s3 * s3 < 1.0)) bad(name, "u_deg", "sin²u2 + sin²u3 must be below 1");
  const json& sigma = require(j, name, "sigma");
  if (!sigma.is_object()) bad(name, "sigma", "expected an object with S, u_deg, O_nT");
  c.sigma = readDisplayGroups(sigma, name, "sigma.");
  const json& reference = require(j, name, "reference");
  if (!reference.is_string() ||
      (reference.get<std::string>() != "IGRF-14" && reference.get<std::string>() != "column")) {
    bad(name, "reference", "expected \"IGRF-14\" or \"column\"");
  }
  c.reference = reference.get<std::string>();
  const json& foms = require(j, name, "foms");
  if (!foms.is_array()) bad(name, "foms", "expected an array");
  for (std::size_t i = 0; i < foms.size(); ++i) {
    const std::string key = "foms[" + std::to_string(i) + "]";
    const json& f = foms[i];
    if (!f.is_object()) bad(name, key, "expected an object");
    FomRecord r;
    for (const char* k : {"start", "end"}) {
      const json& t = require(f, name, key + "." + k);
      const auto parsed = t.is_string() ? parseIsoTime(t.get<std::string>()) : std::nullopt;
      if (!parsed) bad(name, key + "." + k, "expected an ISO 8601 time");
      (std::string(k) == "start" ? r.interval.start_s : r.interval.end_s) = *parsed;
    }
    const json& samples = require(f, name, key + ".samples");
    if (!samples.is_number_unsigned()) bad(name, key + ".samples", "expected a sample count");
    r.samples = samples.get<std::size_t>();
    r.std_raw_nT = optionalNumber(f, "std_raw_nT");
    r.std_cal_nT = optionalNumber(f, "std_cal_nT");
    r.p2p_raw_nT = optionalNumber(f, "p2p_raw_nT");
    r.p2p_cal_nT = optionalNumber(f, "p2p_cal_nT");
    r.heading_effect_removed_pct = optionalNumber(f, "heading_effect_removed_pct");
    c.foms.push_back(r);
  }
  const json& warnings = require(j, name, "warnings");
  if (!warnings.is_array()) bad(name, "warnings", "expected an array of strings");
  for (const auto& w : warnings) {
    if (!w.is_string()) bad(name, "warnings", "expected an array of strings");
    c.warnings.push_back(w.get<std::string>());
  }
  readVerdict(j, name, c);
  return c;
}

CalibrationParams readParamsJson(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return parseParamsJson(text.str(), path);
}

}  // namespace auvmag::calibration
