// Crossing detection on hand-worked geometry (positions placed in the UTM plane the detector
// projects to, so the expected crossings are known exactly) and on a simulated survey.
#include <GeographicLib/TransverseMercator.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "common/error.hpp"
#include "crossovers/crossovers.hpp"
#include "crossovers/statistics.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"

namespace xo = auvmag::crossovers;
using auvmag::processing::ProcessedSurvey;

namespace {

constexpr double kLat0 = 43.05, kLon0 = 5.95;  // UTM zone 31: central meridian 3°E
constexpr double kCentralMeridian = 3.0;
constexpr double kT0 = 1714554000;  // 2024-05-01T09:00:00Z
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const GeographicLib::TransverseMercator& utm() { return GeographicLib::TransverseMercator::UTM(); }

/// UTM coordinates (m) of the survey origin.
std::pair<double, double> originUtm() {
  double x = 0, y = 0, g = 0, k = 0;
  utm().Forward(kCentralMeridian, kLat0, kLon0, x, y, g, k);
  return {x, y};
}

/// A linear field of the UTM plane: f = a + b·east + c·north (nT, metres from the origin).
struct LinearField {
  double a = 47500, b = 0.05, c = -0.03;
  double at(double east_m, double north_m) const { return a + b * east_m + c * north_m; }
};

/// Builds a survey sample by sample: positions given in metres east/north of the origin in the
/// UTM plane, converted to lat/lon with the inverse projection.
struct SurveyBuilder {
  ProcessedSurvey s;
  LinearField field;

  SurveyBuilder() {
    s.field_names = {"anomaly"};
    s.fields.resize(1);
  }
  std::int32_t lineId(const std::string& name) {
    for (std::size_t k = 0; k < s.line_names.size(); ++k)
      if (s.line_names[k] == name) return static_cast<std::int32_t>(k);
    s.line_names.push_back(name);
    return static_cast<std::int32_t>(s.line_names.size() - 1);
  }
  void add(double time_s, double east_m, double north_m, std::int32_t line, double offset_nT) {
    const auto [x0, y0] = originUtm();
    double lat = 0, lon = 0, g = 0, k = 0;
    utm().Reverse(kCentralMeridian, x0 + east_m, y0 + north_m, lat, lon, g, k);
    s.time_s.push_back(time_s);
    s.lat_deg.push_back(lat);
    s.lon_deg.push_back(lon);
    s.depth_m.push_back(50);
    s.line.push_back(line);
    s.fields[0].push_back(line < 0 ? kNaN : field.at(east_m, north_m) + offset_nT);
  }
  /// A straight profile from (e0, n0) to (e1, n1) sampled every `step_s` at `speed_mps`.
  double straight(const std::string& name, double t0, double e0, double n0, double e1, double n1,
                  double offset_nT, double speed_mps = 1.5, double step_s = 1.0) {
    const std::int32_t id = lineId(name);
    const double length = std::hypot(e1 - e0, n1 - n0);
    const int steps = static_cast<int>(std::floor(length / (speed_mps * step_s)));
    for (int k = 0; k <= steps; ++k) {
      const double f = k * speed_mps * step_s / length;
      add(t0 + k * step_s, e0 + f * (e1 - e0), n0 + f * (n1 - n0), id, offset_nT);
    }
    return t0 + steps * step_s;
  }
};

}  // namespace

