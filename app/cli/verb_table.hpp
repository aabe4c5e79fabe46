#pragma once
// The verbs of `auvmag` and the program that runs each. The front (`auvmag`, front.cpp) lists
// them in its help and execs the verb's program; each program registers its own verbs with the
// descriptions given here. The verbs are grouped by what they link, so that a verb loads only
// the shared libraries it uses (README "Speed": start-up): auvmag-core needs neither GDAL nor
// Qt, auvmag-maps reads and writes GeoTIFF and GeoPackage files (GDAL), auvmag-report draws
// with Qt GUI.

#include <cstring>

namespace auvmag::cli {

struct VerbInfo {
  const char* name;
  const char* description;
  /// File name of the program that runs the verb, beside `auvmag` or in its libexec folder.
  const char* program;
};

/// The first line of `auvmag --help` and of each program's.
inline constexpr char kTitle[] =
    "auvmag " AUVMAG_VERSION " - AUV magnetometer calibration and magnetic anomaly mapping";

/// The one option of `auvmag` before the verb, which every verb also takes.
inline constexpr char kQuietDescription[] = "No progress output on stderr";

inline constexpr char kCoreProgram[] = "auvmag-core";
inline constexpr char kMapsProgram[] = "auvmag-maps";
inline constexpr char kReportProgram[] = "auvmag-report";

inline constexpr VerbInfo kVerbs[] = {
    {"info", "Sample count, rate, time span, columns, gaps and bounding box of a dive log",
     kCoreProgram},
    {"igrf", "IGRF-14 field at a place and time: north east down total (nT)", kCoreProgram},
    {"simulate", "Synthetic AUV dive with known truth (log.csv, truth.json, truth.csv)",
     kCoreProgram},
    {"fom", "Calibration manoeuvres: `fom detect` finds candidates in a dive log", kCoreProgram},
    {"calibrate", "Fits the 9-parameter scalar calibration on manoeuvres and writes params.json",
     kCoreProgram},
    {"process", "Applies the calibration, low-passes, finds profiles and writes processed.csv",
     kCoreProgram},
    {"crossovers", "Crossover differences of a field between profiles and their statistics",
     kCoreProgram},
    {"level", "Tie-line levelling from the crossovers: anomaly_lev and per-profile corrections",
     kCoreProgram},
    {"grid", "Grids a field of processed.csv to a GeoTIFF (and a GeoPackage of the tracks)",
     kMapsProgram},
    {"targets", "Target list from processed.csv: analytic-signal picks, dipole fits, cables",
     kMapsProgram},
    {"continue", "Upward continuation of a GeoTIFF grid by a height (FFT)", kMapsProgram},
    {"transform", "Grid transforms: reduction to the pole, derivatives, analytic signal, tilt",
     kMapsProgram},
    {"run", "The whole chain from a project file: calibrate, process, crossovers, grid",
     kMapsProgram},
    {"report", "The client QA report (PDF) of a project: runs its chain, then draws the pages",
     kReportProgram},
};

/// The verb called `name`, or nullptr.
inline const VerbInfo* findVerb(const char* name) {
  for (const VerbInfo& verb : kVerbs) {
    if (std::strcmp(verb.name, name) == 0) return &verb;
  }
  return nullptr;
}

}  // namespace auvmag::cli
