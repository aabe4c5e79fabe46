#include "io/plausibility.hpp"

#include <sstream>

namespace auvmag::io {

ValueRange plausibleRange(Channel channel, double max_field_nT) {
  switch (channel) {
    case Channel::mag_x:
    case Channel::mag_y:
    case Channel::mag_z:
      return {-max_field_nT, max_field_nT, "nT", "--max-field"};
    case Channel::f_ref:
      return {0.0, max_field_nT, "nT", "a total field is positive; --max-field"};
    case Channel::depth:
    case Channel::altitude:
      return {-100.0, 11000.0, "m", "the deepest ocean is 10,935 m"};
    case Channel::heading:
      return {-360.0, 360.0, "deg", "one turn either way"};
    case Channel::pitch:
      return {-90.0, 90.0, "deg", "pitch is an elevation angle"};
    case Channel::roll:
      return {-180.0, 180.0, "deg", "half a turn either way"};
    case Channel::temp:
      return {-40.0, 85.0, "degC", "a sensor's rated range"};
    case Channel::lat:
      return {-90.0, 90.0, "deg", "latitude"};
    case Channel::lon:
      return {-360.0, 360.0, "deg", "longitude"};
    case Channel::time:
    case Channel::line:
      break;
  }
  return {-1e308, 1e308, "", ""};
}

std::string implausibleMessage(Channel channel, double value, const ValueRange& range) {
  std::ostringstream s;
  s << channelName(channel) << ' ' << value << ' ' << range.unit << " is outside the plausible "
    << range.lo << " to " << range.hi << ' ' << range.unit << " (" << range.why << ")";
  return s.str();
}

}  // namespace auvmag::io