TEST_CASE("two straight profiles: position, times, values and difference are exact") {
  SurveyBuilder b;
  // E1 flies east along north = 30 m from east = −150.75 m at 1.5 m/s, 1 Hz: it passes
  // east = 0 at t = 100.5 s. N1 flies north along east = 0 from north = −45.375 m: it passes
  // north = 30 m at t = 50.25 s. N1 is flown first but E1 comes first in line_names.
  const double ta0 = kT0 + 1000, tb0 = kT0;
  b.lineId("E1");
  b.straight("N1", tb0, 0, -45.375, 0, 100, 7.0);
  b.straight("E1", ta0, -150.75, 30, 150, 30, -2.5);
  const xo::CrossoverResult r = xo::findCrossovers(b.s, "anomaly");
  REQUIRE(r.crossings.size() == 1);
  REQUIRE(r.skipped_nan == 0);
  const xo::Crossing& c = r.crossings[0];
  CHECK(r.line_names[c.line_a] == "E1");
  CHECK(r.line_names[c.line_b] == "N1");
  CHECK(c.time_a_s == Approx(ta0 + 100.5).margin(1e-6));
  CHECK(c.time_b_s == Approx(tb0 + 50.25).margin(1e-6));

  const auto [x0, y0] = originUtm();
  double lat = 0, lon = 0, g = 0, k = 0;
  utm().Reverse(kCentralMeridian, x0, y0 + 30, lat, lon, g, k);
  // 1e-8° ≈ 1 mm in latitude, 0.8 mm in longitude here.
  CHECK(c.lat_deg == Approx(lat).margin(1e-8));
  CHECK(c.lon_deg == Approx(lon).margin(1e-8));
  double x = 0, y = 0;
  utm().Forward(kCentralMeridian, c.lat_deg, c.lon_deg, x, y, g, k);
  CHECK(std::hypot(x - x0, y - (y0 + 30)) < 1e-3);

  const double f = b.field.at(0, 30);
  CHECK(c.value_a == Approx(f - 2.5).epsilon(1e-9));
  CHECK(c.value_b == Approx(f + 7.0).epsilon(1e-9));
  CHECK(c.difference() == Approx(-9.5).margin(1e-6));
}

TEST_CASE("a profile never crosses itself; crossing another twice gives two rows") {
  SurveyBuilder b;
  // U: out east along north = 0, up to north = 40 m, back west past its own start, then down
  // across its first leg (a self-crossing at (−20, 0)).
  double t = b.straight("U", kT0, -30, 0, 100.5, 0, 0);
  t = b.straight("U", t + 1, 100.5, 1.5, 100.5, 40, 0);
  t = b.straight("U", t + 1, 99, 40, -20, 40, 0);
  t = b.straight("U", t + 1, -20, 38.5, -20, -20, 0);
  b.straight("S", t + 100, 50.25, -30, 50.25, 60, 4);
  const xo::CrossoverResult r = xo::findCrossovers(b.s, "anomaly");
  REQUIRE(r.crossings.size() == 2);
  for (const xo::Crossing& c : r.crossings) {
    CHECK(r.line_names[c.line_a] == "U");
    CHECK(r.line_names[c.line_b] == "S");
    CHECK(c.difference() == Approx(-4).margin(1e-6));
  }
  // Sorted by time along U: the outbound leg (north = 0) first, then the return (north = 40).
  CHECK(r.crossings[0].time_a_s < r.crossings[1].time_a_s);
  CHECK(r.crossings[0].time_b_s < r.crossings[1].time_b_s);
}

TEST_CASE("parallel, collinear and degenerate segments give no crossing and no crash") {
  SurveyBuilder b;
  b.straight("A", kT0, 0, 0, 100, 0, 0);
  b.straight("B", kT0 + 200, 50, 0, 150, 0, 0);   // collinear, overlapping A
  b.straight("C", kT0 + 400, 0, 10, 100, 10, 0);  // parallel
  const std::int32_t d = b.lineId("D");           // one point, sampled repeatedly
  for (int k = 0; k < 5; ++k) b.add(kT0 + 600 + k, 20, 5, d, 0);
  const xo::CrossoverResult r = xo::findCrossovers(b.s, "anomaly");
  CHECK(r.crossings.empty());
  CHECK(r.skipped_nan == 0);
}

TEST_CASE("a crossing exactly at a sample of both profiles is found once") {
  SurveyBuilder b;
  b.straight("A", kT0, -30, 0, 30, 0, 1);  // samples at east = −30 + 1.5 k: 0 is one of them
  b.straight("B", kT0 + 100, 0, -15, 0, 15, 0);  // north = 0 is a sample too
  const xo::CrossoverResult r = xo::findCrossovers(b.s, "anomaly");
  REQUIRE(r.crossings.size() == 1);
  CHECK(r.crossings[0].time_a_s == Approx(kT0 + 20).margin(1e-6));
  CHECK(r.crossings[0].time_b_s == Approx(kT0 + 110).margin(1e-6));
  CHECK(r.crossings[0].difference() == Approx(1).margin(1e-6));
}

