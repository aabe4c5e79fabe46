#include "project/cleaning_json.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "common/error.hpp"
#include "common/json_text.hpp"
#include "project/key_reader.hpp"

namespace auvmag::project {
namespace {

using json = nlohmann::json;
using ordered = nlohmann::ordered_json;
using namespace auvmag::cleaning;

constexpr double kInf = std::numeric_limits<double>::infinity();

using CleaningReader = KeyReader;

constexpr std::pair<const char*, FlagAction> kActions[] = {
    {"exclude", FlagAction::Exclude}, {"interpolate", FlagAction::Interpolate}};

FlagAction action(const CleaningReader& r, const json& o, const std::string& key,
                  FlagAction fallback) {
  return r.choice(o, key, "action", fallback, {kActions[0], kActions[1]});
}

DespikeSettings readDespike(const CleaningReader& r, const json& o, const std::string& key) {
  r.onlyKeys(o, key, {"channel", "threshold_nT", "width_samples", "action"});
  DespikeSettings d;
  d.channel = r.string(o, key, "channel", d.channel);
  d.threshold_nT = r.number(o, key, "threshold_nT", d.threshold_nT, 1e-6, 1e6);
  const double width = r.number(o, key, "width_samples", d.width_samples, 1, 1000);
  if (width != std::floor(width)) r.bad(key + ".width_samples", "expected a whole number");
  d.width_samples = static_cast<int>(width);
  d.action = action(r, o, key, d.action);
  return d;
}

std::vector<std::pair<double, double>> readPolygon(const CleaningReader& r, const json& o,
                                                   const std::string& key) {
  const std::string k = key + ".polygon_deg";
  if (!o.contains("polygon_deg") || !o["polygon_deg"].is_array())
    r.bad(k, "a polygon mask needs polygon_deg: a list of [lat, lon] vertices");
  std::vector<std::pair<double, double>> out;
  for (const auto& v : o["polygon_deg"]) {
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      r.bad(k, "expected [lat, lon] vertices in degrees");
    const double lat = v[0].get<double>(), lon = v[1].get<double>();
    if (!(std::abs(lat) <= 90 && std::abs(lon) <= 180))
      r.bad(k, "a vertex is outside ±90° latitude or ±180° longitude");
    out.emplace_back(lat, lon);
  }
  if (out.size() < 3) r.bad(k, "a polygon needs at least 3 vertices");
  return out;
}

Mask readMask(const CleaningReader& r, const json& o, const std::string& key) {
  if (!o.is_object()) r.bad(key, "expected an object");
  Mask m;
  m.kind = r.choice(
      o, key, "kind", MaskKind::Time,
      {{"time", MaskKind::Time}, {"polygon", MaskKind::Polygon}, {"range", MaskKind::Range}});
  if (!o.contains("kind")) r.bad(key, "a mask needs a kind: \"time\" | \"polygon\" | \"range\"");
  m.reason = r.string(o, key, "reason", "");
  switch (m.kind) {
    case MaskKind::Time:
      r.onlyKeys(o, key, {"kind", "reason", "start_s", "end_s"});
      if (!o.contains("start_s") || !o.contains("end_s"))
        r.bad(key, "a time mask needs start_s and end_s (Unix seconds)");
      m.start_s = r.number(o, key, "start_s", 0, -1e12, 1e12);
      m.end_s = r.number(o, key, "end_s", 0, -1e12, 1e12);
      if (m.end_s < m.start_s) r.bad(key + ".end_s", "is before start_s");
      break;
    case MaskKind::Polygon:
      r.onlyKeys(o, key, {"kind", "reason", "polygon_deg"});
      m.polygon_deg = readPolygon(r, o, key);
      break;
    case MaskKind::Range:
      r.onlyKeys(o, key, {"kind", "reason", "channel", "min", "max"});
      m.channel = r.string(o, key, "channel", "");
      if (m.channel.empty()) r.bad(key, "a range mask needs a channel");
      m.min = r.end(o, key, "min", -kInf);
      m.max = r.end(o, key, "max", kInf);
      if (m.max < m.min) r.bad(key + ".max", "is below min");
      break;
  }
  return m;
}

LagSettings readLag(const CleaningReader& r, const json& o, const std::string& key) {
  r.onlyKeys(o, key, {"mode", "lag_s", "search_s"});
  LagSettings l;
  l.mode = r.choice(
      o, key, "mode", l.mode,
      {{"none", LagMode::None}, {"fixed", LagMode::Fixed}, {"estimate", LagMode::Estimate}});
  l.lag_s = r.number(o, key, "lag_s", l.lag_s, -60, 60);
  l.search_s = r.number(o, key, "search_s", l.search_s, 0.01, 60);
  return l;
}

template <class Item, class Read>
std::vector<Item> list(const CleaningReader& r, const json& o, const std::string& key,
                       const char* name, Read read) {
  std::vector<Item> out;
  if (!o.contains(name)) return out;
  const std::string k = CleaningReader::join(key, name);
  if (!o[name].is_array()) r.bad(k, "expected a list");
  for (std::size_t i = 0; i < o[name].size(); ++i)
    out.push_back(read(r, o[name][i], k + "[" + std::to_string(i) + "]"));
  return out;
}

ordered number(double v) { return jsonNumber<ordered>(v); }

}  // namespace

CleaningSettings readCleaning(const json& o, const std::string& text, const std::string& file,
                              const std::string& key) {
  const CleaningReader r(text, file, "cleaning");
  r.onlyKeys(o, key,
             {"despike", "masks", "lag", "kept_spikes_s", "added_spikes_s", "added_spikes_action"});
  CleaningSettings c;
  c.despike = list<DespikeSettings>(r, o, key, "despike", readDespike);
  c.masks = list<Mask>(r, o, key, "masks", readMask);
  if (o.contains("lag")) c.lag = readLag(r, o["lag"], CleaningReader::join(key, "lag"));
  c.kept_spikes_s = r.times(o, key, "kept_spikes_s");
  c.added_spikes_s = r.times(o, key, "added_spikes_s");
  c.added_spikes_action =
      r.choice(o, key, "added_spikes_action", c.added_spikes_action, {kActions[0], kActions[1]});
  return c;
}

CleaningSettings readCleaningFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the cleaning file " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  return readCleaning(parseJsonText<json>(text, path), text, path, "");
}

