#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/error.hpp"
#include "common/time.hpp"
#include "common/units.hpp"
#include "io/dive_log.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "simulation/write.hpp"
#include "test_output.hpp"

using namespace auvmag;
using namespace auvmag::simulation;

namespace {

// One simulation per preset, shared by the test cases (each takes ~0.1 s).
const SimulatedDive& dive(const std::string& name) {
  static std::map<std::string, SimulatedDive> cache;
  auto it = cache.find(name);
  if (it == cache.end()) it = cache.emplace(name, simulate(preset(name), 1)).first;
  return it->second;
}

double rawTotal(const io::DiveLog& log, std::size_t i) {
  return std::sqrt(log.mag_x_nT[i] * log.mag_x_nT[i] + log.mag_y_nT[i] * log.mag_y_nT[i] +
                   log.mag_z_nT[i] * log.mag_z_nT[i]);
}

double stddev(const std::vector<double>& x) {
  double s = 0, s2 = 0;
  for (double v : x) s += v;
  const double mean = s / x.size();
  for (double v : x) s2 += (v - mean) * (v - mean);
  return std::sqrt(s2 / x.size());
}

// STD of |H_mes| − F_IGRF over the manoeuvre: the "raw" figure of Oehler et al. 2024, Table 1.
double rawFomStd(const SimulatedDive& d) {
  const FomInterval& f = d.truth.foms.at(0);
  std::vector<double> e;
  for (std::size_t i = f.first; i <= f.last; ++i)
    e.push_back(rawTotal(d.log, i) - d.truth.igrf_f_nT[i]);
  return stddev(e);
}

std::filesystem::path outputDir(const std::string& name) {
  return auvmag::testing::freshOutputDir("simulation/" + name);
}

}  // namespace

TEST_CASE("the same seed gives byte-identical files and another seed other noise") {
  const SimulationConfig c = preset("nemosens");
  const SimulatedDive a = simulate(c, 42);
  const SimulatedDive b = simulate(c, 42);
  const SimulatedDive other = simulate(c, 43);
  const std::filesystem::path dir_a = outputDir("seed42a"), dir_b = outputDir("seed42b"),
                              dir_other = outputDir("seed43");
  writeSimulation(a, dir_a.string());
  writeSimulation(b, dir_b.string());
  writeSimulation(other, dir_other.string());
  for (const char* file : {"log.csv", "truth.json", "truth.csv"}) {
    const std::string ta = auvmag::testing::fileText(dir_a / file);
    REQUIRE(ta.size() > 1000);
    REQUIRE(ta == auvmag::testing::fileText(dir_b / file));
  }
  REQUIRE(auvmag::testing::fileText(dir_a / "log.csv") !=
          auvmag::testing::fileText(dir_other / "log.csv"));
  // Only the noise differs: the track and the truth are the same.
  REQUIRE(a.log.lat_deg == other.log.lat_deg);
  REQUIRE(a.truth.f_true_nT == other.truth.f_true_nT);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.log.size(); ++i)
    differing += a.log.mag_x_nT[i] != other.log.mag_x_nT[i];
  REQUIRE(differing == a.log.size());
}

TEST_CASE("the true Olsen parameters turn the noise-free output into |H_true|") {
  for (const std::string& name : presetNames()) {
    const SimulatedDive& d = dive(name);
    double worst = 0;
    for (std::size_t i = 0; i < d.log.size(); ++i) {
      const Eigen::Vector3d clean(d.truth.clean_x_nT[i], d.truth.clean_y_nT[i],
                                  d.truth.clean_z_nT[i]);
      worst =
          std::max(worst, std::abs(d.truth.olsen.calibratedTotal(clean) - d.truth.f_true_nT[i]));
    }
    INFO(name << ": worst |F_cal − F_true| = " << worst << " nT");
    REQUIRE(worst < 1e-6);
    // And the vehicle really distorts: the raw total is off by tens to hundreds of nT.
    REQUIRE(std::abs(rawTotal(d.log, 0) - d.truth.f_true_nT[0]) > 10.0);
  }
}

TEST_CASE("the true total field is IGRF + anomaly + diurnal sample by sample") {
  for (const std::string& name : presetNames()) {
    const SimulatedDive& d = dive(name);
    for (std::size_t i = 0; i < d.log.size(); i += 7) {
      REQUIRE(std::abs(d.truth.igrf_f_nT[i] + d.truth.anomaly_nT[i] + d.truth.diurnal_nT[i] -
                       d.truth.f_true_nT[i]) < 1e-7);
      REQUIRE(d.truth.igrf_f_nT[i] == Approx(46700).margin(500));  // off Toulon, 2024
    }
  }
}

