#pragma once
// The chapters of the QA report, in the order renderReportPdf draws them, one source file each
// (ReportTitleChapter.cpp, ReportFomChapter.cpp, ...). Each starts on a new page of `page`
// except the warnings, which follow the processing chain.

#include <QString>
#include <QStringList>
#include <cstddef>
#include <vector>

#include "calibration/olsen9.hpp"
#include "render/ReportPage.hpp"
#include "report/report.hpp"

namespace auvmag::widgets::report_pdf {

/// The survey, its logs and software, then every setting of the project file.
void drawTitleChapter(ReportPage& page, const report::ReportData& data);
/// Manoeuvre `index`: track, attitude, and the residual before and after calibration.
void drawFomChapter(ReportPage& page, const report::ReportData& data, std::size_t index);
/// The final parameters with their uncertainties, and the calibration's warnings.
void drawParametersChapter(ReportPage& page, const report::ReportData& data);
/// Every parameter fitted on each manoeuvre (Fig. 11), and the cross-validation table.
void drawStabilityChapter(ReportPage& page, const report::ReportData& data);
/// Tables 1 (manoeuvres) and 2 (crossovers), and a histogram of each field's differences.
void drawTablesChapter(ReportPage& page, const report::ReportData& data);
/// The raw, then the calibrated anomaly map, with targets, scale, north and colour bar.
void drawMapChapters(ReportPage& page, const report::ReportData& data);
/// With target detection: the target list, the known targets matched, the map of the targets
/// and one panel per target (ReportTargetChapter.cpp, ReportTargetPanels.cpp).
void drawTargetChapter(ReportPage& page, const report::ReportData& data);
/// The delivered grid with the detected targets numbered and the known ones named, on a page
/// of its own (drawn by the map chapter's code).
void drawTargetMap(ReportPage& page, const report::ReportData& data);
/// The target panels: per target the grid about it with its samples, observed against
/// modelled anomaly along them, and the fit's figures.
void drawTargetPanels(ReportPage& page, const report::ReportData& data);
/// The processing chain step by step, the cleaning, then every warning raised.
void drawChainChapter(ReportPage& page, const report::ReportData& data);
/// The cleaning's spikes, lag and masks (on the chain's page, after its table).
void drawCleaningTables(ReportPage& page, const report::ReportData& data);

/// Table 1's rows, one per manoeuvre (no heading): times, samples, heading effect, STD and
/// peak-to-peak of F − F_ref, raw → calibrated.
void drawManoeuvreTable(ReportPage& page, const std::vector<report::FomSeries>& foms);
/// Table 2's statistics columns and one summary's cells in them.
QStringList crossoverHeader();
QStringList crossoverCells(const crossovers::CrossoverSummary& summary);
/// The stage a warning was raised in (Logs, Calibration, FoM 2, ...).
QString warningStage(const report::Warning& warning);

/// One of the nine Olsen parameters as the report prints it (u in degrees).
struct ReportParameter {
  QString name, unit;
  int decimals;
  double value, sigma;
};

/// S1..S3, u1..u3 and O1..O3 of `params`, with their 1σ from `sigma`.
std::vector<ReportParameter> reportParameters(const calibration::Olsen9& params,
                                              const calibration::Olsen9& sigma);

}  // namespace auvmag::widgets::report_pdf
