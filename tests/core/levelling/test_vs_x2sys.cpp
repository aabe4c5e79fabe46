// The corrections against GMT's x2sys_solve on the same crossings: the COE table is written
// in x2sys_list's text layout (values, then the two track names), solved by
// `gmt x2sys_solve -Ec` / `-Et`, and its table compared with solveLevelling's. For -Et the
// times are given from each profile's t0, so its a + b·t is our offset + drift·(t − t0).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "level_survey.hpp"
#include "levelling/levelling.hpp"
#include "test_output.hpp"

using namespace auvmag;
using namespace auvmag::levelling;

namespace {

bool haveGmt() { return std::system("command -v gmt >/dev/null 2>&1") == 0; }

struct GmtCorrection {
  double offset_nT = 0, drift = 0;
};

// Runs x2sys_solve on the crossings; weights are x2sys_solve's (it squares them).
std::map<std::string, GmtCorrection> x2sysSolve(const crossovers::CrossoverResult& r,
                                                const std::vector<double>& t0_s, bool drift,
                                                const std::vector<double>& gmt_weights,
                                                const std::string& dir) {
  {
    std::ofstream def(dir + "/lev.def");
    def << "# auvmag levelling comparison\n#x2sys -XY\n"
        << "x\ta\tN\t0\t1\t0\t%g\ny\ta\tN\t0\t1\t0\t%g\nz\ta\tN\t0\t1\t0\t%g\n";
    std::ofstream coe(dir + "/coe.txt");
    coe.precision(17);
    coe << "# Tag: LEV z\n";
    for (std::size_t k = 0; k < r.crossings.size(); ++k) {
      const crossovers::Crossing& c = r.crossings[k];
      if (drift)
        coe << c.time_a_s - t0_s[std::size_t(c.line_a)] << ' '
            << c.time_b_s - t0_s[std::size_t(c.line_b)] << ' ';
      coe << c.difference();
      if (!gmt_weights.empty()) coe << ' ' << gmt_weights[k];
      coe << ' ' << r.line_names[std::size_t(c.line_a)] << ' '
          << r.line_names[std::size_t(c.line_b)] << '\n';
    }
  }
  const std::string env = "cd '" + dir + "' && X2SYS_HOME='" + dir + "' ";
  REQUIRE(std::system((env + "gmt x2sys_init LEV -Dlev.def -F >init.log 2>&1").c_str()) == 0);
  const std::string solve = env + "gmt x2sys_solve coe.txt -Cz -TLEV " + (drift ? "-Et" : "-Ec") +
                            (gmt_weights.empty() ? "" : " -W") + " >solve.txt 2>solve.log";
  REQUIRE(std::system(solve.c_str()) == 0);
  std::map<std::string, GmtCorrection> out;
  std::ifstream in(dir + "/solve.txt");
  for (std::string line; std::getline(in, line);) {
    std::istringstream row(line);
    std::string track, column;
    GmtCorrection g;
    row >> track >> column >> g.offset_nT >> g.drift;  // drift: "b*((time-T))", read as b
    out[track] = g;
  }
  return out;
}

}  // namespace

TEST_CASE("corrections agree with gmt x2sys_solve -Ec and -Et within 0.01 nT") {
  if (!haveGmt()) {
    WARN(
        "gmt not found on PATH: the x2sys_solve comparison is skipped "
        "(packaging/install-deps.sh installs it)");
    return;
  }
  testing::LevelSurveyPlan plan;
  plan.drift_sd_nT_per_s = 0.01;
  plan.speed_wobble = 0.3;  // x2sys_solve has no answer for drifts at constant speed
  plan.noise_nT = 0.3;      // so that the least squares have residuals to balance
  const testing::LevelSurvey b = testing::makeLevelSurvey(plan);
  const SurveyLevelling lev = levelSurvey(b.survey, {});
  const crossovers::CrossoverResult& r = lev.residual_crossings;
  const std::vector<double> t0 = profileStartTimes(b.survey);
  REQUIRE(r.crossings.size() == 80);
  std::vector<double> weights, gmt_weights;
  for (std::size_t k = 0; k < r.crossings.size(); ++k) {
    weights.push_back(1.0 + double(k % 5));
    gmt_weights.push_back(std::sqrt(weights.back()));
  }
  for (const bool drift : {false, true}) {
    for (const bool weighted : {false, true}) {
      CAPTURE(drift, weighted);
      const auto dir = testing::freshOutputDir("levelling/x2sys_" + std::to_string(drift) +
                                               std::to_string(weighted));
      const auto gmt =
          x2sysSolve(r, t0, drift, weighted ? gmt_weights : std::vector<double>{}, dir.string());
      const LevelResult ours =
          solveLevelling(r, t0, {drift ? LevelModel::Drift : LevelModel::Constant, ""},
                         weighted ? weights : std::vector<double>{});
      REQUIRE(gmt.size() == ours.corrections.size());
      for (const ProfileCorrection& c : ours.corrections) {
        CAPTURE(c.line);
        const GmtCorrection& g = gmt.at(c.line);
        CHECK(c.offset_nT == Approx(g.offset_nT).margin(0.01));
        // The drift compared as the correction it makes at the profile's end (≤ 300 s).
        if (drift) CHECK(c.drift_nT_per_s * 300 == Approx(g.drift * 300).margin(0.01));
      }
    }
  }
}
