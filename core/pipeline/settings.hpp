#pragma once
// The settings of each step of the chain, as project.json groups them (docs/spec.md §7):
// every entry point (auvmag run, the CLI verbs, the workstation) fills these and calls the
// step functions of core/pipeline, so one setting has one name and one meaning everywhere.

#include <string>
#include <vector>

#include "calibration/fom.hpp"
#include "calibration/multi_fom.hpp"
#include "gridding/interpolate.hpp"
#include "levelling/levelling.hpp"
#include "levelling/micro.hpp"
#include "processing/process.hpp"
#include "targets/detect.hpp"
#include "transforms/transforms.hpp"

namespace auvmag::pipeline {

/// project.json "calibration"; `auvmag calibrate`.
struct CalibrationSettings {
  /// The manoeuvres to fit; with detect_foms, those `fom detect` finds are added.
  std::vector<calibration::TimeInterval> foms;
  bool detect_foms = false;
  calibration::Reference reference = calibration::Reference::Igrf;
  calibration::FitOptions fit;
  calibration::Strategy strategy = calibration::Strategy::Joint;
  /// Apply and write a calibration whose verdict is failed (docs/spec.md §3.7) instead of
  /// stopping: for inspecting it, never for a client's product.
  bool accept_failed = false;
  /// A params.json (absolute) applied as it is instead of a fit: a campaign's dive flown
  /// without FoMs of its own (project.json calibration.params). The other keys are unused.
  std::string params;
};

/// project.json "processing"; `auvmag process`. options.base_station is set by the step from
/// base_station, never by the caller.
struct ProcessSettings {
  processing::ProcessOptions options;
  std::string base_station;  ///< IAGA-2002 file, empty = none
};

/// project.json "crossovers"; `auvmag crossovers --field`.
struct CrossoverSettings {
  /// One table per field (the paper's Table 2 is raw / calibrated / filtered).
  std::vector<std::string> fields{"tmi_raw", "tmi_cal", "tmi_filt", "anomaly"};
};

/// project.json "levelling"; `auvmag level`. Absent from project.json = no levelling: no
/// anomaly_lev column, no corrections product.
struct LevellingSettings {
  bool enabled = false;
  levelling::LevelOptions options;
  /// Applied to the grid in the grid step when micro.enabled (and levelling is on).
  levelling::MicroLevelling micro;
};

/// project.json "grid"; `auvmag grid`.
struct GridSettings {
  std::string field = "anomaly";
  gridding::GridOptions options{1.5};  ///< ~1.5 m cells, as Oehler et al. 2024 grid
};

/// project.json "transforms"; `auvmag transform --op`. Each op's grid of the product grid is
/// written beside it as <grid stem>_<op>.tif (anomaly_rtp.tif, …); the RTP's main field is the
/// IGRF's at the grid's centre and the survey's mid time.
struct TransformSettings {
  std::vector<transforms::Transform> ops;
};

/// project.json "target_detection"; `auvmag targets`. Absent = no detection, no targets.csv.
struct TargetDetectionSettings {
  bool enabled = false;
  targets::DetectionOptions options;
  /// The analyst's verdicts (workstation ▸ Targets), applied to the picks by position.
  std::vector<targets::TargetReview> reviews;
  /// How far (m) a review may lie from its target and still apply to it.
  double review_tolerance_m = 1.5;
};

}  // namespace auvmag::pipeline
