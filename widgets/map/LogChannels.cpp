#include "map/LogChannels.hpp"

#include <cmath>

namespace auvmag::widgets {
namespace {

struct StoredChannel {
  const char* name;
  const char* unit;
  std::vector<double> io::DiveLog::*member;
};

const StoredChannel kStored[] = {
    {"lat", "°", &io::DiveLog::lat_deg},         {"lon", "°", &io::DiveLog::lon_deg},
    {"depth", "m", &io::DiveLog::depth_m},       {"altitude", "m", &io::DiveLog::altitude_m},
    {"heading", "°", &io::DiveLog::heading_deg}, {"pitch", "°", &io::DiveLog::pitch_deg},
    {"roll", "°", &io::DiveLog::roll_deg},       {"mag_x", "nT", &io::DiveLog::mag_x_nT},
    {"mag_y", "nT", &io::DiveLog::mag_y_nT},     {"mag_z", "nT", &io::DiveLog::mag_z_nT},
    {"temp", "°C", &io::DiveLog::temp_degC},     {"f_ref", "nT", &io::DiveLog::f_ref_nT},
};

bool hasVectorField(const io::DiveLog& log) {
  return !log.mag_x_nT.empty() && !log.mag_y_nT.empty() && !log.mag_z_nT.empty();
}

}  // namespace

std::vector<ChannelInfo> numericChannels(const io::DiveLog& log) {
  std::vector<ChannelInfo> channels;
  if (log.size() == 0) return channels;
  channels.push_back({"time", "s"});
  for (const StoredChannel& c : kStored) {
    if ((log.*c.member).size() == log.size()) channels.push_back({c.name, c.unit});
  }
  if (hasVectorField(log)) channels.push_back({"mag_total", "nT"});
  return channels;
}

std::vector<double> channelValues(const io::DiveLog& log, const std::string& name) {
  if (log.size() == 0) return {};
  if (name == "time") {
    std::vector<double> elapsed_s(log.size());
    for (std::size_t i = 0; i < log.size(); ++i) elapsed_s[i] = log.time_s[i] - log.time_s[0];
    return elapsed_s;
  }
  if (name == "mag_total") {
    if (!hasVectorField(log)) return {};
    std::vector<double> total_nT(log.size());
    for (std::size_t i = 0; i < log.size(); ++i)
      total_nT[i] = std::sqrt(log.mag_x_nT[i] * log.mag_x_nT[i] +
                              log.mag_y_nT[i] * log.mag_y_nT[i] +
                              log.mag_z_nT[i] * log.mag_z_nT[i]);
    return total_nT;
  }
  for (const StoredChannel& c : kStored) {
    if (name == c.name) {
      const std::vector<double>& values = log.*c.member;
      return values.size() == log.size() ? values : std::vector<double>{};
    }
  }
  return {};
}

}  // namespace auvmag::widgets
