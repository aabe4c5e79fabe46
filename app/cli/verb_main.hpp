#pragma once
// The main of each program behind the `auvmag` front (main_core.cpp, main_maps.cpp,
// main_report.cpp): the command line of its verbs, parsed from the whole argv the front passed
// on, so that `auvmag -q VERB ...` reads the same as before the verbs were split.

#include <initializer_list>

#include "verbs.hpp"

namespace auvmag::cli {

using AddVerb = Runner (*)(CLI::App& app, const GlobalOptions& global);

struct VerbEntry {
  const char* name;
  AddVerb add;
};

/// Registers `verbs` (each described in kVerbs, all run by `program`), parses the arguments and
/// runs the verb. Exit status: 0 success, 1 bad data or failed work, 2 usage error, 128 + the
/// signal's number when SIGINT, SIGTERM or SIGHUP cancelled the work.
int verbMain(int argc, char** argv, const char* program, std::initializer_list<VerbEntry> verbs);

}  // namespace auvmag::cli
