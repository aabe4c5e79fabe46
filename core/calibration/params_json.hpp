#pragma once
// params.json (docs/spec.md §3): the calibration written by `auvmag calibrate` and read by
// `process`. The docs/spec.md §3 keys (model, S, u_deg, O_nT, sigma, reference, foms, warnings)
// hold the final solution; extra keys carry the evidence: correlation, observability, solver,
// software, strategy, per_fom (each FoM's own fit: the data of Oehler et al. 2024 Fig. 11),
// cross_validation and selected.

#include <string>
#include <vector>

#include "calibration/fom.hpp"
#include "calibration/fom_quality.hpp"
#include "calibration/multi_fom.hpp"
#include "calibration/olsen9.hpp"

namespace auvmag::calibration {

/// One entry of params.json's `foms`.
struct FomRecord {
  TimeInterval interval;
  std::size_t samples = 0;
  double std_raw_nT = 0, std_cal_nT = 0, p2p_raw_nT = 0, p2p_cal_nT = 0;
  double heading_effect_removed_pct = 0;  ///< NaN when the log has no heading
};

/// What `process` needs from params.json.
struct CalibrationParams {
  Olsen9 params;
  Olsen9 sigma;           ///< u in radians
  std::string reference;  ///< "IGRF-14" or "column"
  std::vector<FomRecord> foms;
  std::vector<std::string> warnings;
  /// The verdict; has_quality is false for files written before it existed.
  FitQuality quality;
  bool has_quality = false;
};

/// The JSON text of a calibration: `intervals` are the FoMs given to calibrateFoms (same
/// order), `inputs` the log files; `quality`, when given (one per FoM), goes into each foms
/// entry as "quality".
std::string paramsJsonText(const MultiFomResult& result, const std::vector<TimeInterval>& intervals,
                           Reference reference, const std::vector<std::string>& inputs,
                           const std::vector<FomQuality>* quality = nullptr);

/// Writes paramsJsonText atomically (common/atomic_file.hpp).
void writeParamsJson(const std::string& path, const MultiFomResult& result,
                     const std::vector<TimeInterval>& intervals, Reference reference,
                     const std::vector<std::string>& inputs,
                     const std::vector<FomQuality>* quality = nullptr);

/// A FoM's quality (fom_quality.hpp) as the JSON object `fom detect --json` lists.
std::string fomQualityJsonText(const FomQuality& quality);

/// Reads and validates params.json. Throws InputError naming the file and the key (or the
/// line and column of a JSON syntax error); Error when the file cannot be read.
CalibrationParams readParamsJson(const std::string& path);
/// As readParamsJson on text in memory; `name` is used in messages.
CalibrationParams parseParamsJson(const std::string& text, const std::string& name);

}  // namespace auvmag::calibration
