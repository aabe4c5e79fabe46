#pragma once
// The line colours of every plot: the Okabe–Ito palette (Okabe & Ito 2008, "Color Universal
// Design"), whose eight colours stay distinct for the common colour-vision deficiencies, and
// the colour each kind of series takes so that raw, calibrated, reference and filtered lines
// never look alike in one panel.

#include <QColor>

namespace auvmag::widgets {

enum class SeriesRole {
  Raw,              ///< measured, before calibration
  Calibrated,       ///< after calibration (and the anomaly derived from it)
  Reference,        ///< IGRF or a base-station f_ref
  FilteredPreview,  ///< the low-pass preview of the processing settings
  Heading,
  Pitch,
  Roll,
  Depth,
  Seabed,  ///< depth + altitude
};

/// Okabe–Ito without its yellow (unreadable on white), cycled by index: blue, orange, bluish
/// green, vermillion, reddish purple, sky blue, black.
QColor okabeIto(int index);

QColor seriesColour(SeriesRole role);

/// The colour of a campaign's dive `index` on the dark map: Okabe–Ito without its black, then
/// the same six lighter, then darker, so that a dozen dives stay apart.
QColor diveColour(int index);

}  // namespace auvmag::widgets
