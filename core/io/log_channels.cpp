#include "io/log_channels.hpp"

#include <cmath>

namespace auvmag::io {
namespace {

struct StoredChannel {
  const char* name;
  const char* unit;
  std::vector<double> DiveLog::*member;
};

const StoredChannel kStored[] = {
    {"lat", "°", &DiveLog::lat_deg},         {"lon", "°", &DiveLog::lon_deg},
    {"depth", "m", &DiveLog::depth_m},       {"altitude", "m", &DiveLog::altitude_m},
    {"heading", "°", &DiveLog::heading_deg}, {"pitch", "°", &DiveLog::pitch_deg},
    {"roll", "°", &DiveLog::roll_deg},       {"mag_x", "nT", &DiveLog::mag_x_nT},
    {"mag_y", "nT", &DiveLog::mag_y_nT},     {"mag_z", "nT", &DiveLog::mag_z_nT},
    {"temp", "°C", &DiveLog::temp_degC},     {"f_ref", "nT", &DiveLog::f_ref_nT},
};

bool hasVectorField(const DiveLog& log) {
  return !log.mag_x_nT.empty() && !log.mag_y_nT.empty() && !log.mag_z_nT.empty();
}

}  // namespace

std::vector<ChannelInfo> numericChannels(const DiveLog& log) {
  std::vector<ChannelInfo> channels;
  if (log.size() == 0) return channels;
  channels.push_back({"time", "s"});
  for (const StoredChannel& c : kStored) {
    if ((log.*c.member).size() == log.size()) channels.push_back({c.name, c.unit});
  }
  if (hasVectorField(log)) channels.push_back({"mag_total", "nT"});
  return channels;
}

std::vector<double> channelValues(const DiveLog& log, const std::string& name) {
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
      total_nT[i] =
          std::sqrt(log.mag_x_nT[i] * log.mag_x_nT[i] + log.mag_y_nT[i] * log.mag_y_nT[i] +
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

}  // namespace auvmag::io
