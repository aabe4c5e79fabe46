// Target detection against simulated dives with known sources (issue 15's accuracy): a 10 Hz
// NemoSens-like survey at 3 m altitude on lines 5 m apart, run through the chain as `auvmag
// run` does, then detectTargets on its 1.5 m grid.
#include <catch2/catch.hpp>
#include <cmath>

#include "common/error.hpp"
#include "detection_dive.hpp"
#include "gridding/utm.hpp"
#include "simulation/presets.hpp"
#include "targets/detect.hpp"
#include "targets/features.hpp"
#include "targets/pick.hpp"

using namespace auvmag;
using namespace auvmag::targets;

namespace {

/// Four isolated dipoles (two under lines, two between them, 9–20 nT peaks against ~0.3 nT
/// of noise in the filtered anomaly) and a cable across the lines, far from them.
simulation::SimulationConfig fiveMetreSurvey() {
  simulation::SimulationConfig c = simulation::preset("nemosens");
  c.survey.lines = 16;
  c.survey.line_length_m = 120;
  c.survey.line_spacing_m = 5;
  c.survey.tie_lines = 2;
  c.sources.clear();
  c.sources.push_back({"ring", 0.2, 0.25, true, 0.6, 4.0, {1.0, 0.5, 1.5}});
  c.sources.push_back({"anchor", 0.8, 0.3, false, 0.8, 6.0, {-1.5, 1.0, 0.5}});
  c.sources.push_back({"drum", 0.2, 0.75, false, 0.5, 3.0, {0.5, -1.0, 0.0}});
  c.sources.push_back({"shell", 0.8, 0.8, true, 1.0, 8.0, {0.0, 2.0, 2.0}});
  simulation::CableSource cable;
  cable.from_along = 0.45;
  cable.from_across = -0.2;
  cable.to_along = 0.6;
  cable.to_across = 1.2;
  c.cables = {cable};
  return c;
}

const testing::DetectionDive& fiveMetreDive() {
  static const testing::DetectionDive dive = testing::runChain(fiveMetreSurvey(), 21);
  return dive;
}

double distanceToCable(const testing::DetectionDive& d, double east_m, double north_m) {
  double best = INFINITY;
  for (const auto& s : d.sources)
    if (s.kind == "cable")
      best = std::min(best, std::hypot(s.east_m - east_m, s.north_m - north_m));
  return best;
}

/// Metres of survey line flown (the profiles' samples, end to end).
double lineLength_m(const processing::ProcessedSurvey& s, const gridding::Grid& g) {
  std::vector<double> e, n;
  gridding::toUtm({g.utm_zone, g.northern}, s.lat_deg, s.lon_deg, e, n);
  double length = 0;
  for (std::size_t i = 1; i < s.size(); ++i)
    if (s.line[i] >= 0 && s.line[i] == s.line[i - 1])
      length += std::hypot(e[i] - e[i - 1], n[i] - n[i - 1]);
  return length;
}

}  // namespace

TEST_CASE("isolated dipoles: position within 0.5 m, depth within 0.5 m, moment within 20 %") {
  const testing::DetectionDive& d = fiveMetreDive();
  const DetectionResult r = detectTargets(d.survey, d.grid, DetectionOptions{});
  CHECK(r.field == "anomaly");
  CHECK(r.threshold_nT_per_m == Approx(6 * r.noise_nT_per_m));
  std::size_t merged = 0;
  for (const Target& t : r.targets) merged += t.picks;
  CHECK(r.picks >= merged);
  REQUIRE(r.samples.size() == r.targets.size());
  for (const auto& truth : d.sources) {
    if (truth.kind == "cable") continue;
    DYNAMIC_SECTION(truth.name) {
      const Target* found = nullptr;
      for (const Target& t : r.targets)
        if (t.status != TargetStatus::Linear &&
            (!found ||
             std::hypot(t.easting_m - truth.east_m, t.northing_m - truth.north_m) <
                 std::hypot(found->easting_m - truth.east_m, found->northing_m - truth.north_m)))
          found = &t;
      REQUIRE(found);
      INFO("target " << found->id << " at " << found->easting_m << ", " << found->northing_m);
      CHECK(found->status == TargetStatus::Fitted);
      CHECK(std::hypot(found->easting_m - truth.east_m, found->northing_m - truth.north_m) < 0.5);
      CHECK(std::abs(found->depth_m - truth.depth_m) < 0.5);
      CHECK(std::abs(found->moment_Am2 / truth.moment_Am2 - 1) < 0.2);
      CHECK(found->explained > 0.8);
      CHECK(found->n_samples >= 20);
      // The simulated log has an altitude channel: the burial below the seabed is known.
      double burial_m = NAN;
      for (const auto& source : d.dive.config.sources)
        if (source.name == truth.name) burial_m = source.burial_m;
      REQUIRE(std::isfinite(found->burial_m));
      CHECK(std::abs(found->burial_m - burial_m) < 0.5);
      CHECK(std::isfinite(found->euler_depth_m));
      CHECK(std::abs(found->euler_depth_m - truth.depth_m) < 2.0);
    }
  }
}

