#include <catch2/catch.hpp>

#include "calibration/multi_fom.hpp"
#include "common/error.hpp"
#include "synthetic_fom.hpp"

using namespace auvmag::calibration;
using namespace auvmag::calibration::testing;

TEST_CASE("several FoMs: cross-validation, the odd one flagged, joint and best solutions") {
  const Olsen9 truth = trueParams();
  Olsen9 odd = truth;
  // The vehicle's permanent field changed (a payload swapped): all three offsets move.
  odd.O_nT += Eigen::Vector3d(180.0, -150.0, 120.0);
  std::vector<FitSamples> foms;
  for (unsigned seed : {31u, 32u, 33u})
    foms.push_back(makeSamples(Geometry::Figure8, 3000, truth, 1.0, seed));
  foms.push_back(makeSamples(Geometry::Figure8, 3000, odd, 1.0, 34));

  const MultiFomResult joint = calibrateFoms(foms, {}, Strategy::Joint);
  REQUIRE(joint.per_fom.size() == 4);
  for (int i = 0; i < 3; ++i) REQUIRE_FALSE(joint.per_fom[i].flagged);
  REQUIRE(joint.per_fom[3].flagged);
  REQUIRE_THAT(joint.per_fom[3].flag_reason, Catch::Contains("O1") && Catch::Contains("O2"));
  REQUIRE(joint.warnings.size() == 1);
  REQUIRE_THAT(joint.warnings[0], Catch::StartsWith("FoM 4 is inconsistent"));

  // Cross-validation: the diagonal is the noise; the odd FoM calibrates the others badly
  // and is badly calibrated by them.
  for (int i = 0; i < 4; ++i) REQUIRE(joint.cross_std_nT(i, i) == Approx(1.0).epsilon(0.1));
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) REQUIRE(joint.cross_std_nT(i, j) < 1.3);
    REQUIRE(joint.cross_std_nT(i, 3) > 20.0);
    REQUIRE(joint.cross_std_nT(3, i) > 20.0);
  }
  REQUIRE(joint.selected >= 0);
  REQUIRE(joint.selected < 3);

  REQUIRE(joint.solution == Solution::Joint);
  REQUIRE(solutionName(joint) == "joint");
  REQUIRE(joint.used_foms == std::vector<int>{0, 1, 2});
  REQUIRE(joint.final_fit.samples == 9000);
  REQUIRE((joint.final_fit.params.O_nT - truth.O_nT).norm() < 2.0);
  REQUIRE(joint.final_stats.size() == 4);
  REQUIRE(joint.final_stats[0].std_cal_nT == Approx(1.0).epsilon(0.1));
  REQUIRE(joint.final_stats[3].std_cal_nT > 20.0);

  const MultiFomResult best = calibrateFoms(foms, {}, Strategy::Best);
  REQUIRE(best.solution == Solution::OneFom);
  REQUIRE(solutionName(best) == "fom " + std::to_string(best.selected + 1));
  REQUIRE(best.final_fit.samples == 3000);
  REQUIRE(best.final_fit.params.vector() == best.per_fom[best.selected].fit.params.vector());
}

TEST_CASE("one FoM: its own fit is the solution whatever the strategy") {
  const std::vector<FitSamples> one = {
      makeSamples(Geometry::FullSphere, 1000, trueParams(), 0.0, 41)};
  const MultiFomResult r = calibrateFoms(one, {}, Strategy::Joint);
  REQUIRE(r.solution == Solution::OneFom);
  REQUIRE(solutionName(r) == "fom 1");
  REQUIRE(r.cross_std_nT.rows() == 1);
  REQUIRE((r.final_fit.params.vector() - trueParams().vector()).head<6>().cwiseAbs().maxCoeff() <
          1e-6);
  REQUIRE_THROWS_AS(calibrateFoms({}, {}, Strategy::Joint), auvmag::Error);
  REQUIRE_THROWS_AS(parseStrategy("median"), auvmag::Error);
}
