#pragma once
// Offers the numeric channels of a dive log (io::numericChannels: mag_x, mag_y, mag_z,
// temperature, any extra column, …) in a TimeSeriesView's Channels menu.

#include <memory>

#include "io/dive_log.hpp"

namespace auvmag::widgets {

class TimeSeriesView;

/// The view keeps only a weak reference to the log: a channel picked after the log is gone
/// adds nothing.
void offerLogChannels(TimeSeriesView& view, const std::shared_ptr<const io::DiveLog>& log);

}  // namespace auvmag::widgets
