#pragma once
// The dive-log options every verb that reads logs shares (docs/spec.md §1: --format, --max-gap), so
// they are spelled and documented the same everywhere.

#include <string>
#include <vector>

#include "common/path_guard.hpp"
#include "io/dive_log.hpp"

namespace CLI {
class App;
}

namespace auvmag::cli {

/// Adds --format, --max-gap and --strict, bound to `options`.
void addReadOptions(CLI::App& app, io::ReadOptions& options);

/// The LOG arguments and --format, as inputs for requireDistinctPaths.
std::vector<NamedPath> logInputs(const std::vector<std::string>& logs,
                                 const io::ReadOptions& options);

}  // namespace auvmag::cli
