#pragma once
// The numeric channels of a DiveLog a view can show, with their units.

#include <string>
#include <vector>

#include "io/dive_log.hpp"

namespace auvmag::io {

struct ChannelInfo {
  std::string name;  ///< docs/spec.md §1 spelling, or a derived name ("mag_total")
  std::string unit;  ///< as printed next to values, e.g. "m", "nT", "°"
};

/// Channels present in the log, in docs/spec.md §1 order. "time" is shown as seconds since the
/// first sample; "mag_total" is |(mag_x, mag_y, mag_z)|, present when all three components are.
std::vector<ChannelInfo> numericChannels(const DiveLog& log);

/// One value per sample (NaN where the channel has none); empty if the log has no such channel.
std::vector<double> channelValues(const DiveLog& log, const std::string& name);

}  // namespace auvmag::io
