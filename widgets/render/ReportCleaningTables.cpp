// The cleaning (docs/spec.md §4.3) after the processing chain: the spikes found per channel,
// the analyst's decisions, the lag with its uncertainty, and every mask with its reason, so
// that the client sees what was left out of the map and why.

#include <cmath>

#include "cleaning/summary.hpp"
#include "render/ReportChapters.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class CleaningTables {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  explicit CleaningTables(ReportPage& page, const report::ReportData& data)
      : page_(page),
        settings_(data.project.processing.options.cleaning),
        report_(data.processing.cleaning) {}

  void draw() {
    page_.heading(tr("Cleaning"));
    if (settings_.empty()) {
      page_.paragraph(tr("No cleaning: every sample was processed as recorded."));
      return;
    }
    spikesAndLag();
    masks();
  }

 private:
  QString action(cleaning::FlagAction a) const {
    return a == cleaning::FlagAction::Exclude ? tr("left out") : tr("interpolated");
  }

  void spikesAndLag() {
    std::vector<QStringList> rows;
    for (std::size_t k = 0; k < settings_.despike.size(); ++k) {
      const cleaning::DespikeSettings& d = settings_.despike[k];
      const std::size_t found = k < report_.spikes_found.size() ? report_.spikes_found[k] : 0;
      rows.push_back({tr("Spikes in %1").arg(qs(d.channel)),
                      tr("threshold %1 nT, up to %2 samples wide, %3")
                          .arg(num(d.threshold_nT, 2))
                          .arg(d.width_samples)
                          .arg(action(d.action)),
                      QString::number(found)});
    }
    if (report_.spikes_kept || report_.spikes_added) {
      rows.push_back({tr("Spikes by hand"),
                      tr("%1 found but kept, %2 marked by the analyst (%3)")
                          .arg(report_.spikes_kept)
                          .arg(report_.spikes_added)
                          .arg(action(settings_.added_spikes_action)),
                      QString::number(report_.spikes_added)});
    }
    if (settings_.lag.mode != cleaning::LagMode::None) rows.push_back(lagRow());
    if (!rows.empty())
      page_.table({tr("What"), tr("Settings and result"), tr("Samples")}, rows, {40, 115, 25}, 8.5);
  }

  QStringList lagRow() const {
    std::size_t edge = 0;
    for (const std::uint8_t f : report_.flag) edge += (f & cleaning::kFlagLagEdge) != 0;
    const cleaning::LagEstimate& e = report_.lag_estimate;
    QString text;
    if (settings_.lag.mode == cleaning::LagMode::Fixed) {
      text = tr("%1 s, set by hand").arg(num(report_.lag_s, 3));
    } else if (e.pairs == 0) {
      text = tr("not estimated: no line with neighbours flown the other way; none applied");
    } else {
      text = tr("estimated %1 ± %2 s (1σ) from %3 lines; %4 s applied")
                 .arg(num(e.lag_s, 3), num(e.sigma_s, 3))
                 .arg(e.pairs)
                 .arg(num(report_.lag_s, 3));
    }
    return {tr("Magnetometer lag"), text, tr("%1 at the ends").arg(edge)};
  }

  QString extent(const cleaning::Mask& m) const {
    if (m.kind == cleaning::MaskKind::Time) return tr("%1 to %2").arg(iso(m.start_s), iso(m.end_s));
    if (m.kind == cleaning::MaskKind::Polygon)
      return tr("polygon of %1 vertices").arg(m.polygon_deg.size());
    return qs(cleaning::maskExtent(m));
  }

  QString kind(cleaning::MaskKind k) const {
    switch (k) {
      case cleaning::MaskKind::Time:
        return tr("Time");
      case cleaning::MaskKind::Polygon:
        return tr("Area");
      case cleaning::MaskKind::Range:
        return tr("Range");
    }
    return QString();
  }

  void masks() {
    if (settings_.masks.empty()) return;
    std::vector<QStringList> rows;
    for (std::size_t k = 0; k < settings_.masks.size(); ++k) {
      const cleaning::Mask& m = settings_.masks[k];
      const std::size_t n = k < report_.masked_samples.size() ? report_.masked_samples[k] : 0;
      rows.push_back({kind(m.kind), qs(m.reason), extent(m), QString::number(n)});
    }
    page_.table({tr("Mask"), tr("Reason"), tr("Extent"), tr("Samples")}, rows, {20, 50, 85, 25},
                8.5);
  }

  ReportPage& page_;
  const cleaning::CleaningSettings& settings_;
  const cleaning::CleaningReport& report_;
};

}  // namespace

void drawCleaningTables(ReportPage& page, const report::ReportData& data) {
  CleaningTables(page, data).draw();
}

}  // namespace auvmag::widgets::report_pdf