TEST_CASE("a cable across the lines is one linear feature (or a few), with few false targets") {
  const testing::DetectionDive& d = fiveMetreDive();
  const DetectionResult r = detectTargets(d.survey, d.grid, DetectionOptions{});
  std::size_t linear = 0, cable_points = 0, false_targets = 0, cable_picks = 0;
  double cable_length_m = 0;
  for (const Target& t : r.targets) {
    const double to_cable_m = distanceToCable(d, t.easting_m, t.northing_m);
    if (t.status == TargetStatus::Linear) {
      ++linear;
      cable_picks += t.picks;
      cable_length_m += t.length_m;
      // Every vertex of its trace lies on the cable.
      for (const auto& v : t.trace_m) CHECK(distanceToCable(d, v[0], v[1]) < 3.0);
      CHECK(t.picks >= 4);
      CHECK(t.trace_m.size() == t.picks);
      continue;
    }
    double nearest_m = to_cable_m;
    for (const auto& s : d.sources)
      if (s.kind != "cable")
        nearest_m =
            std::min(nearest_m, std::hypot(s.east_m - t.easting_m, s.north_m - t.northing_m));
    if (to_cable_m < 3.0) ++cable_points;
    if (nearest_m > 3.0) ++false_targets;
  }
  const double line_km = lineLength_m(d.survey, d.grid) / 1000;
  INFO(linear << " linear features of " << cable_picks << " picks, " << cable_length_m << " m; "
              << cable_points << " point targets on the cable; " << false_targets
              << " false targets over " << line_km << " km of line");
  CHECK(linear >= 1);
  CHECK(linear <= 3);
  CHECK(cable_points <= 3);
  // The cable's analytic-signal ridge rises above 6 × the noise only in places: the chain
  // covers 30 m of the ~80 m the survey crosses, the rest are a few picks on the cable.
  CHECK(cable_length_m > 25);
  CHECK(static_cast<double>(false_targets) <= 3 * line_km);
}

TEST_CASE("known targets are matched to the nearest target with their distance") {
  const testing::DetectionDive& d = fiveMetreDive();
  const gridding::UtmZone zone{d.grid.utm_zone, d.grid.northern};
  std::vector<io::Target> known;
  for (const auto& s : d.sources) {
    if (s.name != "anchor" && s.name != "drum") continue;
    io::Target k{s.name};
    // Charted 1.2 m east of where it is.
    gridding::fromUtm(zone, s.east_m + 1.2, s.north_m, k.lat_deg, k.lon_deg);
    known.push_back(k);
  }
  io::Target far{"far away"};
  gridding::fromUtm(zone, d.grid.west_m - 200, d.grid.north_m + 200, far.lat_deg, far.lon_deg);
  known.push_back(far);
  DetectionOptions o;
  o.match_radius_m = 5;
  const DetectionResult r = detectTargets(d.survey, d.grid, o, known);
  REQUIRE(r.known.size() == 3);
  for (int k = 0; k < 2; ++k) {
    const KnownMatch& m = r.known[k];
    INFO(m.known.name);
    REQUIRE(m.target_id > 0);
    const Target& t = r.targets[m.target_id - 1];
    CHECK(t.id == m.target_id);
    CHECK(t.known_target == m.known.name);
    CHECK(t.known_distance_m == Approx(m.distance_m));
    CHECK(m.distance_m == Approx(1.2).margin(0.5));
  }
  CHECK(r.known[2].target_id == 0);
  CHECK(r.known[2].distance_m > 200);
}

