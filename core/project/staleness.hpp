#pragma once
// Which products in outputs.dir still belong to the project as it is now. Each step of the chain
// is stamped with the SHA-256 of what it is made from: the contents of the files it reads, its
// settings (as project.json writes them) and the stamp of the step it takes its input from
// (calibration ← read, processing ← calibration, crossovers and grid ← processing, targets ←
// grid). run.json
// ("steps", manifest.hpp) records the stamp each product was made with; a product is current
// when its step's stamp is unchanged and the file is still there. `auvmag run` and the
// workstation's File ▸ Save Project write the stamps, the workstation's Open reads them.

#include <map>
#include <string>
#include <vector>

#include "project/project.hpp"

namespace auvmag::project {

/// Targets: the target detection (project.json target_detection), whose stamp holds its
/// settings, the analyst's reviews (targets.csv's review and comment columns are theirs) and
/// the known targets file; without detection it has no products.
enum class Step { Calibration, Processing, Crossovers, Grid, Targets };
inline constexpr Step kSteps[] = {Step::Calibration, Step::Processing, Step::Crossovers, Step::Grid,
                                  Step::Targets};

/// The step a step's input comes from (Calibration for itself: it reads the log).
Step upstreamStep(Step step);

/// "calibration", "processing", "crossovers", "grid", "targets": run.json's names.
const char* stepName(Step step);

/// SHA-256 of files by absolute path, so a caller that has hashed a 100 MB log once need not
/// hash it again for every stamp.
using FileDigests = std::map<std::string, std::string>;
/// The logs, the format file and the base station the project reads, hashed. Throws Error
/// naming a file that cannot be read.
FileDigests hashInputFiles(const Project& project);

struct StepStamp {
  Step step = Step::Calibration;
  /// What the step alone reads and is set with (its files and settings, without upstream).
  std::string own_sha256;
  /// own_sha256 chained with the upstream step's sha256: equal stamps, equal products.
  std::string sha256;
};

struct ProjectStamps {
  std::string read_sha256;       ///< the logs' contents, the format file and the read options
  std::vector<StepStamp> steps;  ///< one per kSteps entry, in that order
  const StepStamp& of(Step step) const;
};

/// The stamps of `project` as it is now; files missing from `known` are hashed now.
ProjectStamps stampProject(const Project& project, const FileDigests& known = {});

/// The product files of a step (absolute; empty names left out), as runProject writes them.
std::vector<std::string> stepProducts(const Project& project, Step step);

/// One run.json "steps" entry: the stamps a step's products were made with.
struct RecordedStep {
  Step step = Step::Calibration;
  std::string read_sha256, own_sha256, sha256;
  std::vector<std::string> products;  ///< relative to outputs.dir
};

/// The "steps" of the project's run.json; empty when there is none, it holds no steps (an
/// older run) or it is not a complete run. Throws InputError on a malformed run.json.
std::vector<RecordedStep> readRecordedSteps(const Project& project);

enum class Freshness {
  Current,          ///< same stamp, products there: reload them
  NotRecorded,      ///< run.json has no products of this step
  ProductMissing,   ///< recorded, but a product file is gone
  InputsChanged,    ///< the logs, the format or the read options differ
  SettingsChanged,  ///< the step's own settings or files differ
  UpstreamStale,    ///< made from a step that is itself not current
};

struct StepStatus {
  Step step = Step::Calibration;
  Freshness freshness = Freshness::NotRecorded;
  std::vector<std::string> products;  ///< absolute paths of the step's products
  bool current() const { return freshness == Freshness::Current; }
};

/// The decision, step by step in kSteps order: a step is current only when its recorded stamp
/// equals `now`'s, every product it recorded exists, and the step it is made from is current.
std::vector<StepStatus> assessProducts(const Project& project, const ProjectStamps& now,
                                       const std::vector<RecordedStep>& recorded);

}  // namespace auvmag::project
