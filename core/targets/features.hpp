#pragma once
// Linear features of target detection (docs/spec.md §17.5): a cable or a pipe gives a ridge of
// analytic-signal maxima, not one; picks that chain along one straight or gently curving
// trace become one Linear target instead of dozens of point targets.

#include <cstddef>
#include <vector>

#include "targets/detect.hpp"
#include "targets/pick.hpp"
#include "targets/target.hpp"

namespace auvmag::targets {

/// The targets of `picks` (by decreasing analytic signal, as pickMaxima gives them): one Linear
/// target per chain of at least min_chain picks, each within chain_link_m of the next and all
/// within chain_max_offset_m of one trace, and one Unresolved point target at every other pick
/// (the inversion decides its status). Ids 1, 2, … by decreasing peak; `samples` gets each
/// target's samples (a chain's: all its picks'), ascending.
std::vector<Target> chainFeatures(const std::vector<Pick>& picks,
                                  const std::vector<std::vector<std::size_t>>& pick_samples,
                                  const DetectionOptions& options,
                                  std::vector<std::vector<std::size_t>>& samples);

}  // namespace auvmag::targets
