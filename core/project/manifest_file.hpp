#pragma once
// One file as run.json records it, for the run's and the campaign merge's manifests alike.

#include <filesystem>
#include <string>

#include "project/manifest.hpp"

namespace auvmag::project {

/// `path`'s role, its path relative to `base`, name, size and SHA-256. Throws Error when the
/// file cannot be read.
ManifestFile describeFile(const std::string& path, const std::string& role,
                          const std::filesystem::path& base);

}  // namespace auvmag::project
