#pragma once
// `auvmag run campaign.json` (docs/campaign.md): every dive on a pool of threads then the
// merge, or one dive (`--dive K`, a Slurm array task), or the merge alone (`--merge`).

#include <functional>
#include <string>

#include "project/project.hpp"
#include "project/run.hpp"

namespace auvmag::cli {

struct CampaignOptions {
  std::string dive;  ///< --dive: 1-based index or name; empty = every dive
  bool merge = false;
  unsigned threads = 0;  ///< 0 = as many as cores
  bool list_dives = false;
};

/// Runs what the options ask for and prints its tables; `print_dive` prints one dive's run
/// as `auvmag run project.json` does.
void runCampaignFile(
    const std::string& path, const CampaignOptions& options, bool quiet,
    const std::function<void(const project::Project&, const project::RunReport&)>& print_dive);

}  // namespace auvmag::cli
