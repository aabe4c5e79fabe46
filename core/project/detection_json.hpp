#pragma once
// project.json "target_detection" (docs/spec.md §7, §17): every targets::DetectionOptions
// member by its name, plus `enabled`, `review_tolerance_m` and the analyst's `reviews`. The key's
// presence turns detection on, as `levelling`'s does; `"enabled": false` keeps the settings and
// the reviews but detects nothing.

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "pipeline/settings.hpp"

namespace auvmag::project {

/// The settings from `object`, the value of the top-level key "target_detection". `text` and
/// `file` are the whole file's: throws InputError at file:line:column naming the key.
pipeline::TargetDetectionSettings readTargetDetection(const nlohmann::json& object,
                                                      const std::string& text,
                                                      const std::string& file);

/// The settings as readTargetDetection reads them back (every member written).
nlohmann::ordered_json targetDetectionJson(const pipeline::TargetDetectionSettings& settings);

/// Whether project.json holds the key: detection on, or settings or reviews that differ from
/// the defaults (kept while detection is off).
bool writesTargetDetection(const pipeline::TargetDetectionSettings& settings);

}  // namespace auvmag::project
