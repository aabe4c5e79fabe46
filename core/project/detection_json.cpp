#include "project/detection_json.hpp"

#include <nlohmann/json.hpp>

#include "project/key_reader.hpp"

namespace auvmag::project {
namespace {

using json = nlohmann::json;
using ordered = nlohmann::ordered_json;

constexpr const char* kKey = "target_detection";
constexpr double kMaxLength_m = 1e4;

targets::TargetReview readReview(const KeyReader& r, const json& o, const std::string& key) {
  r.onlyKeys(o, key, {"easting_m", "northing_m", "review", "comment"});
  for (const char* needed : {"easting_m", "northing_m", "review"})
    if (!o.contains(needed)) r.bad(key, std::string("a review needs ") + needed);
  targets::TargetReview v;
  v.easting_m = r.number(o, key, "easting_m", 0, -1e8, 1e8);
  v.northing_m = r.number(o, key, "northing_m", 0, -1e8, 1e8);
  try {
    v.review = targets::parseReview(r.string(o, key, "review", ""));
  } catch (const Error& e) {
    r.bad(key + ".review", e.what());
  }
  v.comment = r.string(o, key, "comment", "");
  return v;
}

void readOptions(const KeyReader& r, const json& o, targets::DetectionOptions& d) {
  d.field = r.string(o, kKey, "field", d.field);
  d.threshold_nT_per_m = r.number(o, kKey, "threshold_nT_per_m", d.threshold_nT_per_m, 0, 1e6);
  d.noise_factor = r.number(o, kKey, "noise_factor", d.noise_factor, 0.1, 1e3);
  d.min_separation_m =
      r.number(o, kKey, "min_separation_m", d.min_separation_m, 0.01, kMaxLength_m);
  d.sample_radius_m = r.number(o, kKey, "sample_radius_m", d.sample_radius_m, 0.1, kMaxLength_m);
  // The dipole fit refuses fewer than 10 samples.
  d.min_samples = r.count(o, kKey, "min_samples", d.min_samples, 10, 1000000);
  d.min_explained = r.number(o, kKey, "min_explained", d.min_explained, 0, 1);
  d.euler = r.boolean(o, kKey, "euler", d.euler);
  d.euler_window_m = r.number(o, kKey, "euler_window_m", d.euler_window_m, 0.1, kMaxLength_m);
  d.min_chain = r.count(o, kKey, "min_chain", d.min_chain, 2, 1000000);
  d.chain_link_m = r.number(o, kKey, "chain_link_m", d.chain_link_m, 0.01, kMaxLength_m);
  d.chain_max_offset_m =
      r.number(o, kKey, "chain_max_offset_m", d.chain_max_offset_m, 0, kMaxLength_m);
  d.match_radius_m = r.number(o, kKey, "match_radius_m", d.match_radius_m, 0, kMaxLength_m);
}

}  // namespace

pipeline::TargetDetectionSettings readTargetDetection(const json& o, const std::string& text,
                                                      const std::string& file) {
  const KeyReader r(text, file, kKey);
  r.onlyKeys(
      o, kKey,
      {"enabled", "field", "threshold_nT_per_m", "noise_factor", "min_separation_m",
       "sample_radius_m", "min_samples", "min_explained", "euler", "euler_window_m", "min_chain",
       "chain_link_m", "chain_max_offset_m", "match_radius_m", "review_tolerance_m", "reviews"});
  pipeline::TargetDetectionSettings s;
  s.enabled = r.boolean(o, kKey, "enabled", true);
  readOptions(r, o, s.options);
  s.review_tolerance_m =
      r.number(o, kKey, "review_tolerance_m", s.review_tolerance_m, 0, kMaxLength_m);
  if (o.contains("reviews")) {
    const std::string key = std::string(kKey) + ".reviews";
    if (!o["reviews"].is_array()) r.bad(key, "expected a list of reviews");
    for (std::size_t i = 0; i < o["reviews"].size(); ++i)
      s.reviews.push_back(readReview(r, o["reviews"][i], key + "[" + std::to_string(i) + "]"));
  }
  return s;
}

ordered targetDetectionJson(const pipeline::TargetDetectionSettings& s) {
  const targets::DetectionOptions& d = s.options;
  ordered j;
  j["enabled"] = s.enabled;
  j["field"] = d.field;
  j["threshold_nT_per_m"] = d.threshold_nT_per_m;
  j["noise_factor"] = d.noise_factor;
  j["min_separation_m"] = d.min_separation_m;
  j["sample_radius_m"] = d.sample_radius_m;
  j["min_samples"] = d.min_samples;
  j["min_explained"] = d.min_explained;
  j["euler"] = d.euler;
  j["euler_window_m"] = d.euler_window_m;
  j["min_chain"] = d.min_chain;
  j["chain_link_m"] = d.chain_link_m;
  j["chain_max_offset_m"] = d.chain_max_offset_m;
  j["match_radius_m"] = d.match_radius_m;
  j["review_tolerance_m"] = s.review_tolerance_m;
  j["reviews"] = ordered::array();
  for (const targets::TargetReview& v : s.reviews) {
    j["reviews"].push_back({{"easting_m", v.easting_m},
                            {"northing_m", v.northing_m},
                            {"review", targets::reviewName(v.review)},
                            {"comment", v.comment}});
  }
  return j;
}

bool writesTargetDetection(const pipeline::TargetDetectionSettings& s) {
  pipeline::TargetDetectionSettings off;
  off.enabled = s.enabled;
  return s.enabled || targetDetectionJson(s) != targetDetectionJson(off);
}

}  // namespace auvmag::project