ordered cleaningJson(const CleaningSettings& c) {
  auto actionName = [](FlagAction a) {
    return a == FlagAction::Exclude ? "exclude" : "interpolate";
  };
  ordered j;
  j["despike"] = ordered::array();
  for (const DespikeSettings& d : c.despike) {
    j["despike"].push_back({{"channel", d.channel},
                            {"threshold_nT", d.threshold_nT},
                            {"width_samples", d.width_samples},
                            {"action", actionName(d.action)}});
  }
  j["masks"] = ordered::array();
  for (const Mask& m : c.masks) {
    ordered o;
    o["kind"] = m.kind == MaskKind::Time      ? "time"
                : m.kind == MaskKind::Polygon ? "polygon"
                                              : "range";
    o["reason"] = m.reason;
    if (m.kind == MaskKind::Time) o["start_s"] = m.start_s, o["end_s"] = m.end_s;
    if (m.kind == MaskKind::Polygon) {
      o["polygon_deg"] = ordered::array();
      for (const auto& [lat, lon] : m.polygon_deg) o["polygon_deg"].push_back({lat, lon});
    }
    if (m.kind == MaskKind::Range)
      o["channel"] = m.channel, o["min"] = number(m.min), o["max"] = number(m.max);
    j["masks"].push_back(o);
  }
  const char* mode = c.lag.mode == LagMode::Fixed      ? "fixed"
                     : c.lag.mode == LagMode::Estimate ? "estimate"
                                                       : "none";
  j["lag"] = {{"mode", mode}, {"lag_s", c.lag.lag_s}, {"search_s", c.lag.search_s}};
  j["kept_spikes_s"] = c.kept_spikes_s;
  j["added_spikes_s"] = c.added_spikes_s;
  j["added_spikes_action"] = actionName(c.added_spikes_action);
  return j;
}

}  // namespace auvmag::project
