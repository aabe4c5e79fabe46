#pragma once
// The verdict on a calibration (docs/spec.md §3.7): whether the 9-parameter solution is worth
// applying. A least-squares fit always returns numbers; this says whether they beat the two
// baselines any calibration must beat (no calibration, offsets alone) and whether the
// manoeuvre and the residual allow trusting all nine.

#include <string>
#include <string_view>
#include <vector>

namespace auvmag::calibration {

struct FitSamples;
struct FitResult;
struct FitOptions;

enum class Verdict {
  Good,    ///< beats both baselines, all 9 combinations determined, residual near the noise
  Poor,    ///< usable with care: some combination undetermined or a residual far above noise
  Failed,  ///< not better than offsets alone or than no calibration, or the solver failed
};

/// "good", "poor", "failed" (params.json "quality.verdict").
std::string verdictName(Verdict verdict);
/// Inverse of verdictName; throws Error naming the known words.
Verdict parseVerdict(std::string_view name);

struct FitQuality {
  Verdict verdict = Verdict::Good;
  /// Why the verdict is not good, one sentence each, with the numbers behind it.
  std::vector<std::string> reasons;
  /// Residual RMS of F − F_ref over the fitted samples, each over its own degrees of freedom:
  /// no calibration sqrt(RSS / n), offsets alone sqrt(RSS / (n − 3)) (NaN where the field
  /// directions do not determine an offset), the fit sqrt(RSS / (n − 9)).
  double raw_rms_nT = 0, sphere_rms_nT = 0, calibrated_rms_nT = 0;
  /// Sensor noise estimated from the calibrated residual's sample-to-sample differences:
  /// 1.4826 × MAD(Δr) / √2 (white noise doubles its variance in a difference; the slow
  /// anomaly, the model error and the reference's errors cancel).
  double noise_nT = 0;
};

/// Judges `fit` on the samples it was fitted to: a residual RMS above
/// FitOptions::poor_noise_factor times max(noise_nT, sigma_floor_nT) makes it poor at best.
FitQuality judgeFit(const FitSamples& samples, const FitResult& fit, const FitOptions& options);

}  // namespace auvmag::calibration
