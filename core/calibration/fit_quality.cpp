#include "calibration/fit_quality.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "calibration/fit.hpp"
#include "calibration/sphere_fit.hpp"
#include "common/error.hpp"
#include "common/statistics.hpp"

namespace auvmag::calibration {
namespace {

std::string nT(double value) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(value < 10.0 ? 2 : 1);
  s << value << " nT";
  return s.str();
}

void lower(FitQuality& q, Verdict at_best, std::string reason) {
  if (static_cast<int>(at_best) > static_cast<int>(q.verdict)) q.verdict = at_best;
  q.reasons.push_back(std::move(reason));
}

}  // namespace

std::string verdictName(Verdict verdict) {
  switch (verdict) {
    case Verdict::Good:
      return "good";
    case Verdict::Poor:
      return "poor";
    case Verdict::Failed:
      return "failed";
  }
  return "failed";
}

Verdict parseVerdict(std::string_view name) {
  for (Verdict v : {Verdict::Good, Verdict::Poor, Verdict::Failed}) {
    if (name == verdictName(v)) return v;
  }
  throw Error("unknown quality verdict '" + std::string(name) + "' (known: good, poor, failed)");
}

FitQuality judgeFit(const FitSamples& s, const FitResult& fit, const FitOptions& options) {
  FitQuality q;
  const std::size_t n = s.size();
  double rss_raw = 0, rss_cal = 0;
  std::vector<double> cal = fit.params.calibratedTotals(s.h_mes_nT);
  for (std::size_t i = 0; i < n; ++i) {
    const double raw = s.h_mes_nT[i].norm() - s.f_ref_nT[i];
    cal[i] -= s.f_ref_nT[i];
    rss_raw += raw * raw;
    rss_cal += cal[i] * cal[i];
  }
  q.raw_rms_nT = std::sqrt(rss_raw / double(n));
  q.calibrated_rms_nT = std::sqrt(rss_cal / std::max(1.0, double(n) - 9.0));
  double rss_sphere = std::numeric_limits<double>::quiet_NaN();
  q.sphere_rms_nT = rss_sphere;
  // The baseline takes any offset, even one beyond the fit's plausibility limit: a limit set
  // too tight must show as a failure, not hide it.
  try {
    q.sphere_rms_nT = fitOffsetOnly(s.h_mes_nT, s.f_ref_nT).residual_rms_nT;
    rss_sphere = q.sphere_rms_nT * q.sphere_rms_nT * std::max(1.0, double(n) - 3.0);
  } catch (const Error&) {
    // A rotation about one axis: no offset-only baseline, the observability warnings say why.
  }
  // Loggers that repeat a vector until the sensor's next reading would make every other step
  // zero: only steps between distinct readings count.
  std::vector<double> steps;
  steps.reserve(n);
  for (std::size_t i = 1; i < n; ++i) {
    if (s.h_mes_nT[i] != s.h_mes_nT[i - 1]) steps.push_back(cal[i] - cal[i - 1]);
  }
  q.noise_nT = 1.4826 * medianAbsoluteDeviation(std::move(steps)) / std::sqrt(2.0);

  if (!fit.isSolutionUsable()) lower(q, Verdict::Failed, "the solver failed: " + fit.message);
  // The 9-parameter model contains both baselines, so its least-squares residual can only be
  // above theirs when the solver did not reach the minimum (or a hold forbade it).
  if (rss_cal > rss_raw) {
    lower(q, Verdict::Failed,
          "the calibrated residual (RMS " + nT(q.calibrated_rms_nT) +
              ") is worse than no calibration (RMS " + nT(q.raw_rms_nT) + ")");
  }
  if (std::isfinite(rss_sphere) && rss_cal >= rss_sphere * (1.0 - 1e-9) &&
      rss_cal > 1e-6 * double(n)) {
    lower(q, Verdict::Failed,
          "the calibrated residual (RMS " + nT(q.calibrated_rms_nT) +
              ") is no better than fitting the offsets alone (RMS " + nT(q.sphere_rms_nT) + ")");
  }
  if (fit.termination == FitTermination::NoConvergence) {
    lower(q, Verdict::Poor,
          "the solver stopped after " + std::to_string(fit.iterations) +
              " iterations without converging");
  }
  const std::size_t undetermined = fit.observability.held_directions.size();
  std::string held;
  for (int k = 0; k < 9; ++k) {
    if (fit.observability.held[k])
      held += (held.empty() ? "" : ", ") + std::string(Olsen9::kNames[k]);
  }
  if (undetermined > 0) {
    lower(q, Verdict::Poor,
          std::to_string(undetermined) +
              " of the 9 parameter combinations are not determined by "
              "the manoeuvre and were held at their prior (involving " +
              held + "; see warnings)");
  } else if (!held.empty()) {
    lower(q, Verdict::Poor,
          held + " came out implausible and were held at the prior (see warnings)");
  }
  const double noise = std::max(q.noise_nT, options.sigma_floor_nT);
  if (q.calibrated_rms_nT > options.poor_noise_factor * noise) {
    std::ostringstream text;
    text.precision(1);
    text << std::fixed << "the calibrated residual (RMS " << nT(q.calibrated_rms_nT) << ") is "
         << q.calibrated_rms_nT / noise << " times the sensor noise (" << nT(noise)
         << ", from sample-to-sample differences): the model leaves a "
            "systematic error, or the reference does not describe the field at the sensor";
    lower(q, Verdict::Poor, text.str());
  }
  return q;
}

}  // namespace auvmag::calibration
