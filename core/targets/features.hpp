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

/// A pick on its way to the target list: where the analytic signal peaked, what the inversion
/// made of it, and the samples (indices into the survey, ascending) it was fitted on.
struct Candidate {
  Pick pick;
  Target target;
  std::vector<std::size_t> samples;
  std::vector<double> modelled_nT;  ///< the fit's model at `samples` (DipoleFit::modelled_nT)
};

/// Merges every chain of at least min_chain picks, each within chain_link_m of the next and
/// all within chain_max_offset_m of one straight or gently curving trace, into one Linear
/// target (its samples: all its picks'); the other candidates stay as they are. The result is
/// by decreasing analytic-signal peak, ids 1, 2, ….
std::vector<Candidate> chainFeatures(std::vector<Candidate> candidates,
                                     const DetectionOptions& options);

}  // namespace auvmag::targets