TEST_CASE("the end sample of a profile lying on another one is a crossing") {
  SurveyBuilder b;
  b.straight("A", kT0, -30, 0, 30, 0, 0);
  b.straight("B", kT0 + 100, 0.75, 15, 0.75, 0, 2);  // ends on A, between two A samples
  const xo::CrossoverResult r = xo::findCrossovers(b.s, "anomaly");
  REQUIRE(r.crossings.size() == 1);
  CHECK(r.crossings[0].time_a_s == Approx(kT0 + 20.5).margin(1e-6));
  CHECK(r.crossings[0].time_b_s == Approx(kT0 + 110).margin(1e-6));
}

TEST_CASE("samples on no profile and NaN positions join no segment") {
  SurveyBuilder b;
  b.straight("A", kT0, -30, 0, 30, 0, 0);
  // A transit (line −1) across A, then B whose only sample pair across A has a lost fix.
  b.add(kT0 + 100, 5, -10, -1, 0);
  b.add(kT0 + 101, 5, 10, -1, 0);
  b.straight("B", kT0 + 200, 10, -3, 10, 3, 0);
  b.s.lat_deg[b.s.size() - 3] = kNaN;  // the fix at north = 0
  const xo::CrossoverResult r = xo::findCrossovers(b.s, "anomaly");
  CHECK(r.crossings.empty());
}

TEST_CASE("NaN values at a crossing are skipped and counted") {
  SurveyBuilder b;
  b.straight("E1", kT0, -30, 0, 30, 0, 0);
  b.straight("N1", kT0 + 100, 0.75, -30, 0.75, 30, 0);
  b.straight("N2", kT0 + 200, 10.25, -30, 10.25, 30, 0);
  // E1's sample at east = 0 (k = 20) ends the segment N1 crosses.
  b.s.fields[0][20] = kNaN;
  const xo::CrossoverResult r = xo::findCrossovers(b.s, "anomaly");
  CHECK(r.skipped_nan == 1);
  REQUIRE(r.crossings.size() == 1);
  CHECK(r.line_names[r.crossings[0].line_b] == "N2");
  CHECK(xo::summarize(r).skipped_nan == 1);
}

TEST_CASE("bad input: unknown field, unequal columns, unnamed line id") {
  SurveyBuilder b;
  b.straight("A", kT0, -30, 0, 30, 0, 0);
  try {
    xo::findCrossovers(b.s, "tmi_filt");
    FAIL("no exception");
  } catch (const auvmag::Error& e) {
    CHECK(std::string(e.what()).find("anomaly") != std::string::npos);
  }
  ProcessedSurvey short_lat = b.s;
  short_lat.lat_deg.pop_back();
  CHECK_THROWS_AS(xo::findCrossovers(short_lat, "anomaly"), auvmag::Error);
  ProcessedSurvey bad_id = b.s;
  bad_id.line[3] = 5;
  CHECK_THROWS_AS(xo::findCrossovers(bad_id, "anomaly"), auvmag::Error);
  ProcessedSurvey empty;
  empty.field_names = {"anomaly"};
  empty.fields.resize(1);
  CHECK(xo::findCrossovers(empty, "anomaly").crossings.empty());
}

namespace {

struct SimulatedCase {
  auvmag::simulation::SimulatedDive dive;
  xo::TrackColumns columns(const std::vector<double>& value) const {
    xo::TrackColumns c;
    c.time_s = &dive.log.time_s;
    c.lat_deg = &dive.log.lat_deg;
    c.lon_deg = &dive.log.lon_deg;
    c.line = &dive.log.line;
    c.line_names = &dive.log.line_names;
    c.value = &value;
    return c;
  }
};

std::string pairName(const xo::CrossoverResult& r, const xo::Crossing& c) {
  return r.line_names[c.line_a] + "/" + r.line_names[c.line_b];
}

const SimulatedCase& simulated() {
  static const SimulatedCase sim{
      auvmag::simulation::simulate(auvmag::simulation::preset("nemosens"), 7)};
  return sim;
}

}  // namespace

