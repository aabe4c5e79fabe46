#pragma once
// Each verb registers its options on a CLI11 subcommand and returns the function that runs it.
// Runners throw auvmag::Error (exit 1); CLI11 handles usage errors (exit 2).

#include <functional>

namespace CLI {
class App;
}

namespace auvmag::cli {

struct GlobalOptions {
  bool quiet = false;
};

using Runner = std::function<void()>;

Runner addInfoVerb(CLI::App& app, const GlobalOptions& global);
Runner addIgrfVerb(CLI::App& app, const GlobalOptions& global);
Runner addSimulateVerb(CLI::App& app, const GlobalOptions& global);
Runner addCalibrateVerb(CLI::App& app, const GlobalOptions& global);
Runner addProcessVerb(CLI::App& app, const GlobalOptions& global);
Runner addContinueVerb(CLI::App& app, const GlobalOptions& global);
Runner addTransformVerb(CLI::App& app, const GlobalOptions& global);
Runner addCrossoversVerb(CLI::App& app, const GlobalOptions& global);
Runner addLevelVerb(CLI::App& app, const GlobalOptions& global);
/// `fom` with its sub-verb `detect`.
Runner addFomVerb(CLI::App& app, const GlobalOptions& global);
Runner addGridVerb(CLI::App& app, const GlobalOptions& global);
Runner addTargetsVerb(CLI::App& app, const GlobalOptions& global);
Runner addRunVerb(CLI::App& app, const GlobalOptions& global);
/// `report PROJECT --out FILE`: the chain of `run`, then the client QA report as a PDF.
Runner addReportVerb(CLI::App& app, const GlobalOptions& global);

}  // namespace auvmag::cli
