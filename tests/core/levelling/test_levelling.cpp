#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <sstream>

#include "common/error.hpp"
#include "level_survey.hpp"
#include "levelling/levelling.hpp"
#include "test_output.hpp"

using namespace auvmag;
using namespace auvmag::levelling;
using crossovers::CrossoverResult;

namespace {

// A, B, C with crossings A−B = 2, B−C = 1, A−C = 4: no corrections close all three. By hand,
// minimising (2 − a + b)² + (1 − b + c)² + (4 − a + c)² gives a − b = 7/3, b − c = 4/3, so
// with a + b + c = 0: a = 2, b = −1/3, c = −5/3 (x2sys_solve -Ec prints the same).
CrossoverResult threeProfiles() {
  CrossoverResult r;
  r.field = "residual";
  r.line_names = {"A", "B", "C"};
  const auto add = [&](int a, int b, double t_a, double t_b, double d) {
    crossovers::Crossing c;
    c.line_a = a, c.line_b = b, c.time_a_s = t_a, c.time_b_s = t_b;
    c.value_a = 10 + d, c.value_b = 10;
    r.crossings.push_back(c);
  };
  add(0, 1, 0, 10, 2);
  add(1, 2, 5, 20, 1);
  add(0, 2, 8, 3, 4);
  return r;
}

// RMS of anomaly_lev − truth about its mean (the level is free) over the samples on profiles.
double rmsUpToConstant(const std::vector<double>& levelled, const std::vector<double>& truth) {
  double sum = 0, sum2 = 0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (std::isnan(levelled[i])) continue;
    const double e = levelled[i] - truth[i];
    sum += e, sum2 += e * e, ++n;
  }
  const double mean = sum / double(n);
  return std::sqrt(std::max(0.0, sum2 / double(n) - mean * mean));
}

}  // namespace

TEST_CASE("three profiles by hand: the mean held, then one profile held") {
  const CrossoverResult r = threeProfiles();
  const std::vector<double> t0{0, 0, 0};
  const LevelResult mean = solveLevelling(r, t0, {LevelModel::Constant, ""});
  REQUIRE(mean.corrections.size() == 3);
  CHECK(mean.corrections[0].offset_nT == Approx(2.0).margin(1e-12));
  CHECK(mean.corrections[1].offset_nT == Approx(-1.0 / 3).margin(1e-12));
  CHECK(mean.corrections[2].offset_nT == Approx(-5.0 / 3).margin(1e-12));
  CHECK(mean.corrections[0].crossings == 2);
  // Residuals −1/3, −1/3, +1/3: mean −1/9, sample STD sqrt(((2/9)² ·2 + (4/9)²)/2) = 0.3849.
  CHECK(mean.before.std_nT == Approx(1.5275).margin(1e-4));
  CHECK(mean.after.std_nT == Approx(std::sqrt(1.0 / 3 * 4.0 / 9)).margin(1e-9));
  CHECK(mean.after.mean_nT == Approx(-1.0 / 9).margin(1e-12));

  const LevelResult held = solveLevelling(r, t0, {LevelModel::Constant, "B"});
  CHECK(held.corrections[0].offset_nT == Approx(7.0 / 3).margin(1e-12));
  CHECK(held.corrections[1].offset_nT == 0.0);
  CHECK(held.corrections[2].offset_nT == Approx(-4.0 / 3).margin(1e-12));
  CHECK(held.warnings.empty());
}

TEST_CASE("a profile no crossing joins is left uncorrected and named") {
  CrossoverResult r = threeProfiles();
  r.line_names.push_back("D");
  r.line_names.push_back("E");
  crossovers::Crossing c;
  c.line_a = 3, c.line_b = 4, c.value_a = 5, c.value_b = 0;
  r.crossings.push_back(c);
  const LevelResult res = solveLevelling(r, {0, 0, 0, 0, 0}, {});
  CHECK(res.corrections[0].offset_nT == Approx(2.0).margin(1e-12));
  CHECK_FALSE(res.corrections[3].solved);
  CHECK(res.corrections[3].offset_nT == 0.0);
  CHECK(res.corrections[4].offset_nT == 0.0);
  REQUIRE(res.warnings.size() == 1);
  CHECK(res.warnings[0].find("2 profile(s)") != std::string::npos);
  CHECK(res.warnings[0].find("D, E") != std::string::npos);
  // Held at D, D's group is the main one.
  const LevelResult at_d = solveLevelling(r, {0, 0, 0, 0, 0}, {LevelModel::Constant, "D"});
  CHECK(at_d.corrections[4].offset_nT == Approx(-5.0).margin(1e-12));
  CHECK_FALSE(at_d.corrections[0].solved);
}

TEST_CASE("a hold_profile that is no profile or crosses none is refused") {
  CrossoverResult r = threeProfiles();
  CHECK_THROWS_WITH(solveLevelling(r, {0, 0, 0}, {LevelModel::Constant, "Z"}),
                    Catch::Contains("not a profile") && Catch::Contains("A, B, C"));
  r.line_names.push_back("lonely");
  CHECK_THROWS_WITH(solveLevelling(r, {0, 0, 0, 0}, {LevelModel::Constant, "lonely"}),
                    Catch::Contains("crosses no other profile"));
  CHECK_THROWS_WITH(parseModel("linear"), Catch::Contains("constant or drift"));
  CHECK(parseModel(modelName(LevelModel::Drift)) == LevelModel::Drift);
}

