// The raw and calibrated anomaly maps on one colour scale, so the client sees what the
// calibration removed, with the known targets, a scale bar, north and the colour bar in nT;
// then the product grid on its own scale when it is another field (anomaly_lev); and, for the
// target chapter, the delivered grid with every target numbered and the known ones marked.

#include <QColor>
#include <QPainterPath>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "render/ReportChapters.hpp"
#include "render/ReportFigures.hpp"
#include "render/ReportMapFrame.hpp"
#include "targets/target.hpp"

namespace auvmag::widgets::report_pdf {
namespace {

using figures::Axes;

class MapChapter {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  MapChapter(ReportPage& page, const report::ReportData& data) : page_(page), d_(data) {}

  void draw() {
    setRange(d_.colour_lo_nT, d_.colour_hi_nT);
    const QString both =
        tr("Colours saturate at the 2nd and 98th percentiles of both maps: %1 to %2 nT.")
            .arg(num(d_.colour_lo_nT, 1), num(d_.colour_hi_nT, 1));
    drawMap(d_.raw_map, tr("Raw anomaly map"),
            tr("Uncalibrated total field minus IGRF-14 (tmi_raw − igrf_f), levelled by the "
               "median of each profile.") +
                QLatin1Char(' ') + both);
    drawMap(d_.calibrated_map, tr("Calibrated anomaly map"),
            tr("Calibrated, low-passed total field minus IGRF-14, levelled by the median of "
               "each profile (the processed anomaly).") +
                QLatin1Char(' ') + both);
    const report::AnomalyMap& product = d_.product_map;
    if (product.grid.cols <= 0) return;
    setRange(d_.product_lo_nT, d_.product_hi_nT);
    const QString what =
        product.field == "anomaly_lev"
            ? tr("Calibrated, low-passed total field minus IGRF-14, levelled profile against "
                 "profile from their crossings (tie-line levelling): the delivered GeoTIFF.")
            : tr("The field %1 as gridded for the delivered GeoTIFF.").arg(qs(product.field));
    drawMap(product, tr("Delivered grid: %1").arg(qs(product.field)),
            what + QLatin1Char(' ') +
                tr("Colours saturate at its 2nd and 98th percentiles: %1 to %2 nT.")
                    .arg(num(d_.product_lo_nT, 1), num(d_.product_hi_nT, 1)));
  }

  // The delivered grid on its own colour range (the product's, else both maps').
  void drawTargetMap() {
    const bool product = d_.product_map.grid.cols > 0;
    const report::AnomalyMap& map = product ? d_.product_map : d_.calibrated_map;
    setRange(product ? d_.product_lo_nT : d_.colour_lo_nT,
             product ? d_.product_hi_nT : d_.colour_hi_nT);
    detected_ = true;
    drawMap(map, tr("Map of the targets"),
            tr("The delivered grid (%1) with every target by its number (circles: dipoles; "
               "lines: linear features) and the known targets (crosses, named). Colours "
               "saturate at %2 and %3 nT.")
                .arg(qs(map.field), num(lo_, 1), num(hi_, 1)));
    detected_ = false;
  }

 private:
  double mm(double v) const { return page_.mm(v); }

  // A map without data still gets a colour bar.
  void setRange(double lo_nT, double hi_nT) {
    const bool has_range = std::isfinite(lo_nT) && hi_nT > lo_nT;
    lo_ = has_range ? lo_nT : -1;
    hi_ = has_range ? hi_nT : 1;
  }

  void drawMap(const report::AnomalyMap& map, const QString& title, const QString& what) {
    page_.newPage(title);
    page_.heading(title);
    page_.paragraph(what, 8.5);
    const auto& g = map.grid;
    if (g.cols <= 0 || g.rows <= 0) {
      page_.paragraph(tr("No grid."));
      return;
    }
    MapFrame frame(page_, g, lo_, hi_);
    const Axes& a = frame.axes();
    frame.drawGrid();
    drawTargets(a);
    // The ids over the known targets' names: they are what this map is for.
    if (detected_) drawDetected(a);
    frame.drawFurniture();
    page_.setY(a.frame.bottom() + mm(15));
    const QString targets = detected_ ? tr("%1 targets detected, %2 known")
                                            .arg(d_.target_chapter->targets.size())
                                            .arg(d_.targets.size())
                                      : tr("%1 targets").arg(d_.targets.size());
    page_.paragraph(tr("%1 × %2 cells of %3 m (EPSG:%4), gridded field %5; %6. Arrow: UTM grid "
                       "north.")
                        .arg(g.cols)
                        .arg(g.rows)
                        .arg(num(g.cell_m, 2))
                        .arg(g.epsg())
                        .arg(qs(map.field), targets),
                    8);
  }

  void drawDetected(const Axes& a) {
    QPainter& painter = page_.painter();
    painter.save();
    painter.setClipRect(a.frame);
    for (const targets::Target& t : d_.target_chapter->targets) {
      const QPointF p = a.map(t.easting_m, t.northing_m);
      // Below right: the known targets' names go above right.
      QPointF label = p + QPointF(mm(2.0), mm(3.4));
      if (t.status == targets::TargetStatus::Linear && t.trace_m.size() > 1) {
        QPainterPath trace;
        trace.moveTo(a.map(t.trace_m[0][0], t.trace_m[0][1]));
        for (const auto& v : t.trace_m) trace.lineTo(a.map(v[0], v[1]));
        painter.setPen(QPen(QColor(90, 0, 110), mm(0.7)));
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(trace);
        label = a.map(t.trace_m[0][0], t.trace_m[0][1]) + QPointF(mm(1.2), -mm(1.2));
      } else {
        painter.setPen(QPen(Qt::black, mm(0.4)));
        painter.setBrush(QColor(255, 255, 255, 160));
        painter.drawEllipse(p, mm(1.5), mm(1.5));
      }
      page_.haloText(label, QString::number(t.id), 7);
    }
    painter.restore();
  }

  void drawTargets(const Axes& a) {
    QPainter& painter = page_.painter();
    painter.save();
    painter.setClipRect(a.frame);
    for (const auto& t : d_.targets) {
      const QPointF p = a.map(t.east_m, t.north_m);
      painter.setPen(QPen(Qt::black, mm(0.35)));
      painter.setBrush(Qt::NoBrush);
      painter.drawEllipse(p, mm(1.6), mm(1.6));
      painter.drawLine(p - QPointF(mm(2.4), 0), p + QPointF(mm(2.4), 0));
      painter.drawLine(p - QPointF(0, mm(2.4)), p + QPointF(0, mm(2.4)));
      page_.haloText(p + QPointF(mm(2.6), -mm(1.6)), qs(t.target.name), 7.5);
    }
    painter.restore();
  }

  ReportPage& page_;
  const report::ReportData& d_;
  double lo_ = -1, hi_ = 1;  ///< the colour scale of the map being drawn (nT)
  bool detected_ = false;    ///< the detected targets drawn too (the target chapter's map)
};

}  // namespace

void drawMapChapters(ReportPage& page, const report::ReportData& data) {
  MapChapter(page, data).draw();
}

void drawTargetMap(ReportPage& page, const report::ReportData& data) {
  MapChapter(page, data).drawTargetMap();
}

}  // namespace auvmag::widgets::report_pdf
