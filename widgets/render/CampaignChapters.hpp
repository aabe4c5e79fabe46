#pragma once
// The chapters of the campaign's QA report, in the order renderCampaignReportPdf draws them:
// the summary with the dive list (CampaignSummaryChapter.cpp), every dive's Table 1 and the
// campaign's Table 2 (CampaignTablesChapter.cpp), then the mosaic, the levelling and the
// warnings (CampaignMapChapter.cpp). Each starts on a new page of `page`.

#include "render/ReportPage.hpp"
#include "report/campaign_report.hpp"

namespace auvmag::widgets::report_pdf {

/// The campaign, its dives (logs, samples, calibration source, verdict) and the software.
void drawCampaignSummary(ReportPage& page, const report::CampaignReportData& data);
/// Table 1 of each dive, then Table 2: every field's crossings, all, intra- and inter-dive.
void drawCampaignTables(ReportPage& page, const report::CampaignReportData& data);
/// The mosaic, then every dive's track in its colour over the mosaic's coverage, with the
/// legend of the dives.
void drawCampaignMosaic(ReportPage& page, const report::CampaignReportData& data);
/// The levelling corrections by dive, then every dive's warnings and the merge's.
void drawCampaignLevellingAndWarnings(ReportPage& page, const report::CampaignReportData& data);

}  // namespace auvmag::widgets::report_pdf
