#pragma once
// What kind of manoeuvre a stretch of log is, read from its heading history alone, so a
// detected candidate can be named as the plan named it (docs/spec.md §2 `fom detect`).

#include <vector>

namespace auvmag::calibration {

enum class FomKind {
  FigureEight,  ///< a full turn one way, then a full turn the other way
  Spins,        ///< two full turns or more in one sense
  Squares,      ///< the heading dwells on four headings a quarter turn apart
  Other,        ///< none of these: a single loop, or a sensor tumbled through every orientation
};

/// "figure8", "spins", "squares", "other": the `kind` of `fom detect`.
const char* fomKindName(FomKind kind);

/// Rules, in order, on the headings of the manoeuvre (degrees, unwrapped: continuous through
/// 360°, in time order, NaN where unknown) and the share of the sphere its offset-corrected
/// field directions cover:
/// 1. coverage of kTumbleCoverage or more → Other: no vehicle turning about its vertical does
///    that; it is a sensor tumbled by hand, whose heading proxy means nothing;
/// 2. the fourth circular moment |mean e^{4iψ}| at least kSquaresMoment, and a full turn (at
///    least kFullTurn_deg in one sense) making at least kSquaresOneSense of the heading's
///    travel → Squares: the moment is 1 for headings a quarter turn apart and about 0 for
///    headings spread evenly, as in a circle; squares are flown turning one way, which tells
///    them from a sensor set down by hand on a few headings, back and forth;
/// 3. one turn in one sense of kSpinsTurn_deg or more → Spins;
/// 4. two full turns, in opposite senses → FigureEight;
/// 5. else Other (a single loop among them).
/// A "turn" is a stretch of the heading between reversals of more than kReversal_deg, so the
/// straight legs of squares, and the swing of a heading proxy as the sensor pitches, do not
/// break it.
FomKind classifyFom(const std::vector<double>& unwrapped_heading_deg, double sphere_coverage);

inline constexpr double kTumbleCoverage = 0.5;
inline constexpr double kSquaresMoment = 0.35;
inline constexpr double kSquaresOneSense = 0.75;
inline constexpr double kSpinsTurn_deg = 600.0;
inline constexpr double kFullTurn_deg = 270.0;
inline constexpr double kReversal_deg = 90.0;

}  // namespace auvmag::calibration
