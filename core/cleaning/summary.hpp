#pragma once
// The cleaning in words, one home for what `auvmag process`, `auvmag run` and the report's
// cleaning table say about it.

#include <string>
#include <vector>

#include "cleaning/cleaning.hpp"

namespace auvmag::cleaning {

const char* maskKindName(MaskKind kind);    ///< "time", "polygon", "range" (the JSON names)
const char* actionName(FlagAction action);  ///< "exclude", "interpolate"

/// Where a mask is: "2024-05-01T09:00:00.000Z – 2024-05-01T09:05:00.000Z", "5 vertices,
/// lat 43.0500…43.0512°, lon 5.9500…5.9519°", "altitude ≤ 2" (an unbounded end left out).
std::string maskExtent(const Mask& mask);

/// "0.412 ± 0.051 s (estimated from 8 lines)", "0.400 s (fixed)", "none".
std::string lagText(const CleaningSettings& settings, const CleaningReport& report);

/// One line per item: spikes per despike entry, the analyst's decisions, samples per mask,
/// the lag. Empty without cleaning.
std::vector<std::string> cleaningSummary(const CleaningSettings& settings,
                                         const CleaningReport& report);

}  // namespace auvmag::cleaning
