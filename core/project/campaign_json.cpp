// campaign.json (docs/campaign.md): each dive's project.json composed in memory from the
// campaign's "defaults" and the dive's own keys, then read by parseProject, so a key means in
// a campaign what it means in a project and is checked by the same code.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "calibration/params_json.hpp"
#include "common/error.hpp"
#include "common/json_text.hpp"
#include "common/path_guard.hpp"
#include "project/campaign.hpp"
#include "project/key_reader.hpp"

namespace auvmag::project {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

// project.json's keys a campaign's "defaults" and a dive may set; "survey" and "outputs" are
// the campaign's, "logs" the dive's.
const std::set<std::string> kGroupKeys{
    "format",    "max_gap_s",   "max_field_nT", "max_skipped_pct", "strict",
    "targets",   "calibration", "processing",   "cleaning",        "crossovers",
    "levelling", "grid",        "transforms",   "target_detection"};

std::set<std::string> withKeys(std::set<std::string> keys,
                               std::initializer_list<const char*> more) {
  keys.insert(more.begin(), more.end());
  return keys;
}

// "cleaning.masks[1].end_s" as the JSON pointer "/cleaning/masks/1/end_s".
json::json_pointer pointerOf(const std::string& key) {
  std::string pointer;
  for (char c : key) {
    if (c == '.' || c == '[') {
      pointer += '/';
    } else if (c != ']') {
      pointer += c;
    }
  }
  return json::json_pointer("/" + pointer);
}

bool hasKey(const json& object, const std::string& key) {
  try {
    return object.contains(pointerOf(key));
  } catch (const json::exception&) {
    return false;
  }
}

// parseProject's message `key "K": what` split into K and what; K empty when it names none.
void splitKeyMessage(const std::string& reason, std::string& key, std::string& what) {
  const std::string open = "key \"";
  const std::size_t end = reason.find("\": ", open.size());
  if (reason.rfind(open, 0) != 0 || end == std::string::npos) {
    key.clear();
    what = reason;
    return;
  }
  key = reason.substr(open.size(), end - open.size());
  what = reason.substr(end + 3);
}

class CampaignReader {
 public:
  CampaignReader(const std::string& text, const std::string& path)
      : text_(text), path_(path), base_(fs::absolute(fs::path(path)).parent_path()) {}

  const KeyReader& keys(const std::string& section) {
    readers_.emplace_back(std::make_unique<KeyReader>(text_, path_, section));
    return *readers_.back();
  }

  std::string resolve(const std::string& p) const {
    if (p.empty()) return p;
    const fs::path path(p);
    return (path.is_absolute() ? path : base_ / path).lexically_normal().string();
  }

  // parseProject of a composed project.json; its errors renamed to the campaign key they
  // come from (`prefix` + key when the dive's own object has it, else "defaults." + key).
  Project project(const json& doc, const json& own, const json& defaults,
                  const std::string& prefix) {
    try {
      return parseProject(doc.dump(), path_);
    } catch (const InputError& e) {
      std::string key, what;
      splitKeyMessage(e.reason(), key, what);
      if (key.empty()) throw InputError(path_, 0, 0, prefix + ": " + what);
      if (!hasKey(own, key) && hasKey(defaults, key)) keys("defaults").bad("defaults." + key, what);
      keys(prefix.substr(0, prefix.find('['))).bad(prefix.empty() ? key : prefix + "." + key, what);
    }
  }

  const std::string& path() const { return path_; }

 private:
  const std::string& text_;
  std::string path_;
  fs::path base_;
  std::vector<std::unique_ptr<KeyReader>> readers_;
};

bool validName(const std::string& name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '-' || c == '_';
  });
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

// A dive's calibration source and, for Own and Params, the calibration group of its project.
struct DiveText {
  std::string name;
  json own;  ///< the dive's object without "name"
  CalibrationSource source = CalibrationSource::Own;
  std::string from_dive, params;
};