TEST_CASE("simulated survey: every tie line crosses every survey line once") {
  const SimulatedCase& sim = simulated();
  const auto& plan = sim.dive.config.survey;
  const xo::CrossoverResult r =
      xo::findCrossovers(sim.columns(sim.dive.truth.anomaly_nT), "anomaly_true");
  // Parallel survey lines never meet and tie lines are parallel too.
  REQUIRE(r.crossings.size() == static_cast<std::size_t>(plan.lines * plan.tie_lines));
  std::set<std::pair<std::string, std::string>> pairs;
  for (const xo::Crossing& c : r.crossings) {
    const std::string a = r.line_names[c.line_a], b = r.line_names[c.line_b];
    CHECK(a[0] == 'L');
    CHECK(b[0] == 'T');
    pairs.insert({a, b});
  }
  CHECK(pairs.size() == r.crossings.size());
}

TEST_CASE("simulated survey: differences of the true field are what changed between passes") {
  const SimulatedCase& sim = simulated();
  const auto& truth = sim.dive.truth;
  // The two passes over a crossing are at the same place but not quite at the same depth (the
  // vehicle follows the seabed with a lag, a few mm to cm here), so the anomaly differs by its
  // vertical gradient times the depth difference. Near a dipole |dA/dz| <= 3|A|/r with r >= 3 m
  // (altitude plus burial), i.e. at most |A| per metre; elsewhere the differences are only the
  // interpolation error over 0.15 m sample steps.
  const xo::CrossoverResult anomaly = xo::findCrossovers(sim.columns(truth.anomaly_nT), "a");
  const xo::CrossoverResult depth = xo::findCrossovers(sim.columns(sim.dive.log.depth_m), "z");
  REQUIRE(depth.crossings.size() == anomaly.crossings.size());
  std::size_t tiny = 0;
  for (std::size_t k = 0; k < anomaly.crossings.size(); ++k) {
    const xo::Crossing& c = anomaly.crossings[k];
    const double dz_m = depth.crossings[k].difference();
    INFO(pairName(anomaly, c) << ": " << c.difference() << " nT, depth " << dz_m << " m");
    CHECK(std::abs(c.difference()) <= 0.005 + std::abs(c.value_a) * std::abs(dz_m));
    if (std::abs(c.difference()) < 0.005) ++tiny;
  }
  CHECK(tiny >= anomaly.crossings.size() - 3);

  // f_true = igrf_f + anomaly + diurnal sample by sample and the interpolation is linear, so the
  // differences add up. The IGRF's own difference is its secular variation between the passes
  // (~50 nT/yr, under 0.01 nT in hours) and its gradient over a few cm of depth.
  const xo::CrossoverResult total = xo::findCrossovers(sim.columns(truth.f_true_nT), "f");
  const xo::CrossoverResult diurnal = xo::findCrossovers(sim.columns(truth.diurnal_nT), "d");
  const xo::CrossoverResult igrf = xo::findCrossovers(sim.columns(truth.igrf_f_nT), "i");
  REQUIRE(total.crossings.size() == diurnal.crossings.size());
  REQUIRE(total.crossings.size() == igrf.crossings.size());
  double max_diurnal = 0;
  for (std::size_t k = 0; k < total.crossings.size(); ++k) {
    max_diurnal = std::max(max_diurnal, std::abs(diurnal.crossings[k].difference()));
    CHECK(std::abs(igrf.crossings[k].difference()) < 0.01);
    CHECK(total.crossings[k].difference() ==
          Approx(diurnal.crossings[k].difference() + anomaly.crossings[k].difference() +
                 igrf.crossings[k].difference())
              .margin(1e-6));
  }
  // Passes hours apart see the daily variation change by tenths of nT or more.
  CHECK(max_diurnal > 0.1);

  // White noise of σ on every sample: each interpolated value has variance σ²((1−t)² + t²),
  // 2/3 σ² on average, so differences scatter with STD ≈ √(4/3) σ = 1.15 σ.
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> noisy = truth.anomaly_nT;
  for (double& v : noisy) v += noise(rng);
  const xo::CrossoverSummary sn = xo::summarize(xo::findCrossovers(sim.columns(noisy), "n"));
  INFO("noisy: std " << sn.std_nT);
  CHECK(sn.std_nT > 0.75);
  CHECK(sn.std_nT < 1.6);
}

