// The campaign's mosaic with every dive's track in its own colour, then how the levelling
// moved each dive's profiles, then every warning of the dives and of the merge.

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
    page_.paragraph(tr("Every dive's profiles gridded as one map, the tracks coloured by dive. "
                       "Colours saturate at its 2nd and 98th percentiles: %1 to %2 nT.")
                        .arg(num(d_.colour_lo_nT, 1), num(d_.colour_hi_nT, 1)),
                    8.5);
    const gridding::Grid& g = d_.mosaic.grid;
    if (g.cols <= 0 || g.rows <= 0) {
      page_.paragraph(tr("No grid."));
      return;
    }
    MapFrame frame(page_, g, lo, hi, 138, 55);
    frame.drawGrid();
    tracks(frame.axes());
    frame.drawFurniture();
    page_.setY(frame.axes().frame.bottom() + mm(15));
    legend();
    page_.paragraph(tr("%1 × %2 cells of %3 m (EPSG:%4), gridded field %5. Arrow: UTM grid north.")
                        .arg(g.cols)
                        .arg(g.rows)
                        .arg(num(g.cell_m, 2))
                        .arg(g.epsg())
                        .arg(qs(d_.mosaic.field)),
                    8);
  }

  void levellingAndWarnings() {
    page_.newPage(tr("Levelling"));
    levelling();
    warnings();
  }

 private:
  double mm(double v) const { return page_.mm(v); }

  void tracks(const figures::Axes& a) {
    QPainter& painter = page_.painter();
    painter.save();
    painter.setClipRect(a.frame);
    for (std::size_t k = 0; k < d_.tracks.size(); ++k) {
      QColor colour = okabeIto(static_cast<int>(k));
      // Thin and half see-through: the lines of a dense survey are a fraction of a mm apart.
      colour.setAlpha(170);
      figures::drawSeries(painter, a, d_.tracks[k].east_m, d_.tracks[k].north_m,
                          QPen(colour, mm(0.15)));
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
    std::vector<QStringList> rows;
    for (const report::DiveLevelling& d : l.dives) {
      rows.push_back({qs(d.dive), QString::number(d.profiles), QString::number(d.solved),
                      num(d.mean_offset_nT, 2), num(d.max_abs_offset_nT, 2),
                      num(d.max_abs_drift_nT_per_h, 3)});
    }
    page_.table({tr("Dive"), tr("Profiles"), tr("Solved"), tr("Mean offset (nT)"),
                 tr("Max |offset| (nT)"), tr("Max |drift| (nT/h)")},
                rows, {30, 22, 22, 34, 34, 34}, 8.5);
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
