#pragma once
// The dive-log options every verb that reads logs shares (docs/spec.md §1: --format, --max-gap), so
// they are spelled and documented the same everywhere.

#include "io/dive_log.hpp"

namespace CLI {
class App;
}

namespace auvmag::cli {

/// Adds --format, --max-gap and --strict, bound to `options`.
void addReadOptions(CLI::App& app, io::ReadOptions& options);

}  // namespace auvmag::cli
