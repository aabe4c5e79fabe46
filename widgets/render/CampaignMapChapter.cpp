// The campaign's mosaic, every dive's track in its own colour over its coverage, then how the
// levelling moved each dive's profiles, then every warning of the dives and of the merge.

#include <QFontMetricsF>
#include <QPen>
#include <cmath>

#include "levelling/levelling.hpp"
#include "render/CampaignChapters.hpp"
#include "render/ReportChapters.hpp"
#include "render/ReportFigures.hpp"
#include "render/ReportMapFrame.hpp"
#include "render/SeriesPalette.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

class CampaignMap {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  CampaignMap(ReportPage& page, const report::CampaignReportData& data) : page_(page), d_(data) {}

  void mosaic() {
    const QString title = tr("Mosaic: %1").arg(qs(d_.mosaic.field));
    page_.newPage(title);
    page_.heading(title);
    const bool range = std::isfinite(d_.colour_lo_nT) && d_.colour_hi_nT > d_.colour_lo_nT;
    const double lo = range ? d_.colour_lo_nT : -1, hi = range ? d_.colour_hi_nT : 1;
    page_.paragraph(tr("Every dive's profiles gridded as one map. Colours saturate at its 2nd "
                       "and 98th percentiles: %1 to %2 nT.")
                        .arg(num(d_.colour_lo_nT, 1), num(d_.colour_hi_nT, 1)),
                    8.5);
    const gridding::Grid& g = d_.mosaic.grid;
    if (g.cols <= 0 || g.rows <= 0) {
      page_.paragraph(tr("No grid."));
      return;
    }
    MapFrame frame(page_, g, lo, hi);
    frame.drawGrid();
    frame.drawFurniture();
    page_.setY(frame.axes().frame.bottom() + mm(15));
    caption();
    trackMap();
  }

  void levellingAndWarnings() {
    page_.newPage(tr("Levelling"));
    levelling();
    warnings();
  }

 private:
  double mm(double v) const { return page_.mm(v); }

  void caption() {
    const gridding::Grid& g = d_.mosaic.grid;
    page_.paragraph(tr("%1 × %2 cells of %3 m (EPSG:%4), gridded field %5. Arrow: UTM grid north.")
                        .arg(g.cols)
                        .arg(g.rows)
                        .arg(num(g.cell_m, 2))
                        .arg(g.epsg())
                        .arg(qs(d_.mosaic.field)),
                    8);
  }

  // On a page of their own over the mosaic's coverage: drawn over the colours, the tracks of
  // a dense survey would hide the anomalies.
  void trackMap() {
    const QString title = tr("Dive tracks");
    page_.newPage(title);
    page_.heading(title);
    page_.paragraph(
        tr("Every dive's profiles in its colour over the mosaic's cells (grey), in dive order: "
           "a later dive's lines cover an earlier one's where they were flown again."),
        8.5);
    MapFrame frame(page_, d_.mosaic.grid, 0, 1, 150, 55);
    frame.drawCoverage();
    tracks(frame.axes());
    frame.drawFurniture(false);
    page_.setY(frame.axes().frame.bottom() + mm(15));
    legend();
  }

  void tracks(const figures::Axes& a) {
    QPainter& painter = page_.painter();
    painter.save();
    painter.setClipRect(a.frame);
    for (std::size_t k = 0; k < d_.tracks.size(); ++k) {
      figures::drawSeries(painter, a, d_.tracks[k].east_m, d_.tracks[k].north_m,
                          QPen(okabeIto(static_cast<int>(k)), mm(0.25)));
    }
    painter.restore();
  }

  // A swatch and the name of each dive, left to right, wrapped at the content's width.
  void legend() {
    QPainter& painter = page_.painter();
    painter.setFont(page_.font(8));
    const QFontMetricsF m(painter.font());
    const double left = page_.content().left() + mm(22);
    double x = left, y = page_.y() + m.ascent();
    for (std::size_t k = 0; k < d_.dives.size(); ++k) {
      const QString name = qs(d_.dives[k].name);
      const double width = mm(8) + m.horizontalAdvance(name) + mm(6);
      if (x + width > page_.content().right() && x > left) {
        x = left;
        y += m.height() * 1.4;
      }
      painter.setPen(QPen(okabeIto(static_cast<int>(k)), mm(1.2)));
      painter.drawLine(QPointF(x, y - m.ascent() / 3), QPointF(x + mm(6), y - m.ascent() / 3));
      painter.setPen(Qt::black);
      painter.drawText(QPointF(x + mm(8), y), name);
      x += width;
    }
    page_.setY(y + m.height());
  }

  void levelling() {
    page_.heading(tr("Levelling corrections"));
    if (!d_.levelling) {
      page_.paragraph(tr("Levelling is off: the mosaic is of %1 as each dive processed it.")
                          .arg(qs(d_.mosaic.field)));
      return;
    }
    const report::CampaignLevelling& l = *d_.levelling;
    const QString held = l.hold_profile.empty()
                             ? tr("the offsets sum to zero")
                             : tr("profile %1 held at zero").arg(qs(l.hold_profile));
    page_.paragraph(
        tr("Tie-line levelling of every profile of every dive together (model: %1; %2). "
           "Residual crossover STD %3 nT before, %4 nT after, over %5 crossings.")
            .arg(qs(levelling::modelName(l.model)), held, num(l.before.std_nT, 2),
                 num(l.after.std_nT, 2))
            .arg(l.after.count),
        8.5);
    // A constant model has no drift to show.
    const bool drift = l.model == levelling::LevelModel::Drift;
    std::vector<QStringList> rows;
    for (const report::DiveLevelling& d : l.dives) {
      rows.push_back({qs(d.dive), QString::number(d.profiles), QString::number(d.solved),
                      num(d.mean_offset_nT, 2), num(d.max_abs_offset_nT, 2)});
      if (drift) rows.back() << num(d.max_abs_drift_nT_per_h, 3);
    }
    QStringList header{tr("Dive"), tr("Profiles"), tr("Solved"), tr("Mean offset (nT)"),
                       tr("Max |offset| (nT)")};
    std::vector<double> widths_mm{30, 22, 22, 34, 34};
    if (drift) {
      header << tr("Max |drift| (nT/h)");
      widths_mm.push_back(34);
    }
    page_.table(header, rows, widths_mm, 8.5);
  }

  void warnings() {
    page_.setSection(tr("Warnings"));
    page_.heading(tr("Every warning raised"));
    std::vector<QStringList> rows;
    for (const report::DiveReport& dive : d_.dives) {
      for (const report::Warning& w : dive.warnings)
        rows.push_back({qs(dive.name), warningStage(w), qs(w.text)});
    }
    for (const std::string& w : d_.warnings) rows.push_back({tr("Campaign"), tr("Merge"), qs(w)});
    if (rows.empty()) {
      page_.paragraph(tr("No warning was raised."));
      return;
    }
    page_.table({tr("Dive"), tr("Stage"), tr("Warning")}, rows, {22, 26, 132}, 8);
  }

  ReportPage& page_;
  const report::CampaignReportData& d_;
};

}  // namespace

void drawCampaignMosaic(ReportPage& page, const report::CampaignReportData& data) {
  CampaignMap(page, data).mosaic();
}

void drawCampaignLevellingAndWarnings(ReportPage& page, const report::CampaignReportData& data) {
  CampaignMap(page, data).levellingAndWarnings();
}

}  // namespace auvmag::widgets::report_pdf
