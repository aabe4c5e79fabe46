#include "verb_main.hpp"

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "terminal_progress.hpp"
#include "verb_table.hpp"

namespace auvmag::cli {

int verbMain(int argc, char** argv, const char* program, std::initializer_list<VerbEntry> verbs) {
  CLI::App app{kTitle, "auvmag"};
  app.set_version_flag("--version", "auvmag " AUVMAG_VERSION);
  app.require_subcommand(1);
  app.fallthrough();

  GlobalOptions global;
  app.add_flag("-q,--quiet", global.quiet, kQuietDescription);

  struct Registered {
    CLI::App* command;
    Runner run;
  };
  std::vector<Registered> registered;
  for (const VerbEntry& entry : verbs) {
    const VerbInfo* info = findVerb(entry.name);
    // The front execs the program kVerbs names: a verb registered elsewhere would never run.
    if (info == nullptr || std::strcmp(info->program, program) != 0)
      throw std::logic_error(std::string("verb ") + entry.name + " is not " + program +
                             "'s in kVerbs");
    CLI::App* sub = app.add_subcommand(info->name, info->description);
    registered.push_back({sub, entry.add(*sub, global)});
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }

  try {
    for (const Registered& verb : registered) {
      if (verb.command->parsed()) verb.run();
    }
  } catch (const Cancelled&) {
    std::fprintf(stderr, "auvmag: cancelled; no output was written\n");
    const int signal = cancellingSignal();
    return signal != 0 ? 128 + signal : 1;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "auvmag: error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "auvmag: error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace auvmag::cli
