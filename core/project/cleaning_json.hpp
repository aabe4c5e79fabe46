#pragma once
// project.json "cleaning" (docs/spec.md §4.3, README "Project files"), also the file given to
// `auvmag process --cleaning FILE`: one JSON object whose keys are the members of
// cleaning::CleaningSettings, enums as strings ("exclude" | "interpolate", "time" | "polygon" |
// "range", "none" | "fixed" | "estimate"), times in Unix seconds, an unbounded range end null.

#include <nlohmann/json_fwd.hpp>
#include <string>

#include "cleaning/cleaning.hpp"

namespace auvmag::project {

/// The settings from `object`, the value of key `key` ("cleaning" in a project, "" for a
/// file holding the object alone). `text` and `file` are the whole file's, to place messages:
/// throws InputError at file:line:column naming the key.
cleaning::CleaningSettings readCleaning(const nlohmann::json& object, const std::string& text,
                                        const std::string& file, const std::string& key);

/// A file holding one cleaning object (`auvmag process --cleaning FILE`).
cleaning::CleaningSettings readCleaningFile(const std::string& path);

/// The settings as readCleaning reads them back.
nlohmann::ordered_json cleaningJson(const cleaning::CleaningSettings& settings);

}  // namespace auvmag::project