TEST_CASE("per-profile offsets are recovered, mean or one profile held") {
  const testing::LevelSurvey b = testing::makeLevelSurvey({});
  for (const std::string hold : {"", "T2"}) {
    const SurveyLevelling lev = levelSurvey(b.survey, {LevelModel::Constant, hold});
    CHECK(rmsUpToConstant(lev.anomaly_lev_nT, b.truth_nT) < 0.05);
    const std::vector<ProfileCorrection>& c = lev.result.corrections;
    const std::size_t held = b.survey.line_names.size() - 3;  // T2
    double worst = 0, sum = 0;
    for (std::size_t p = 0; p < c.size(); ++p) {
      const double expected = hold.empty() ? b.offset_nT[p] : b.offset_nT[p] - b.offset_nT[held];
      sum += c[p].offset_nT;
      if (!hold.empty()) worst = std::max(worst, std::abs(c[p].offset_nT - expected));
    }
    if (hold.empty()) {
      CHECK(std::abs(sum) < 1e-9);
    } else {
      CHECK(c[held].offset_nT == 0.0);
      CHECK(worst < 0.05);
    }
    CHECK(lev.result.after.std_nT < 0.1 * lev.result.before.std_nT);
  }
}

TEST_CASE("per-profile drifts are recovered by the drift model, not by the constant one") {
  testing::LevelSurveyPlan plan;
  plan.drift_sd_nT_per_s = 0.01;  // up to ~3 nT along a 270 s line
  // Straight profiles at constant speed leave a tilt of the survey undetermined (next test):
  // the speed varies here, and eight ties give each line eight crossings for its two unknowns.
  plan.speed_wobble = 0.5;
  plan.ties = 8;
  const testing::LevelSurvey b = testing::makeLevelSurvey(plan);
  const SurveyLevelling drift = levelSurvey(b.survey, {LevelModel::Drift, ""});
  CHECK(rmsUpToConstant(drift.anomaly_lev_nT, b.truth_nT) < 0.05);
  // A profile held at 0 is taken as drift-free: so it is in the data.
  plan.steady_profile = 2;
  const testing::LevelSurvey steady = testing::makeLevelSurvey(plan);
  const SurveyLevelling held = levelSurvey(steady.survey, {LevelModel::Drift, "L3"});
  CHECK(rmsUpToConstant(held.anomaly_lev_nT, steady.truth_nT) < 0.05);
  CHECK(held.result.corrections[2].drift_nT_per_s == 0.0);
  CHECK(held.result.corrections[2].offset_nT == 0.0);
  for (std::size_t p = 0; p < steady.drift_nT_per_s.size(); ++p) {
    CAPTURE(p);
    CHECK(held.result.corrections[p].drift_nT_per_s ==
          Approx(steady.drift_nT_per_s[p]).margin(5e-4));
  }
  const SurveyLevelling constant = levelSurvey(b.survey, {LevelModel::Constant, ""});
  CHECK(rmsUpToConstant(constant.anomaly_lev_nT, b.truth_nT) > 0.3);
}

TEST_CASE("at constant speed the drift model still closes the crossings, with small drifts") {
  testing::LevelSurveyPlan plan;
  plan.drift_sd_nT_per_s = 0.01;
  const testing::LevelSurvey b = testing::makeLevelSurvey(plan);
  const SurveyLevelling lev = levelSurvey(b.survey, {LevelModel::Drift, ""});
  CHECK(lev.result.after.std_nT < 0.05);
  for (const ProfileCorrection& c : lev.result.corrections) CHECK(std::abs(c.drift_nT_per_s) < 0.1);
}

TEST_CASE("anomaly_lev stays NaN where the residual or the anomaly is NaN and off profile") {
  testing::LevelSurvey b = testing::makeLevelSurvey({});
  b.survey.fields[2][10] = std::nan("");
  b.survey.line[11] = -1;
  b.survey.fields[4][13] = std::nan("");  // anomaly left out by cleaning
  const SurveyLevelling lev = levelSurvey(b.survey, {});
  CHECK(std::isnan(lev.anomaly_lev_nT[10]));
  CHECK(std::isnan(lev.anomaly_lev_nT[11]));
  CHECK(std::isfinite(lev.anomaly_lev_nT[12]));
  CHECK(std::isnan(lev.anomaly_lev_nT[13]));
}

TEST_CASE("the residual subtracts base_var when processed.csv has it") {
  testing::LevelSurvey b = testing::makeLevelSurvey({});
  b.survey.field_names.push_back("base_var");
  b.survey.fields.emplace_back(b.survey.size(), 7.5);
  const std::vector<double> r = levellingResidual(b.survey);
  CHECK(r[5] == Approx(b.survey.fields[2][5] - b.survey.fields[3][5] - 7.5).margin(1e-9));
}

TEST_CASE("corrections CSV: one row per profile, uncorrected ones with empty cells") {
  CrossoverResult r = threeProfiles();
  r.line_names.push_back("D");
  const LevelResult res = solveLevelling(r, {0, 0, 0, 1714554000}, {});
  const auto dir = testing::freshOutputDir("levelling/corrections_csv");
  writeCorrectionsCsv((dir / "c.csv").string(), res);
  std::ifstream in(dir / "c.csv");
  std::stringstream text;
  text << in.rdbuf();
  CHECK(text.str() ==
        "line,offset_nT,drift_nT_per_s,t0,crossings\n"
        "A,2.000000,0.000000000000,1970-01-01T00:00:00.000000Z,2\n"
        "B,-0.333333,0.000000000000,1970-01-01T00:00:00.000000Z,2\n"
        "C,-1.666667,0.000000000000,1970-01-01T00:00:00.000000Z,2\n"
        "D,,,2024-05-01T09:00:00.000000Z,0\n");
}
