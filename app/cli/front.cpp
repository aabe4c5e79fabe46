// auvmag: the front of the command line (docs/spec.md §2). It answers --version and --help
// itself and replaces itself (execv: same process, same pid, so signals and the exit status are
// the verb's) with the program that runs the verb (verb_table.hpp), found beside it in the
// build tree or in <prefix>/libexec/auvmag once installed, with the arguments unchanged.
//
// It uses only the C library, so that it starts in a fraction of a millisecond: the programs
// behind it load what their verbs need (GDAL, Qt, Ceres...) and nothing more.

#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>

#include "verb_table.hpp"

namespace {

using auvmag::cli::kVerbs;
using auvmag::cli::VerbInfo;

constexpr int kUsageError = 2;

void printHelp() {
  std::printf(
      "%s\n"
      "Usage: auvmag [OPTIONS] SUBCOMMAND\n\n"
      "Options:\n"
      "  -h,--help                   Print this help message and exit\n"
      "  --version                   Display program version information and exit\n"
      "  -q,--quiet                  %s\n\n"
      "Subcommands:\n",
      auvmag::cli::kTitle, auvmag::cli::kQuietDescription);
  for (const VerbInfo& verb : kVerbs) std::printf("  %-28s%s\n", verb.name, verb.description);
  std::printf("\n");
}

int unknownVerb(const char* name) {
  std::fprintf(stderr, "auvmag: error: unknown verb \"%s\"; the verbs are", name);
  for (const VerbInfo& verb : kVerbs) std::fprintf(stderr, " %s", verb.name);
  std::fprintf(stderr, "\nRun with --help for more information.\n");
  return kUsageError;
}

int unknownOption(const char* option) {
  std::fprintf(stderr,
               "auvmag: error: unknown option \"%s\" before the verb: only -q (--quiet), --help "
               "and --version come before it\nRun with --help for more information.\n",
               option);
  return kUsageError;
}

// The folder of this executable, with its trailing '/': /proc/self/exe, else argv[0] when it
// names a path; false when neither tells.
bool ownFolder(const char* argv0, char (&folder)[PATH_MAX]) {
  ssize_t n = readlink("/proc/self/exe", folder, PATH_MAX - 1);
  if (n > 0) {
    folder[n] = '\0';
  } else if (std::strchr(argv0, '/') == nullptr || realpath(argv0, folder) == nullptr) {
    return false;
  }
  char* slash = std::strrchr(folder, '/');
  slash[1] = '\0';
  return true;
}

// Replaces this process with `program`, looked for beside the front, then in the folder the
// install puts the programs in (AUVMAG_VERB_DIR, relative to the front's). Returns only when
// neither runs.
int execProgram(const char* program, char** argv) {
  char folder[PATH_MAX];
  if (!ownFolder(argv[0], folder)) {
    std::fprintf(stderr,
                 "auvmag: error: cannot tell which folder auvmag is in (no /proc?), "
                 "so cannot find %s; run it by its full path\n",
                 program);
    return 1;
  }
  // Room for any folder and suffix: a path too long is the kernel's to refuse (ENAMETOOLONG).
  char beside[2 * PATH_MAX], installed[2 * PATH_MAX];
  std::snprintf(beside, sizeof beside, "%s%s", folder, program);
  std::snprintf(installed, sizeof installed, "%s%s/%s", folder, AUVMAG_VERB_DIR, program);
  for (const char* path : {beside, installed}) {
    if (access(path, X_OK) == 0) {
      execv(path, argv);
      std::fprintf(stderr, "auvmag: error: cannot run %s: %s\n", path, std::strerror(errno));
      return 1;
    }
  }
  std::fprintf(stderr,
               "auvmag: error: neither %s nor %s exists: the installation is incomplete; "
               "reinstall auvmag\n",
               beside, installed);
  return 1;
}

// "-q", "-h", "-qh": short flags of the front only.
bool isShortFlags(const char* arg) {
  if (arg[0] != '-' || arg[1] == '\0' || arg[1] == '-') return false;
  return std::strspn(arg + 1, "qh") == std::strlen(arg + 1);
}

}  // namespace

int main(int argc, char** argv) {
  // The front's own options precede the verb; everything after it is the verb's.
  for (int i = 1; i < argc; ++i) {
    const char* arg = argv[i];
    if (std::strcmp(arg, "--version") == 0) {
      std::printf("auvmag " AUVMAG_VERSION "\n");
      return 0;
    }
    if (std::strcmp(arg, "--help") == 0 || (isShortFlags(arg) && std::strchr(arg, 'h'))) {
      printHelp();
      return 0;
    }
    if (std::strcmp(arg, "--quiet") == 0 || isShortFlags(arg)) continue;
    if (arg[0] == '-') return unknownOption(arg);
    const VerbInfo* verb = auvmag::cli::findVerb(arg);
    if (verb == nullptr) return unknownVerb(arg);
    return execProgram(verb->program, argv);
  }
  std::fprintf(stderr, "A subcommand is required\nRun with --help for more information.\n");
  return kUsageError;
}