TEST_CASE("detection reports progress, honours cancel and refuses what it cannot do") {
  const testing::DetectionDive& d = fiveMetreDive();
  double last = -1;
  bool monotonic = true;
  Progress progress([&](double f, const std::string&) {
    monotonic = monotonic && f >= last - 1e-12;
    last = f;
  });
  const DetectionResult r = detectTargets(d.survey, d.grid, DetectionOptions{}, {}, &progress);
  CHECK(monotonic);
  CHECK(last == Approx(1.0));
  // Ids 1, 2, … by decreasing analytic-signal peak; lat/lon where easting/northing are.
  for (std::size_t k = 0; k < r.targets.size(); ++k) {
    CHECK(r.targets[k].id == static_cast<int>(k) + 1);
    if (k > 0) CHECK(r.targets[k].peak_as_nT_per_m <= r.targets[k - 1].peak_as_nT_per_m);
    double e = 0, n = 0;
    gridding::toUtm({d.grid.utm_zone, d.grid.northern}, r.targets[k].lat_deg, r.targets[k].lon_deg,
                    e, n);
    CHECK(std::hypot(e - r.targets[k].easting_m, n - r.targets[k].northing_m) < 1e-3);
  }

  Progress cancelled([](double, const std::string&) {});
  cancelled.cancel();
  CHECK_THROWS_AS(detectTargets(d.survey, d.grid, DetectionOptions{}, {}, &cancelled), Cancelled);
  DetectionOptions missing;
  missing.field = "anomaly_lev";
  CHECK_THROWS_WITH(detectTargets(d.survey, d.grid, missing), Catch::Contains("anomaly_lev"));
  DetectionOptions bad;
  bad.sample_radius_m = 0;
  CHECK_THROWS_WITH(detectTargets(d.survey, d.grid, bad), Catch::Contains("sample_radius_m"));
  // A threshold above the map's maximum: no pick, no target, no failure.
  DetectionOptions high;
  high.threshold_nT_per_m = 1e6;
  CHECK(detectTargets(d.survey, d.grid, high).targets.empty());
}

TEST_CASE("the sample index finds exactly the samples a scan over all of them finds") {
  const testing::DetectionDive& d = fiveMetreDive();
  std::vector<double> e, n;
  gridding::toUtm({d.grid.utm_zone, d.grid.northern}, d.survey.lat_deg, d.survey.lon_deg, e, n);
  std::vector<std::uint8_t> usable(e.size());
  for (std::size_t i = 0; i < e.size(); ++i) usable[i] = d.survey.line[i] >= 0;
  const SampleIndex index(e, n, usable, 12);
  for (int k = 0; k < 25; ++k) {
    const double pe = d.grid.west_m + 7.3 * k, pn = d.grid.north_m - 5.1 * k;
    std::vector<std::size_t> brute;
    for (std::size_t i = 0; i < e.size(); ++i)
      if (usable[i] && std::hypot(e[i] - pe, n[i] - pn) <= 12) brute.push_back(i);
    CHECK(index.within(pe, pn, 12) == brute);
  }
}

TEST_CASE("the nemosens preset: the wreck and the objects under lines are found") {
  // The preset's lines are 20 m apart at 3 m altitude. The wreck (360 A·m², ~600 nT) is seen
  // on three lines and comes out as an isolated dipole should. Each small object lies under
  // one line and is seen on that line only, where a dipole to one side at a slant range is
  // as good as one below: the data place them within ~4 m (object-1 also sits 9 m from the
  // cable) and fix neither their depth nor their moment. object-4, between lines (10 m from
  // the nearest), gives ~0.5 nT there, under the noise, and is not found.
  const testing::DetectionDive d = testing::runChain(simulation::preset("nemosens"), 7);
  const DetectionResult r = detectTargets(d.survey, d.grid, DetectionOptions{});
  for (const auto& truth : d.sources) {
    if (truth.kind == "cable" || truth.name == "object-4") continue;
    DYNAMIC_SECTION(truth.name) {
      const Target* found = nullptr;
      double best_m = INFINITY;
      for (const Target& t : r.targets) {
        const double dist = std::hypot(t.easting_m - truth.east_m, t.northing_m - truth.north_m);
        // A one-line object's fit through the low-pass may not converge (a long valley along
        // the slant range): its pick still lists it where it is, unresolved.
        const bool listed = t.status == TargetStatus::Fitted ||
                            (truth.kind != "wreck" && t.status != TargetStatus::Linear);
        if (listed && dist < best_m) best_m = dist, found = &t;
      }
      REQUIRE(found);
      INFO("target " << found->id << ": " << best_m << " m off, depth " << found->depth_m << " for "
                     << truth.depth_m << ", moment " << found->moment_Am2 << " for "
                     << truth.moment_Am2);
      if (truth.kind == "wreck") {
        CHECK(found->id == 1);
        CHECK(best_m < 0.5);
        CHECK(std::abs(found->depth_m - truth.depth_m) < 0.5);
        CHECK(std::abs(found->moment_Am2 / truth.moment_Am2 - 1) < 0.2);
      } else {
        CHECK(best_m < 5.0);
      }
    }
  }
}
