#pragma once
// The client QA report as a PDF (A4, 300 dpi, QPdfWriter): title page with the settings, one
// page per calibration manoeuvre (track, attitude, residual raw and calibrated: Oehler et al.
// 2024 Figs 4, 8, 10), the parameters with their uncertainties, the stability figure (Fig. 11)
// and cross-validation, Tables 1 and 2 with a histogram of crossover differences, the raw and
// calibrated anomaly maps, the processing chain and every warning. Text goes through
// QCoreApplication::translate with the context "Report".

#include <QString>

#include "report/campaign_report.hpp"
#include "report/report.hpp"

namespace auvmag::widgets {

/// Writes the report to `path` atomically (a temporary file renamed on success). Needs a
/// QGuiApplication (fonts); the offscreen platform will do. Throws auvmag::Error when the file
/// cannot be written.
void renderReportPdf(const report::ReportData& data, const QString& path);

/// The campaign's QA report (docs/spec.md §12): the campaign and its dives, every dive's
/// Table 1, the campaign's Table 2 (all, intra- and inter-dive crossings), the mosaic with the
/// dives' tracks, the levelling corrections by dive and every warning. As renderReportPdf.
void renderCampaignReportPdf(const report::CampaignReportData& data, const QString& path);

}  // namespace auvmag::widgets
