#include <catch2/catch.hpp>
#include <cmath>
#include <string>
#include <vector>

#include "io/log_channels.hpp"

using namespace auvmag::io;

namespace {

std::vector<std::string> names(const std::vector<ChannelInfo>& channels) {
  std::vector<std::string> out;
  for (const auto& c : channels) out.push_back(c.name + " " + c.unit);
  return out;
}

}  // namespace

TEST_CASE("numericChannels lists the log's channels in docs/spec.md §1 order with their units") {
  DiveLog log;
  log.time_s = {100.0, 100.5, 101.0};
  log.depth_m = {10, 11, 12};
  log.heading_deg = {0, 90, 180};
  REQUIRE(names(numericChannels(log)) ==
          std::vector<std::string>{"time s", "depth m", "heading °"});
  log.mag_x_nT = {3, 0, 1};
  log.mag_y_nT = {4, 0, 2};
  log.mag_z_nT = {0, 5, 2};
  REQUIRE(names(numericChannels(log)).back() == "mag_total nT");
  REQUIRE(numericChannels(DiveLog{}).empty());
}

TEST_CASE("channelValues: seconds since the first sample, |mag|, stored channels as they are") {
  DiveLog log;
  log.time_s = {100.0, 100.5, 101.0};
  log.depth_m = {10, 11, 12};
  log.mag_x_nT = {3, 0, 1};
  log.mag_y_nT = {4, 0, 2};
  log.mag_z_nT = {0, 5, 2};
  REQUIRE(channelValues(log, "time") == std::vector<double>{0.0, 0.5, 1.0});
  REQUIRE(channelValues(log, "mag_total") == std::vector<double>{5.0, 5.0, 3.0});
  REQUIRE(channelValues(log, "depth") == log.depth_m);
  REQUIRE(channelValues(log, "altitude").empty());
  REQUIRE(channelValues(log, "no such channel").empty());
}
