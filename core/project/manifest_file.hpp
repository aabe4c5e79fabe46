#pragma once
// One file as run.json records it, for the run's and the campaign merge's manifests alike.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "project/manifest.hpp"

namespace auvmag::project {

/// `path`'s role, its path relative to `base`, name, size and SHA-256. Throws Error when the
/// file cannot be read.
ManifestFile describeFile(const std::string& path, const std::string& role,
                          const std::filesystem::path& base);

/// run.json's list of files (its "inputs" or "products").
nlohmann::ordered_json manifestFilesJson(const std::vector<ManifestFile>& files);
/// run.json's first keys: status, error (a failed run's), auvmag_version, started_utc and
/// finished_utc (null while running).
nlohmann::ordered_json manifestHeadJson(const RunManifest& manifest);

}  // namespace auvmag::project