namespace {

// Three passes over the same three east and three north lines, each pass a few cm off the
// others and 10 nT above the one before, sampled every 0.15 m: the buckets hold the segments of
// every pass, as where a campaign's dives overlay the same lines.
SurveyBuilder overlaidPasses() {
  SurveyBuilder b;
  const double offsets_m[] = {0.0, 0.02, 0.05};
  double t = kT0;
  for (int pass = 0; pass < 3; ++pass) {
    const double d = offsets_m[pass];
    for (int k = 0; k < 3; ++k) {
      const std::string id = std::to_string(pass) + "/" + std::to_string(k);
      t = b.straight("E" + id, t + 10, -60, 20.0 * k - 20 + d, 60, 20.0 * k - 20 + d, 10.0 * pass,
                     1.5, 0.1);
      t = b.straight("N" + id, t + 10, 40.0 * k - 40 + d, -60, 40.0 * k - 40 + d, 60, 10.0 * pass,
                     1.5, 0.1);
    }
  }
  return b;
}

}  // namespace

TEST_CASE("overlaid passes: every east line crosses every north line once, parallels never") {
  const SurveyBuilder b = overlaidPasses();
  const xo::CrossoverResult r = xo::findCrossovers(b.s, "anomaly");
  // 9 east lines (3 per pass) × 9 north lines.
  REQUIRE(r.crossings.size() == 81);
  std::set<std::pair<std::int32_t, std::int32_t>> pairs;
  for (const xo::Crossing& c : r.crossings) {
    const std::string a = r.line_names[c.line_a], bn = r.line_names[c.line_b];
    INFO(a << " x " << bn);
    CHECK(a[0] != bn[0]);
    pairs.insert({c.line_a, c.line_b});
    // The field is linear: the difference is the passes' offsets apart.
    const int pass_a = a[1] - '0', pass_b = bn[1] - '0';
    CHECK(c.difference() == Approx(10.0 * (pass_a - pass_b)).margin(1e-4));
  }
  CHECK(pairs.size() == 81);
}

TEST_CASE("one crossing geometry reads every field as findCrossovers does, bit for bit") {
  SurveyBuilder b = overlaidPasses();
  b.s.field_names.push_back("tmi_filt");
  b.s.fields.push_back(b.s.fields[0]);
  for (double& v : b.s.fields[1]) v = 2 * v - 47000;
  const xo::CrossingGeometry geometry = xo::findCrossingGeometry(b.s);
  REQUIRE(geometry.points.size() == 81);
  // A NaN at the start of a crossing's segment: that crossing is skipped in tmi_filt alone.
  b.s.fields[1][geometry.points[0].i] = kNaN;
  for (const std::string field : {"anomaly", "tmi_filt", "depth"}) {
    INFO(field);
    const xo::CrossoverResult once = xo::findCrossovers(b.s, field);
    const xo::CrossoverResult shared = xo::crossingsAt(geometry, b.s, field);
    CHECK(shared.skipped_nan == once.skipped_nan);
    REQUIRE(shared.crossings.size() == once.crossings.size());
    for (std::size_t k = 0; k < once.crossings.size(); ++k) {
      const xo::Crossing &x = shared.crossings[k], &y = once.crossings[k];
      CHECK(x.line_a == y.line_a);
      CHECK(x.line_b == y.line_b);
      CHECK(x.time_a_s == y.time_a_s);
      CHECK(x.time_b_s == y.time_b_s);
      CHECK(x.lat_deg == y.lat_deg);
      CHECK(x.lon_deg == y.lon_deg);
      CHECK(x.value_a == y.value_a);
      CHECK(x.value_b == y.value_b);
    }
  }
  const xo::CrossoverResult filt = xo::crossingsAt(geometry, b.s, "tmi_filt");
  CHECK(filt.skipped_nan >= 1);
  CHECK(filt.crossings.size() + filt.skipped_nan == 81);
  CHECK(xo::crossingsAt(geometry, b.s, "anomaly").skipped_nan == 0);

  ProcessedSurvey other = b.s;
  other.time_s.pop_back();
  other.lat_deg.pop_back();
  other.lon_deg.pop_back();
  other.line.pop_back();
  other.fields[0].pop_back();
  CHECK_THROWS_AS(xo::crossingsAt(geometry, other, "anomaly"), auvmag::Error);
  CHECK_THROWS_AS(xo::crossingsAt(geometry, b.s, "tmi_cal"), auvmag::Error);
}