TEST_CASE("raw FoM scatter of each preset lands within 25 percent of Oehler et al. 2024 Table 1") {
  const std::map<std::string, double> table = {
      {"nemosens", 40.0}, {"sentry", 100.0}, {"hugin", 120.0}};
  for (const auto& [name, target] : table) {
    const double s = rawFomStd(dive(name));
    INFO(name << ": raw STD over the FoM " << s << " nT, table " << target << " nT");
    REQUIRE(s > 0.75 * target);
    REQUIRE(s < 1.25 * target);
  }
}

TEST_CASE("the manoeuvres have the attitudes of their vehicles") {
  auto range = [](const SimulatedDive& d, const std::vector<double>& x) {
    const FomInterval& f = d.truth.foms.at(0);
    double lo = 1e9, hi = -1e9;
    for (std::size_t i = f.first; i <= f.last; ++i)
      lo = std::min(lo, x[i]), hi = std::max(hi, x[i]);
    return std::pair<double, double>(lo, hi);
  };
  const SimulatedDive& sentry = dive("sentry");
  for (const auto* x : {&sentry.log.pitch_deg, &sentry.log.roll_deg}) {
    const auto [lo, hi] = range(sentry, *x);
    REQUIRE(lo > -1.5);
    REQUIRE(hi < 1.5);
    REQUIRE(hi - lo > 1.0);  // level, not frozen
  }
  const auto [roll_lo, roll_hi] = range(dive("nemosens"), dive("nemosens").log.roll_deg);
  REQUIRE(roll_hi == Approx(25.0).margin(2.0));
  REQUIRE(roll_lo == Approx(-25.0).margin(2.0));
  const auto [pitch_lo, pitch_hi] = range(dive("hugin"), dive("hugin").log.pitch_deg);
  REQUIRE(pitch_hi == Approx(20.0).margin(2.0));
  REQUIRE(pitch_lo == Approx(-20.0).margin(2.0));
  // Every manoeuvre covers the full circle of headings, but squares with sharp corners.
  for (const std::string& name : presetNames()) {
    const SimulatedDive& d = dive(name);
    std::vector<bool> sector(36, false);
    for (std::size_t i = d.truth.foms[0].first; i <= d.truth.foms[0].last; ++i)
      sector[static_cast<int>(d.log.heading_deg[i] / 10)] = true;
    const auto filled = std::count(sector.begin(), sector.end(), true);
    INFO(name << ": " << filled << " of 36 sectors");
    // Squares fly four headings; turns at the corners sweep the rest, or, turned within a few
    // samples, leave most sectors empty.
    if (name == "squares-sharp") {
      REQUIRE(filled < 30);
      for (int k = 0; k < 4; ++k) REQUIRE(sector[9 * k]);
    } else {
      REQUIRE(filled == 36);
    }
  }
}

TEST_CASE("the log is a plausible dive in heading and rate and depth and altitude and size") {
  for (const std::string& name : presetNames()) {
    const SimulatedDive& d = dive(name);
    const io::DiveLog& log = d.log;
    INFO(name);
    REQUIRE(log.size() > 20000);
    REQUIRE(log.size() <= 60000);
    for (std::size_t i = 0; i < log.size(); ++i) {
      REQUIRE(log.heading_deg[i] >= 0.0);
      REQUIRE(log.heading_deg[i] < 360.0);
      REQUIRE(log.depth_m[i] > 10.0);
      REQUIRE(log.altitude_m[i] > 1.0);
      if (i > 0)
        REQUIRE(log.time_s[i] - log.time_s[i - 1] ==
                Approx(1.0 / d.config.sample_rate_Hz).margin(1e-6));
      if (log.line[i] >= 0)
        REQUIRE(log.altitude_m[i] == Approx(d.config.survey.altitude_m).margin(0.3));
    }
    REQUIRE(log.time_s.front() == 1714554000.0);  // 2024-05-01T09:00:00Z
    REQUIRE(log.lat_deg.front() == Approx(43.05).margin(1e-9));
    REQUIRE(log.lon_deg.front() == Approx(5.95).margin(1e-9));
  }
}

