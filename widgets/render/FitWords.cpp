#include "render/FitWords.hpp"

#include <QCoreApplication>

namespace auvmag::widgets {
QString fitStatusText(const calibration::FitResult& fit) {
  switch (fit.termination) {
    case calibration::FitTermination::Convergence:
      return QCoreApplication::translate("FitWords", "converged after %n iteration(s)", nullptr,
                                         fit.iterations);
    case calibration::FitTermination::NoConvergence:
      return QCoreApplication::translate(
          "FitWords", "stopped after %n iteration(s) without converging", nullptr, fit.iterations);
    case calibration::FitTermination::Failure:
      return QCoreApplication::translate("FitWords", "failed after %n iteration(s)", nullptr,
                                         fit.iterations);
    case calibration::FitTermination::Cancelled:
      return QCoreApplication::translate("FitWords", "cancelled after %n iteration(s)", nullptr,
                                         fit.iterations);
  }
  return QCoreApplication::translate("FitWords", "failed after %n iteration(s)", nullptr,
                                     fit.iterations);
}

QString verdictWord(calibration::Verdict verdict) {
  switch (verdict) {
    case calibration::Verdict::Good:
      return QCoreApplication::translate("FitWords", "good");
    case calibration::Verdict::Poor:
      return QCoreApplication::translate("FitWords", "poor");
    case calibration::Verdict::Failed:
      return QCoreApplication::translate("FitWords", "failed");
  }
  return QCoreApplication::translate("FitWords", "failed");
}

QString verdictText(const calibration::FitQuality& quality) {
  QString text =
      QCoreApplication::translate("FitWords", "Quality: %1.").arg(verdictWord(quality.verdict));
  for (const auto& reason : quality.reasons)
    text += QLatin1Char(' ') + QString::fromStdString(reason) + QLatin1Char('.');
  return text;
}

QString fomKindWord(calibration::FomKind kind) {
  switch (kind) {
    case calibration::FomKind::FigureEight:
      return QCoreApplication::translate("FitWords", "figure-8");
    case calibration::FomKind::Spins:
      return QCoreApplication::translate("FitWords", "spins");
    case calibration::FomKind::Squares:
      return QCoreApplication::translate("FitWords", "squares");
    case calibration::FomKind::Other:
      return QCoreApplication::translate("FitWords", "other");
  }
  return QCoreApplication::translate("FitWords", "other");
}

QColor verdictColour(calibration::Verdict verdict) {
  switch (verdict) {
    case calibration::Verdict::Good:
      return QColor(0x1b, 0x7f, 0x3b);
    case calibration::Verdict::Poor:
      return QColor(0xb3, 0x6b, 0x00);
    case calibration::Verdict::Failed:
      return QColor(0xc0, 0x1c, 0x28);
  }
  return Qt::black;
}

}  // namespace auvmag::widgets
