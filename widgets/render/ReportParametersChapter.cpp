// The final calibration parameters with their uncertainties, and which the data left undetermined.

#include "calibration/fit.hpp"
#include "calibration/multi_fom.hpp"
#include "calibration/olsen9_units.hpp"
#include "render/FitWords.hpp"
#include "render/ReportChapters.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class ParametersChapter {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  ParametersChapter(ReportPage& page, const report::ReportData& data) : page_(page), d_(data) {}

  void draw() {
    page_.newPage(tr("Calibration parameters"));
    page_.heading(tr("Final calibration parameters"));
    const auto& fit = d_.calibration.final_fit;
    page_.paragraph(tr("Model H_mes = S·P·H + O (Olsen et al. 2003). Reference: %1. Solution: %2 "
                       "(strategy %3). Residual RMS %4 nT over %5 samples; the fit %6.")
                        .arg(qs(d_.params.reference), qs(calibration::solutionName(d_.calibration)),
                             qs(calibration::strategyName(d_.calibration.strategy)),
                             num(fit.residual_std_nT, 2))
                        .arg(fit.samples)
                        .arg(fitStatusText(fit)),
                    8.5);
    page_.heading(tr("Quality verdict: %1").arg(verdictWord(fit.quality.verdict)), 11);
    page_.paragraph(
        tr("Residual RMS of F − F_ref: %1 nT uncalibrated, %2 nT with the offsets alone, %3 nT "
           "calibrated; sensor noise %4 nT (from sample-to-sample steps).")
            .arg(num(fit.quality.raw_rms_nT, 1), num(fit.quality.sphere_rms_nT, 1),
                 num(fit.quality.calibrated_rms_nT, 2), num(fit.quality.noise_nT, 2)),
        8.5);
    for (const auto& reason : fit.quality.reasons)
      page_.paragraph(QStringLiteral("• ") + qs(reason), 8.5);
    std::vector<QStringList> rows;
    const auto list = reportParameters(d_.params.params, d_.params.sigma);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const ReportParameter& p = list[k];
      const bool held = fit.observability.held[k];
      rows.push_back({p.name, num(p.value, p.decimals), num(p.sigma, p.decimals),
                      p.unit.isEmpty() ? tr("(none)") : p.unit,
                      held ? tr("not determined: held at its prior") : tr("determined")});
    }
    page_.table({tr("Parameter"), tr("Value"), tr("σ (1 sigma)"), tr("Unit"), tr("Status")}, rows,
                {25, 35, 35, 20, 65}, 9);
    page_.heading(tr("Calibration warnings"), 11);
    if (d_.params.warnings.empty()) page_.paragraph(tr("None."));
    for (const auto& w : d_.params.warnings) page_.paragraph(QStringLiteral("• ") + qs(w), 8.5);
  }

 private:
  ReportPage& page_;
  const report::ReportData& d_;
};

}  // namespace

std::vector<ReportParameter> reportParameters(const calibration::Olsen9& params,
                                              const calibration::Olsen9& sigma) {
  const QString degrees = QCoreApplication::translate("Report", "°");
  const QString nanotesla = QCoreApplication::translate("Report", "nT");
  const QString units[] = {QString(), degrees, nanotesla};
  std::vector<ReportParameter> out;
  for (int k = 0; k < calibration::Olsen9::kSize; ++k)
    out.push_back({QString::fromLatin1(calibration::Olsen9::kNames[k]), units[k / 3],
                   calibration::displayDecimals(k), calibration::displayValue(params, k),
                   calibration::displayValue(sigma, k)});
  return out;
}

void drawParametersChapter(ReportPage& page, const report::ReportData& data) {
  ParametersChapter(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