TEST_CASE("survey and tie lines are labelled and straight and cross each other") {
  const SimulatedDive& d = dive("nemosens");
  const auto& lines = d.truth.lines;
  REQUIRE(lines.size() == 13);
  REQUIRE(d.log.line_names.front() == "L1");
  REQUIRE(d.log.line_names.back() == "T3");
  std::vector<std::size_t> count(lines.size(), 0);
  for (std::size_t i = 0; i < d.log.size(); ++i) {
    if (d.log.line[i] < 0) continue;
    const LineTruth& l = lines[d.log.line[i]];
    ++count[d.log.line[i]];
    REQUIRE(std::abs(std::remainder(d.log.heading_deg[i] - l.heading_deg, 360.0)) < 1e-6);
  }
  for (std::size_t k = 0; k < lines.size(); ++k) {
    const double length_m = std::hypot(lines[k].end_north_m - lines[k].start_north_m,
                                       lines[k].end_east_m - lines[k].start_east_m);
    REQUIRE(static_cast<double>(count[k]) ==
            Approx(length_m / (d.config.vehicle.speed_mps / d.config.sample_rate_Hz)).margin(2));
  }
  // Survey lines and ties are perpendicular and every pair crosses inside both.
  int crossings = 0;
  for (const LineTruth& a : lines)
    for (const LineTruth& b : lines) {
      if (a.tie || !b.tie) continue;
      REQUIRE(std::abs(std::remainder(a.heading_deg - b.heading_deg, 180.0)) ==
              Approx(90.0).margin(1e-6));
      const double ax = a.end_north_m - a.start_north_m, ay = a.end_east_m - a.start_east_m;
      const double bx = b.end_north_m - b.start_north_m, by = b.end_east_m - b.start_east_m;
      const double den = ax * by - ay * bx;
      const double t =
          ((b.start_north_m - a.start_north_m) * by - (b.start_east_m - a.start_east_m) * bx) / den;
      const double u =
          ((b.start_north_m - a.start_north_m) * ay - (b.start_east_m - a.start_east_m) * ax) / den;
      crossings += t > 0 && t < 1 && u > 0 && u < 1;
    }
  REQUIRE(crossings == 30);
}

TEST_CASE("the wreck gives hundreds of nT above it while the manoeuvre sees no anomaly") {
  const SimulatedDive& d = dive("nemosens");
  const Dipole* wreck = nullptr;
  for (const Dipole& p : d.truth.dipoles)
    if (p.kind == "wreck") wreck = &p;
  REQUIRE(wreck != nullptr);
  double peak = 0, nearest = 1e9;
  for (std::size_t i = 0; i < d.log.size(); ++i) {
    // Metres from degrees near 43° N (to 0.5 %, ample within a few metres of the wreck).
    const double dn = (d.log.lat_deg[i] - wreck->lat_deg) * 111132.0;
    const double de =
        (d.log.lon_deg[i] - wreck->lon_deg) * 111132.0 * std::cos(auvmag::degToRad(43.05));
    const double dist = std::hypot(dn, de);
    nearest = std::min(nearest, dist);
    if (dist < 3.0) peak = std::max(peak, d.truth.anomaly_nT[i]);
  }
  REQUIRE(nearest < 1.0);  // a line passes over it
  REQUIRE(peak > 200.0);
  REQUIRE(peak < 2000.0);
  // The manoeuvres are flown where F_true is the IGRF to within the geological trend's ~1 nT.
  for (const std::string& name : presetNames()) {
    const SimulatedDive& p = dive(name);
    const FomInterval& f = p.truth.foms.at(0);
    for (std::size_t i = f.first; i <= f.last; ++i) {
      REQUIRE(std::abs(p.truth.anomaly_nT[i]) < 3.0);
      REQUIRE(std::abs(p.truth.diurnal_nT[i]) < 0.5);
    }
  }
  // Small objects and the cable are there: a dozen dipoles or more besides the wreck.
  REQUIRE(d.truth.dipoles.size() > 100);
}

TEST_CASE("truth.json holds the true Olsen parameters in params.json key style") {
  const SimulatedDive& d = dive("hugin");
  const nlohmann::json j = nlohmann::json::parse(truthJson(d));
  REQUIRE(j.at("model") == "olsen9");
  REQUIRE(j.at("preset") == "hugin");
  REQUIRE(j.at("seed") == 1);
  REQUIRE(j.at("sample_rate_Hz") == 20.0);
  for (int k = 0; k < 3; ++k) {
    REQUIRE(j.at("S").at(k).get<double>() == d.truth.olsen.S[k]);
    REQUIRE(j.at("u_deg").at(k).get<double>() == Approx(auvmag::radToDeg(d.truth.olsen.u_rad[k])));
    REQUIRE(j.at("O_nT").at(k).get<double>() == d.truth.olsen.O_nT[k]);
    REQUIRE(j.at("vehicle").at("hard_iron_nT").at(k).get<double>() ==
            d.config.vehicle.hard_iron_nT[k]);
  }
  REQUIRE(j.at("noise_floor_nT").get<double>() == d.truth.noise_floor_nT);
  REQUIRE(j.at("foms").size() == 1);
  REQUIRE(auvmag::parseIsoTime(j.at("foms")[0].at("start").get<std::string>()).value() ==
          Approx(d.truth.foms[0].start_s).margin(1e-3));
  REQUIRE(j.at("dipoles").size() == d.truth.dipoles.size());
  REQUIRE(j.at("lines").size() == 11);
  REQUIRE(j.at("lines")[10].at("kind") == "tie");
}

