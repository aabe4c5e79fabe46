// End to end on the simulator's presets (after Oehler et al. 2024, Table 1): calibrate on the
// manoeuvre the preset flew, against the IGRF (the manoeuvre is flown away from the anomalies
// and at the time the external variation is zero), then apply the calibration to the whole
// dive and compare with the true total field (which includes anomalies and diurnal variation:
// the calibration must not absorb or distort them).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <string>

#include "calibration/fom.hpp"
#include "calibration/fom_detect.hpp"
#include "calibration/multi_fom.hpp"
#include "common/statistics.hpp"
#include "common/time.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"

using namespace auvmag::calibration;

namespace {

struct Expect {
  const char* preset;
  double raw_std_nT;      ///< Oehler et al. 2024 Table 1, raw STD over the manoeuvre
  double max_cal_std_nT;  ///< after calibration, over the manoeuvre
  /// Sentry's level spins leave S3 and O3 undetermined (Oehler et al. 2024 §4.2): poor.
  Verdict verdict;
};

}  // namespace

TEST_CASE("presets: the calibration on the manoeuvre holds over the whole dive") {
  for (const Expect e :
       {Expect{"nemosens", 40.0, 2.0, Verdict::Good}, Expect{"sentry", 100.0, 6.0, Verdict::Poor},
        Expect{"hugin", 120.0, 6.0, Verdict::Good},
        // Not in the table: offsets of tens of µT make the raw scatter that large.
        Expect{"mems", 19700.0, 40.0, Verdict::Good}}) {
    DYNAMIC_SECTION(e.preset) {
      const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset(e.preset), 11);
      REQUIRE_FALSE(dive.truth.foms.empty());
      std::vector<FitSamples> foms;
      for (const auto& f : dive.truth.foms) {
        foms.push_back(extractSamples(dive.log, {f.start_s, f.end_s}, Reference::Igrf));
      }
      const MultiFomResult r = calibrateFoms(foms, {}, Strategy::Joint);
      const FitResult& fit = r.final_fit;
      std::string warnings;
      for (const auto& w : fit.warnings) warnings += "\n  " + w;
      INFO(e.preset << ": " << fit.briefReport() << warnings);
      REQUIRE(fit.isSolutionUsable());
      REQUIRE(fit.quality.verdict == e.verdict);
      REQUIRE(fit.quality.calibrated_rms_nT < fit.quality.sphere_rms_nT);

      const ResidualStats& st = r.final_stats[0];
      INFO("FoM STD raw " << st.std_raw_nT << " nT -> cal " << st.std_cal_nT << " nT");
      REQUIRE(st.std_raw_nT == Approx(e.raw_std_nT).epsilon(0.3));
      REQUIRE(st.std_cal_nT < e.max_cal_std_nT);

      std::vector<double> d;
      const auto& log = dive.log;
      for (std::size_t i = 0; i < log.size(); ++i) {
        const Eigen::Vector3d h(log.mag_x_nT[i], log.mag_y_nT[i], log.mag_z_nT[i]);
        const double f_true = dive.truth.f_true_nT[i];
        if (h.allFinite() && std::isfinite(f_true))
          d.push_back(fit.params.calibratedTotal(h) - f_true);
      }
      const double dive_std = auvmag::sampleStd(d);
      INFO("whole dive: STD(F_cal - F_true) " << dive_std << " nT, noise floor "
                                              << dive.truth.noise_floor_nT << " nT");
      REQUIRE(d.size() > log.size() * 9 / 10);
      // The MEMS sensor's own noise dominates its floor, so the calibration must reach it.
      REQUIRE(dive_std <=
              (e.preset == std::string("mems") ? 1.1 : 1.3) * dive.truth.noise_floor_nT);
    }
  }
}

TEST_CASE("presets: fom detect finds the manoeuvre flown as one, and only it") {
  for (const char* name : {"nemosens", "sentry", "hugin"}) {
    DYNAMIC_SECTION(name) {
      const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset(name), 11);
      const auto& truth = dive.truth.foms.at(0);
      const auto found = detectFoms(dive.log);
      // A figure-8's two circles, or consecutive spins, are one manoeuvre.
      REQUIRE(found.size() == 1);
      for (const auto& q : found) {
        INFO(auvmag::formatIsoTime(q.interval.start_s)
             << " to " << auvmag::formatIsoTime(q.interval.end_s));
        // Within the flown manoeuvre but for the turn towards the survey that may follow it.
        const double overlap_s =
            std::min(q.interval.end_s, truth.end_s) - std::max(q.interval.start_s, truth.start_s);
        REQUIRE(overlap_s >= 0.95 * q.duration_s);
        REQUIRE(overlap_s >= 0.8 * (truth.end_s - truth.start_s));
        REQUIRE(q.heading_coverage_deg >= 300.0);
        REQUIRE(q.footprint_m <= 200.0);
      }
    }
  }
}

TEST_CASE("presets: every preset calibrates below the offset-only fit, never failed") {
  for (const std::string& name : auvmag::simulation::presetNames()) {
    DYNAMIC_SECTION(name) {
      const auto dive = auvmag::simulation::simulate(auvmag::simulation::preset(name), 5);
      const auto& f = dive.truth.foms.front();
      const FitResult r =
          fitOlsen9(extractSamples(dive.log, {f.start_s, f.end_s}, Reference::Igrf));
      INFO(r.briefReport());
      REQUIRE(r.quality.verdict != Verdict::Failed);
      REQUIRE(r.quality.calibrated_rms_nT < r.quality.sphere_rms_nT);
      REQUIRE(r.quality.calibrated_rms_nT < 1.5 * r.quality.noise_nT);
    }
  }
}