DiveText readDiveKeys(CampaignReader& r, const json& dive, std::size_t i,
                      std::set<std::string>& names) {
  const std::string at = "dives[" + std::to_string(i) + "]";
  const KeyReader& k = r.keys("dives");
  k.onlyKeys(dive, at, withKeys(kGroupKeys, {"name", "logs"}));
  DiveText d;
  d.name = k.string(dive, at, "name", "");
  if (!validName(d.name))
    k.bad(at + ".name", "expected a name of letters, digits, '-' and '_' (it names the folder)");
  if (std::all_of(d.name.begin(), d.name.end(), [](unsigned char ch) { return std::isdigit(ch); }))
    k.bad(at + ".name", "a name of digits alone reads as an index in --dive: add a letter");
  if (lower(d.name) == "campaign") k.bad(at + ".name", "\"campaign\" names the merge's folder");
  if (!names.insert(lower(d.name)).second)
    k.bad(at + ".name", "\"" + d.name + "\" is the name of an earlier dive (names are unique)");
  if (!dive.contains("logs")) k.bad(at + ".logs", "a dive needs its dive logs");
  d.own = dive;
  d.own.erase("name");
  if (!dive.contains("calibration")) return d;
  const json& cal = dive["calibration"];
  const std::string key = at + ".calibration";
  if (cal.is_object() && cal.contains("from_dive")) {
    k.onlyKeys(cal, key, {"from_dive"});
    d.source = CalibrationSource::FromDive;
    d.from_dive = k.string(cal, key, "from_dive", "");
    d.own.erase("calibration");
  } else if (cal.is_object() && cal.contains("params")) {
    k.onlyKeys(cal, key, {"params"});
    d.source = CalibrationSource::Params;
    d.params = r.resolve(k.string(cal, key, "params", ""));
    try {
      calibration::readParamsJson(d.params);
    } catch (const Error& e) {
      k.bad(key + ".params", e.what());
    }
  }
  return d;
}

// A FromDive dive's source: another dive that fits its own FoMs.
void checkSources(CampaignReader& r, const std::vector<DiveText>& dives) {
  for (std::size_t i = 0; i < dives.size(); ++i) {
    if (dives[i].source != CalibrationSource::FromDive) continue;
    const std::string key = "dives[" + std::to_string(i) + "].calibration.from_dive";
    const auto source = std::find_if(dives.begin(), dives.end(), [&](const DiveText& d) {
      return d.name == dives[i].from_dive;
    });
    if (source == dives.end())
      r.keys("dives").bad(key, "no dive named \"" + dives[i].from_dive + "\"");
    if (source->source != CalibrationSource::Own)
      r.keys("dives").bad(key, "dive \"" + source->name +
                                   "\" takes its calibration from elsewhere too: name the dive "
                                   "that fits its own FoMs");
  }
}

const json& member(const json& j, const char* key) {
  static const json empty = json::object();
  return j.contains(key) ? j[key] : empty;
}

// The campaign-wide crossovers, levelling and grid, read as a project's.
void readMergeSettings(CampaignReader& r, const json& j, Campaign& c) {
  json doc{{"logs", json::array({"campaign"})}};
  for (const char* key : {"crossovers", "levelling", "grid"})
    if (j.contains(key)) doc[key] = j[key];
  const Project merged = r.project(doc, doc, json::object(), "");
  c.crossovers = merged.crossovers;
  c.levelling = merged.levelling;
  c.grid = merged.grid;
  const bool field_given =
      j.contains("grid") && j["grid"].is_object() && j["grid"].contains("field");
  if (c.levelling.enabled && !field_given) c.grid.field = "anomaly_lev";
}

void readOutputs(CampaignReader& r, const json& j, Campaign& c) {
  const json& out = member(j, "outputs");
  const KeyReader& k = r.keys("outputs");
  k.onlyKeys(out, "outputs", {"dir"});
  const std::string dir = r.resolve(k.string(out, "outputs", "dir", "out"));
  c.outputs = standardOutputs((fs::path(dir) / "campaign").string());
  c.outputs.dir = dir;
  c.outputs.grid = (fs::path(dir) / "campaign" / "mosaic.tif").string();
  c.outputs.params.clear();   // each dive's own
  c.outputs.targets.clear();  // targets are a dive's
}

