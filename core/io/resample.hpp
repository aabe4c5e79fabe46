#pragma once
// Interpolation of one stream onto another's timestamps (docs/spec.md §1): linear, angles through
// their unit vectors, step for labels; no value outside the source span or across long gaps.

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace auvmag::io {

/// Where a target time falls in the source: between source[index] and source[index + 1] at
/// weight w (0 = at index). index == kNoValue: outside the span or inside a long gap.
struct Bracket {
  static constexpr std::uint32_t kNoValue = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t index = kNoValue;
  double w = 0;
  bool valid() const { return index != kNoValue; }
};

/// Brackets every target time (both strictly increasing, seconds). A target inside a source
/// interval longer than max_gap_s has no value unless it coincides with a source time.
std::vector<Bracket> bracketTimes(const std::vector<double>& source_s,
                                  const std::vector<double>& target_s, double max_gap_s);

std::vector<double> interpolateLinear(const std::vector<double>& source,
                                      const std::vector<Bracket>& brackets);

/// Angles in degrees, interpolated through (cos, sin). wrap_360: result in [0, 360) (heading),
/// otherwise in (−180, 180] (pitch, roll).
std::vector<double> interpolateAngle(const std::vector<double>& source_deg,
                                     const std::vector<Bracket>& brackets, bool wrap_360);

/// The previous source record's value (labels); `missing` where there is no value.
std::vector<std::int32_t> interpolateStep(const std::vector<std::int32_t>& source,
                                          const std::vector<Bracket>& brackets,
                                          std::int32_t missing);

/// Runs of consecutive targets without value, as [first, last] target indices.
struct IndexRun {
  std::size_t first = 0, last = 0;
};
std::vector<IndexRun> missingRuns(const std::vector<Bracket>& brackets);

/// Heading in [0, 360).
double wrap360(double deg);

}  // namespace auvmag::io