TEST_CASE("noise_floor_nT matches the measured total-field error of noise and tones") {
  for (const std::string& name : presetNames()) {
    const SimulatedDive& d = dive(name);
    std::vector<double> e(d.log.size());
    for (std::size_t i = 0; i < d.log.size(); ++i) {
      const Eigen::Vector3d h(d.log.mag_x_nT[i], d.log.mag_y_nT[i], d.log.mag_z_nT[i]);
      e[i] = d.truth.olsen.calibratedTotal(h) - d.truth.f_true_nT[i];
    }
    const double measured = stddev(e);
    INFO(name << ": noise floor " << d.truth.noise_floor_nT << " nT, measured " << measured
              << " nT");
    REQUIRE(d.truth.noise_floor_nT > 0.5);
    REQUIRE(measured == Approx(d.truth.noise_floor_nT).epsilon(0.03));
  }
}

TEST_CASE("the survey scales up with the number and length of lines") {
  SimulationConfig c = preset("sentry");
  c.survey.lines = 16;
  c.survey.line_length_m = 500;
  c.survey.tie_lines = 4;
  const SimulatedDive big = simulate(c, 5);
  REQUIRE(big.truth.lines.size() == 20);
  REQUIRE(big.log.size() > dive("sentry").log.size() + 16 * 500 * 10 - 10 * 250 * 10);
  // The wreck stays under a line and the manoeuvre stays clear of it.
  double peak = 0;
  for (double a : big.truth.anomaly_nT) peak = std::max(peak, a);
  REQUIRE(peak > 200.0);
  REQUIRE(rawFomStd(big) == Approx(rawFomStd(dive("sentry"))).epsilon(0.05));
}

TEST_CASE("an optional scalar reference gives f_ref without changing the vector data") {
  SimulationConfig c = preset("hugin");
  c.scalar_reference.enabled = true;
  const SimulatedDive d = simulate(c, 1);
  REQUIRE(d.log.mag_x_nT == dive("hugin").log.mag_x_nT);
  std::vector<double> e(d.log.size());
  for (std::size_t i = 0; i < e.size(); ++i) e[i] = d.log.f_ref_nT[i] - d.truth.f_true_nT[i];
  REQUIRE(stddev(e) == Approx(0.05).epsilon(0.05));
  REQUIRE(dive("hugin").log.f_ref_nT.empty());
}

TEST_CASE("log.csv reads back through the docs/spec.md §1 reader") {
  const SimulatedDive& d = dive("sentry");
  const std::filesystem::path dir = outputDir("sentry");
  writeSimulation(d, dir.string());
  const io::DiveLog back = io::readDiveLog({(dir / "log.csv").string()});
  REQUIRE(back.report.rows_skipped == 0);
  REQUIRE(back.size() == d.log.size());
  REQUIRE(back.line_names.size() == d.log.line_names.size());
  for (std::size_t i = 0; i < back.size(); i += 97) {
    REQUIRE(back.time_s[i] == Approx(d.log.time_s[i]).margin(1e-4));
    REQUIRE(back.lat_deg[i] == Approx(d.log.lat_deg[i]).margin(1e-8));
    REQUIRE(back.mag_x_nT[i] == Approx(d.log.mag_x_nT[i]).margin(6e-4));
    REQUIRE(back.mag_z_nT[i] == Approx(d.log.mag_z_nT[i]).margin(6e-4));
    REQUIRE(back.heading_deg[i] == Approx(d.log.heading_deg[i]).margin(6e-4));
    REQUIRE((back.line[i] < 0) == (d.log.line[i] < 0));
    if (back.line[i] >= 0)
      REQUIRE(back.line_names[back.line[i]] == d.log.line_names[d.log.line[i]]);
  }
  const std::string truth_csv = auvmag::testing::fileText(dir / "truth.csv");
  REQUIRE(truth_csv.rfind("time,f_true_nT,igrf_f_nT,anomaly_nT,diurnal_nT\n", 0) == 0);
}

TEST_CASE("simulation honours cancellation and refuses impossible configurations") {
  Progress progress;
  progress.cancel();
  REQUIRE_THROWS_AS(simulate(preset("nemosens"), 1, &progress), Cancelled);
  REQUIRE_THROWS_AS(preset("remus"), Error);
  SimulationConfig c = preset("nemosens");
  c.survey.lines = 0;
  REQUIRE_THROWS_AS(simulate(c, 1), Error);
  c = preset("nemosens");
  c.sample_rate_Hz = 0;
  REQUIRE_THROWS_AS(simulate(c, 1), Error);
}
