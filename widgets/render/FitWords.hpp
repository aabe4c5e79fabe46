#pragma once
// The calibration in the user's language, for the workstation and the QA report alike: the
// solver's status as a plain phrase (Ceres' status names stay in params.json), the
// calibration's verdict (docs/spec.md §3.7) and the kind of manoeuvre.

#include <QColor>
#include <QString>

#include "calibration/fit.hpp"
#include "calibration/fom_kind.hpp"

namespace auvmag::widgets {

/// "converged after 3 iterations", "stopped after 100 iterations without converging", …
QString fitStatusText(const calibration::FitResult& fit);
/// "good", "poor", "failed", translated.
QString verdictWord(calibration::Verdict verdict);
/// "Quality: poor. <reason> <reason>" (the reasons are core's English sentences, as the
/// warnings are).
QString verdictText(const calibration::FitQuality& quality);
/// "figure-8", "spins", "squares", "other", translated (fom detect's `kind`).
QString fomKindWord(calibration::FomKind kind);
/// Green, amber, red.
QColor verdictColour(calibration::Verdict verdict);

}  // namespace auvmag::widgets
