// Detection with the dipole model through the processing's low-pass (DetectionOptions
// lowpass_Hz, order) against the unfiltered model, on a simulated 10 Hz dive at 3 m altitude
// on lines 5 m apart (detection_dive.hpp: the chain as `auvmag run` runs it, tmi_filt at
// 0.3 Hz), with six strong dipoles buried 0.3-1 m (3.3-4 m below the sensors).
#include <catch2/catch.hpp>
#include <cmath>

#include "common/error.hpp"
#include "detection_dive.hpp"
#include "simulation/presets.hpp"
#include "targets/detect.hpp"

using namespace auvmag;
using namespace auvmag::targets;

namespace {

simulation::SimulationConfig shallowSources() {
  simulation::SimulationConfig c = simulation::preset("nemosens");
  c.survey.lines = 16;
  c.survey.line_length_m = 120;
  c.survey.line_spacing_m = 5;
  c.survey.tie_lines = 2;
  c.sources.clear();
  c.cables.clear();
  const double burial_m[] = {0.3, 0.5, 1.0, 0.3, 0.6, 0.8};
  for (int k = 0; k < 6; ++k) {
    simulation::PointSource s;
    s.name = "s" + std::to_string(k);
    s.along_fraction = 0.15 + 0.14 * k;
    s.across_fraction = k % 2 == 0 ? 0.3 : 0.7;
    s.under_line = k % 3 == 0;
    s.burial_m = burial_m[k];
    s.induced_Am2 = 20 + 5 * k;
    s.remanent_ned_Am2 = {3.0 * (k % 3) - 3, 2.0, 1.0 * k};
    c.sources.push_back(s);
  }
  return c;
}

struct Bias {
  double h_m = 0, depth_m = 0, moment = 0, worst_h_m = 0, worst_depth_m = 0, worst_moment = 0;
};

/// The mean and worst errors of the targets nearest each source.
Bias errors(const testing::DetectionDive& d, const DetectionResult& r) {
  Bias b;
  int n = 0;
  for (const auto& truth : d.sources) {
    const Target* found = nullptr;
    double best = INFINITY;
    for (const Target& t : r.targets) {
      const double h = std::hypot(t.easting_m - truth.east_m, t.northing_m - truth.north_m);
      if (h < best) best = h, found = &t;
    }
    REQUIRE(found);
    const double depth = found->depth_m - truth.depth_m;
    const double moment = found->moment_Am2 / truth.moment_Am2 - 1;
    b.h_m += best, b.depth_m += depth, b.moment += moment, ++n;
    b.worst_h_m = std::max(b.worst_h_m, best);
    b.worst_depth_m = std::max(b.worst_depth_m, std::abs(depth));
    b.worst_moment = std::max(b.worst_moment, std::abs(moment));
  }
  b.h_m /= n, b.depth_m /= n, b.moment /= n;
  return b;
}

}  // namespace

TEST_CASE("detection with the low-passed model removes the filter's depth and moment bias") {
  const testing::DetectionDive d = testing::runChain(shallowSources(), 5);
  DetectionOptions options;
  const Bias with = errors(d, detectTargets(d.survey, d.grid, options));
  CAPTURE(with.h_m, with.depth_m, with.moment, with.worst_h_m, with.worst_depth_m,
          with.worst_moment);
  // Measured: 0.04 m, −0.02 m, −0.8 % on average; at worst 0.08 m, 0.07 m, 3 %.
  CHECK(with.worst_h_m < 0.15);
  CHECK(with.worst_depth_m < 0.15);
  CHECK(with.worst_moment < 0.06);
  CHECK(std::abs(with.depth_m) < 0.05);
  CHECK(std::abs(with.moment) < 0.02);
  // The unfiltered model on the same picks: +0.24 m deeper and +10 % stronger on average,
  // +0.35 m and +22 % at worst (the sources 0.3 m deep).
  options.lowpass_Hz = 0;
  const Bias without = errors(d, detectTargets(d.survey, d.grid, options));
  CAPTURE(without.h_m, without.depth_m, without.moment, without.worst_depth_m,
          without.worst_moment);
  CHECK(without.depth_m > 0.15);
  CHECK(without.moment > 0.05);
  CHECK(without.worst_depth_m > 0.25);
}

TEST_CASE("a low-pass at or above the survey's Nyquist frequency is refused before any fit") {
  const testing::DetectionDive d = testing::runChain(shallowSources(), 5);
  DetectionOptions options;
  options.lowpass_Hz = 6;
  CHECK_THROWS_WITH(detectTargets(d.survey, d.grid, options),
                    Catch::Contains("not below the survey's Nyquist frequency"));
  options.lowpass_Hz = -1;
  CHECK_THROWS_WITH(detectTargets(d.survey, d.grid, options), Catch::Contains("lowpass_Hz ≥ 0"));
  options.lowpass_Hz = 0.3;
  options.order = 0;
  CHECK_THROWS_WITH(detectTargets(d.survey, d.grid, options), Catch::Contains("order 1..20"));
}
