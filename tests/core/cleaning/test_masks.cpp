// Each mask kind on a hand-made log: exactly the samples it should cover, and the errors
// that name the mask.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "cleaning/cleaning.hpp"
#include "common/error.hpp"

using namespace auvmag;
using namespace auvmag::cleaning;

namespace {

// Ten samples a second apart going east along 43° N, 0.001° of longitude each, diving 1 m a
// second from 5 m.
io::DiveLog tenSamples() {
  io::DiveLog log;
  for (int i = 0; i < 10; ++i) {
    log.time_s.push_back(1.7e9 + i);
    log.lat_deg.push_back(43.0);
    log.lon_deg.push_back(5.0 + 0.001 * i);
    log.depth_m.push_back(5.0 + i);
  }
  return log;
}

std::vector<std::size_t> covered(const std::vector<bool>& mask) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i]) out.push_back(i);
  }
  return out;
}

}  // namespace

TEST_CASE("masks: a time mask covers start_s ≤ time ≤ end_s") {
  const io::DiveLog log = tenSamples();
  Mask m;
  m.reason = "descent";
  m.start_s = 1.7e9 + 2.5;
  m.end_s = 1.7e9 + 5;
  CHECK(covered(maskSamples(m, log, {})) == std::vector<std::size_t>{3, 4, 5});
  m.end_s = m.start_s - 1;
  CHECK_THROWS_WITH(maskSamples(m, log, {}), Catch::Contains("time mask \"descent\""));
}

TEST_CASE("masks: a polygon mask covers the samples inside it") {
  const io::DiveLog log = tenSamples();
  Mask m;
  m.kind = MaskKind::Polygon;
  m.reason = "wreck";
  // A triangle whose east edge crosses the track between samples 6 and 7 (lon 5.0065).
  m.polygon_deg = {{42.99, 5.0015}, {43.01, 5.0015}, {43.0, 5.0065}, {42.99, 5.0065}};
  CHECK(covered(maskSamples(m, log, {})) == std::vector<std::size_t>{2, 3, 4, 5, 6});
  // Vertices in the other direction, the same inside.
  std::reverse(m.polygon_deg.begin(), m.polygon_deg.end());
  CHECK(covered(maskSamples(m, log, {})) == std::vector<std::size_t>{2, 3, 4, 5, 6});
  m.polygon_deg.resize(2);
  CHECK_THROWS_WITH(maskSamples(m, log, {}), Catch::Contains("at least 3 vertices"));
}

TEST_CASE("masks: a range mask on a log channel or a chain field, ends unbounded or not") {
  const io::DiveLog log = tenSamples();
  Mask m;
  m.kind = MaskKind::Range;
  m.reason = "too shallow";
  m.channel = "depth";
  m.max = 7.0;
  CHECK(covered(maskSamples(m, log, {})) == std::vector<std::size_t>{0, 1, 2});
  m.min = 8.0;
  m.max = std::numeric_limits<double>::infinity();
  CHECK(covered(maskSamples(m, log, {})) == std::vector<std::size_t>{3, 4, 5, 6, 7, 8, 9});

  const std::vector<double> cal = {1, 2, NAN, 4, 500, 6, 7, 8, 900, 10};
  m.channel = "tmi_cal";
  m.min = 100;
  CHECK(covered(maskSamples(m, log, {{"tmi_cal", &cal}})) == std::vector<std::size_t>{4, 8});
  m.channel = "altitude";
  CHECK_THROWS_WITH(maskSamples(m, log, {{"tmi_cal", &cal}}),
                    Catch::Contains("range mask \"too shallow\": no channel \"altitude\"") &&
                        Catch::Contains("tmi_cal"));
}