Dive buildDive(CampaignReader& r, const json& j, const Campaign& c,
               const std::vector<DiveText>& texts, std::size_t i) {
  const DiveText& t = texts[i];
  const json& defaults = member(j, "defaults");
  json doc = defaults;
  doc.merge_patch(t.own);
  if (t.source == CalibrationSource::FromDive) {
    const DiveText& source = *std::find_if(
        texts.begin(), texts.end(), [&](const DiveText& d) { return d.name == t.from_dive; });
    json fitted = member(defaults, "calibration");
    fitted.merge_patch(member(source.own, "calibration"));
    doc["calibration"] = fitted;
  } else if (t.source == CalibrationSource::Params) {
    doc["calibration"] = json{{"params", t.params}};
  }
  if (j.contains("survey")) doc["survey"] = j["survey"];
  doc["outputs"] = json{{"dir", (fs::path(c.outputs.dir) / t.name).string()}};
  Dive d;
  d.name = t.name;
  d.calibration_source = t.source;
  d.calibration_dive = t.from_dive;
  d.calibration_params = t.params;
  d.project = r.project(doc, t.own, defaults, "dives[" + std::to_string(i) + "]");
  return d;
}

void requireDistinctProducts(const Campaign& c) {
  std::vector<NamedPath> inputs{{c.path, "the campaign file"}}, outputs;
  for (const Dive& d : c.dives) {
    for (NamedPath in : projectInputs(d.project)) {
      in.role = d.name + ": " + in.role;
      if (in.path != c.path) inputs.push_back(in);
    }
    for (NamedPath out : projectOutputs(d.project)) {
      out.role = d.name + ": " + out.role;
      outputs.push_back(out);
    }
  }
  Project merged;
  merged.path = c.path;
  merged.outputs = c.outputs;
  merged.outputs.dir = (fs::path(c.outputs.dir) / "campaign").string();
  for (NamedPath out : projectOutputs(merged)) {
    out.role = "the merge: " + out.role;
    outputs.push_back(out);
  }
  try {
    requireDistinctPaths(inputs, outputs);
  } catch (const UsageError& e) {
    throw UsageError(c.path + ": " + e.what());
  }
}

}  // namespace

Campaign parseCampaign(const std::string& text, const std::string& path) {
  const json j = parseJsonText<json>(text, path);
  CampaignReader r(text, path);
  const KeyReader& top = r.keys("");
  top.onlyKeys(j, "",
               {"survey", "defaults", "dives", "crossovers", "levelling", "grid", "outputs"});
  top.onlyKeys(member(j, "defaults"), "defaults", kGroupKeys);
  if (!j.contains("dives") || !j["dives"].is_array() || j["dives"].empty())
    top.bad("dives", "expected a list of dives, each {\"name\", \"logs\", …}");

  Campaign c;
  c.path = path;
  std::vector<DiveText> texts;
  std::set<std::string> names;
  for (std::size_t i = 0; i < j["dives"].size(); ++i)
    texts.push_back(readDiveKeys(r, j["dives"][i], i, names));
  checkSources(r, texts);
  readMergeSettings(r, j, c);
  readOutputs(r, j, c);
  for (std::size_t i = 0; i < texts.size(); ++i) c.dives.push_back(buildDive(r, j, c, texts, i));
  c.survey = c.dives.front().project.survey;
  requireDistinctProducts(c);
  return c;
}

Campaign readCampaign(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error("cannot read the campaign file " + path);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parseCampaign(buffer.str(), path);
}

bool isCampaignFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  try {
    const json j = json::parse(in);
    return j.is_object() && j.contains("dives");
  } catch (const json::exception&) {
    return false;
  }
}

std::size_t Campaign::diveIndex(const std::string& name) const {
  for (std::size_t i = 0; i < dives.size(); ++i)
    if (dives[i].name == name) return i;
  std::string list;
  for (const Dive& d : dives) list += (list.empty() ? "" : ", ") + d.name;
  throw InputError(path, 0, 0, "no dive named \"" + name + "\" (the dives: " + list + ")");
}

std::size_t resolveDive(const Campaign& campaign, const std::string& dive) {
  const bool number = !dive.empty() && std::all_of(dive.begin(), dive.end(),
                                                   [](unsigned char c) { return std::isdigit(c); });
  if (!number) return campaign.diveIndex(dive);
  const std::size_t n = campaign.dives.size();
  const unsigned long k = dive.size() > 9 ? 0 : std::stoul(dive);
  if (k < 1 || k > n) {
    throw UsageError("--dive " + dive + ": " + campaign.path + " has dives 1 to " +
                     std::to_string(n) + " (or give a dive's name)");
  }
  return k - 1;
}

}  // namespace auvmag::project
