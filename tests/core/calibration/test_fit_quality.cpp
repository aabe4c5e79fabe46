// The verdict of docs/spec.md §3.7 on hand-made solutions whose residuals are known: the two
// baselines (no calibration, offsets alone), the noise estimate and the holds.
#include <catch2/catch.hpp>
#include <cmath>
#include <random>
#include <string>

#include "calibration/fit.hpp"
#include "calibration/fit_quality.hpp"
#include "calibration/sphere_fit.hpp"
#include "common/error.hpp"
#include "synthetic_fom.hpp"

using namespace auvmag::calibration;
using namespace auvmag::calibration::testing;

namespace {

bool says(const FitQuality& q, const std::string& text) {
  for (const auto& r : q.reasons) {
    if (r.find(text) != std::string::npos) return true;
  }
  return false;
}

// A converged solution with every combination determined, at `params`.
FitResult solutionAt(const Olsen9& params) {
  FitResult r;
  r.params = params;
  r.termination = FitTermination::Convergence;
  return r;
}

// A sensor with white noise on each component.
FitSamples noisySensor(const Olsen9& truth, double noise_nT) {
  FitSamples s = makeSamples(Geometry::FullSphere, 3000, truth, 0.0, 21);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, noise_nT);
  for (auto& h : s.h_mes_nT) h += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
  return s;
}

}  // namespace

TEST_CASE("verdict names round-trip; an unknown word is refused") {
  for (Verdict v : {Verdict::Good, Verdict::Poor, Verdict::Failed}) {
    CHECK(parseVerdict(verdictName(v)) == v);
  }
  CHECK(verdictName(Verdict::Poor) == "poor");
  CHECK_THROWS_WITH(parseVerdict("fine"), Catch::Contains("known: good, poor, failed"));
}

TEST_CASE("verdict: the true parameters are good; the noise is estimated from the steps") {
  const Olsen9 truth = trueParams();
  const FitSamples s = noisySensor(truth, 2.0);
  const FitQuality q = judgeFit(s, solutionAt(truth), FitOptions{});
  INFO(q.reasons.size());
  CHECK(q.verdict == Verdict::Good);
  CHECK(q.reasons.empty());
  // Radial noise of 2 nT per component is 2 nT on |H|: RMS and step estimate both near 2.
  CHECK(q.calibrated_rms_nT == Approx(2.0).epsilon(0.05));
  CHECK(q.noise_nT == Approx(2.0).epsilon(0.1));
  // Offsets alone leave the scale and angle errors: tens of nT.
  CHECK(q.raw_rms_nT > q.sphere_rms_nT);
  CHECK(q.sphere_rms_nT > 10.0);
}

TEST_CASE("verdict: no better than offsets alone, or than no calibration, is failed") {
  // A sensor with an offset alone, for which offsets alone are the answer.
  const Eigen::Vector3d offset(2000.0, -1500.0, 800.0);
  Olsen9 offset_only;
  offset_only.O_nT = offset;
  const FitSamples s = noisySensor(offset_only, 2.0);
  SECTION("the offset-only solution itself: equal, not better") {
    Olsen9 sphere;
    sphere.O_nT = fitOffsetOnly(s.h_mes_nT, s.f_ref_nT).offset_nT;
    const FitQuality q = judgeFit(s, solutionAt(sphere), FitOptions{});
    CHECK(q.verdict == Verdict::Failed);
    CHECK(says(q, "no better than fitting the offsets alone"));
  }
  SECTION("the prior: no calibration at all") {
    const FitQuality q = judgeFit(s, solutionAt(Olsen9{}), FitOptions{});
    CHECK(q.verdict == Verdict::Failed);
    CHECK(says(q, "no better than fitting the offsets alone"));
    CHECK_FALSE(says(q, "worse than no calibration"));
  }
  SECTION("a scale 5 % off makes it worse than no calibration") {
    Olsen9 wrong;
    wrong.S = {1.05, 1.05, 1.05};
    const FitQuality q = judgeFit(s, solutionAt(wrong), FitOptions{});
    CHECK(q.verdict == Verdict::Failed);
    CHECK(says(q, "worse than no calibration"));
  }
  SECTION("a solver failure") {
    FitResult r = solutionAt(offset_only);
    r.termination = FitTermination::Failure;
    r.message = "numerical failure";
    const FitQuality q = judgeFit(s, r, FitOptions{});
    CHECK(q.verdict == Verdict::Failed);
    CHECK(says(q, "the solver failed: numerical failure"));
  }
}

TEST_CASE("verdict: a residual far above the noise, or a held combination, is poor") {
  Olsen9 truth = trueParams();
  SECTION("a slow 40 nT error in the reference, 1 nT noise") {
    // The smooth attitudes of a figure 8, so neighbouring samples share their model error.
    FitSamples s = makeSamples(Geometry::Figure8, 3000, truth, 0.0, 9);
    std::mt19937 rng(2);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (std::size_t i = 0; i < s.size(); ++i) {
      s.f_ref_nT[i] += 40.0 * std::sin(2.0 * M_PI * double(i) / 1500.0) + noise(rng);
    }
    const FitResult r = fitOlsen9(s);
    CHECK(r.quality.verdict == Verdict::Poor);
    CHECK(says(r.quality, "times the sensor noise"));
    CHECK(r.quality.noise_nT == Approx(1.0).epsilon(0.15));
    FitOptions lenient;
    lenient.poor_noise_factor = 100.0;
    CHECK_FALSE(says(fitOlsen9(s, lenient).quality, "times the sensor noise"));
  }
  SECTION("a level spin leaves S3 and O3 undetermined") {
    const FitResult r = fitOlsen9(makeSamples(Geometry::LevelSpin, 2000, truth, 0.5, 4));
    CHECK(r.quality.verdict == Verdict::Poor);
    CHECK(says(r.quality, "not determined by the manoeuvre"));
    CHECK(r.quality.calibrated_rms_nT < r.quality.raw_rms_nT);
  }
  SECTION("a full sphere with noise is good, below both baselines") {
    const FitResult r = fitOlsen9(makeSamples(Geometry::FullSphere, 2000, truth, 1.0, 4));
    CHECK(r.quality.verdict == Verdict::Good);
    CHECK(r.quality.calibrated_rms_nT < r.quality.sphere_rms_nT);
  }
  FitOptions bad;
  bad.poor_noise_factor = 0.0;
  CHECK_THROWS_WITH(fitOlsen9(makeSamples(Geometry::FullSphere, 100, truth, 1.0, 4), bad),
                    Catch::Contains("poor-noise factor"));
}
