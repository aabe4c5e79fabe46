// Profile detection on the simulator's surveys, whose truth labels every line and tie line:
// with the line column stripped, the detector must find each of them (one detected profile
// covering ≥ 90 % of the line's samples) and put no profile inside the calibration manoeuvre.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <vector>

#include "common/units.hpp"
#include "processing/profiles.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"

using namespace auvmag::processing;

TEST_CASE("profiles: every simulated line and tie line is found, none in the manoeuvre") {
  for (const char* name : {"nemosens", "sentry", "hugin"}) {
    DYNAMIC_SECTION(name) {
      const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset(name), 7);
      const auto& log = dive.log;
      REQUIRE_FALSE(log.line.empty());
      const Profiles p = detectProfiles(log.time_s, log.lat_deg, log.lon_deg, log.pitch_deg);
      CHECK_FALSE(p.from_log);
      std::size_t ties = 0;
      for (std::size_t l = 0; l < dive.truth.lines.size(); ++l) {
        ties += dive.truth.lines[l].tie ? 1 : 0;
        std::map<std::int32_t, std::size_t> hits;
        std::size_t total = 0;
        for (std::size_t i = 0; i < log.size(); ++i) {
          if (log.line[i] != static_cast<std::int32_t>(l)) continue;
          ++total;
          if (p.line[i] >= 0) ++hits[p.line[i]];
        }
        std::size_t best = 0;
        std::int32_t best_id = -1;
        for (const auto& [id, count] : hits) {
          if (count > best) best = count, best_id = id;
        }
        INFO(name << " line " << dive.truth.lines[l].name << ": " << best << " of " << total
                  << " samples in detected profile " << best_id);
        REQUIRE(total > 0);
        CHECK(static_cast<double>(best) >= 0.9 * static_cast<double>(total));
      }
      CHECK(ties > 0);
      for (const auto& fom : dive.truth.foms) {
        std::size_t in_fom = 0;
        for (std::size_t i = fom.first; i <= fom.last; ++i) in_fom += p.line[i] >= 0 ? 1 : 0;
        INFO(name << ": " << in_fom << " manoeuvre samples on a detected profile");
        CHECK(in_fom == 0);
      }
      // Each detected profile is one true line (no profile runs through a turn into the next
      // line). The straight transits to and from the manoeuvre and the legs joining the tie
      // lines are straight runs too, but off the survey's axes or far shorter than its lines,
      // so none is a profile.
      std::size_t extra = 0;
      for (std::size_t k = 0; k < p.names.size(); ++k) {
        std::map<std::int32_t, std::size_t> truth_hits;
        std::size_t size = 0;
        for (std::size_t i = 0; i < log.size(); ++i) {
          if (p.line[i] != static_cast<std::int32_t>(k)) continue;
          ++size;
          ++truth_hits[log.line[i]];
        }
        std::size_t on_lines = 0, best = 0;
        for (const auto& [id, count] : truth_hits) {
          if (id >= 0) on_lines += count, best = std::max(best, count);
        }
        if (on_lines == 0) ++extra;
        INFO(name << " detected " << p.names[k] << ": " << size << " samples, " << on_lines
                  << " on true lines, " << best << " on the main one");
        CHECK(best == on_lines);
      }
      INFO(name << ": " << p.names.size() << " detected, " << dive.truth.lines.size()
                << " true lines, " << extra << " off the lines");
      CHECK(extra == 0);
      CHECK(p.names.size() == dive.truth.lines.size());
    }
  }
}

TEST_CASE("profiles: the log's line column wins, and a circle or a short run is no profile") {
  auvmag::io::DiveLog log;
  const double lat0 = 43.0, lon0 = 6.0, m_per_deg = 111195.0;
  // 60 s of a 25 m circle at 1.5 m/s, then 20 s straight (30 m: too short), 10 Hz.
  for (int i = 0; i < 800; ++i) {
    const double t = 0.1 * i;
    double e, n;
    if (t < 60) {
      e = 25 * std::cos(1.5 * t / 25), n = 25 * std::sin(1.5 * t / 25);
    } else {
      e = 25 * std::cos(1.5 * 60 / 25), n = 25 * std::sin(1.5 * 60 / 25) + 1.5 * (t - 60);
    }
    log.time_s.push_back(1.7e9 + t);
    log.lat_deg.push_back(lat0 + n / m_per_deg);
    log.lon_deg.push_back(lon0 + e / (m_per_deg * std::cos(auvmag::degToRad(lat0))));
  }
  const Profiles none = profilesOf(log);
  CHECK(none.names.empty());
  for (auto l : none.line) REQUIRE(l == -1);
  log.line.assign(log.size(), 0);
  log.line_names = {"L7"};
  const Profiles given = profilesOf(log);
  CHECK(given.from_log);
  REQUIRE(given.names == std::vector<std::string>{"L7"});
}
