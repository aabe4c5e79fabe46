#include "render/ReportMapFrame.hpp"

#include <QColor>
#include <QFontMetricsF>
#include <QImage>
#include <QPainterPath>
#include <QPen>
#include <algorithm>
#include <cmath>

#include "render/AxisTicks.hpp"

namespace auvmag::widgets::report_pdf {

MapFrame::MapFrame(ReportPage& page, const gridding::Grid& grid, double lo_nT, double hi_nT,
                   double width_mm, double below_mm)
    : page_(page), grid_(grid), lo_(lo_nT), hi_(hi_nT) {
  const double w_m = grid.cols * grid.cell_m, h_m = grid.rows * grid.cell_m;
  const double avail_w = mm(width_mm),
               avail_h = page_.content().bottom() - page_.y() - mm(below_mm);
  scale_ = std::min(avail_w / w_m, avail_h / h_m);
  axes_ = {QRectF(page_.content().left() + mm(22), page_.y() + mm(4), w_m * scale_, h_m * scale_),
           grid.west_m, grid.west_m + w_m, grid.north_m - h_m, grid.north_m};
}

void MapFrame::drawGrid() {
  QPainter& painter = page_.painter();
  painter.save();
  // Cells stay squares: no smoothing across the grid's cells.
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(axes_.frame, figures::gridImage(grid_, lo_, hi_));
  painter.restore();
  drawAxes();
}

void MapFrame::drawCoverage() {
  QImage image(grid_.cols, grid_.rows, QImage::Format_ARGB32);
  image.fill(Qt::transparent);
  for (int r = 0; r < grid_.rows; ++r) {
    for (int c = 0; c < grid_.cols; ++c) {
      if (std::isfinite(grid_.at(c, r))) image.setPixel(c, r, qRgb(228, 228, 228));
    }
  }
  QPainter& painter = page_.painter();
  painter.save();
  painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
  painter.drawImage(axes_.frame, image);
  painter.restore();
  drawAxes();
}

void MapFrame::drawAxes() {
  QPainter& painter = page_.painter();
  painter.setFont(page_.font(7));
  figures::drawAxes(painter, axes_,
                    tr("Easting (m), UTM zone %1%2")
                        .arg(grid_.utm_zone)
                        .arg(QLatin1Char(grid_.northern ? 'N' : 'S')),
                    tr("Northing (m)"), page_.pxPerMm(), 5, 6);
}

void MapFrame::drawFurniture(bool colour_bar) {
  drawScaleBar(figures::niceLength(grid_.cols * grid_.cell_m / 4));
  drawNorthArrow();
  if (colour_bar) drawColourBar();
}

// Bottom left, on a white box.
void MapFrame::drawScaleBar(double bar_m) {
  const figures::Axes& a = axes_;
  const double scale = scale_;
  QPainter& painter = page_.painter();
  const QRectF box(a.frame.left() + mm(3), a.frame.bottom() - mm(11), bar_m * scale + mm(6), mm(8));
  painter.fillRect(box, QColor(255, 255, 255, 220));
  const double y = box.bottom() - mm(2.5);
  painter.setPen(QPen(Qt::black, mm(0.5)));
  painter.drawLine(QPointF(box.left() + mm(3), y), QPointF(box.left() + mm(3) + bar_m * scale, y));
  painter.drawLine(QPointF(box.left() + mm(3), y - mm(1)),
                   QPointF(box.left() + mm(3), y + mm(0.5)));
  painter.drawLine(QPointF(box.left() + mm(3) + bar_m * scale, y - mm(1)),
                   QPointF(box.left() + mm(3) + bar_m * scale, y + mm(0.5)));
  page_.caption(QPointF(box.left() + mm(3), y - mm(1.8)),
                tr("%1 m").arg(num(bar_m, bar_m < 1 ? 1 : 0)), 7);
}

// Top right, on a white box.
void MapFrame::drawNorthArrow() {
  const figures::Axes& a = axes_;
  QPainter& painter = page_.painter();
  const QRectF box(a.frame.right() - mm(12), a.frame.top() + mm(2), mm(10), mm(14));
  painter.fillRect(box, QColor(255, 255, 255, 220));
  const double cx = box.center().x();
  QPainterPath arrow;
  arrow.moveTo(cx, box.top() + mm(5));
  arrow.lineTo(cx - mm(2), box.bottom() - mm(1.5));
  arrow.lineTo(cx, box.bottom() - mm(3));
  arrow.lineTo(cx + mm(2), box.bottom() - mm(1.5));
  arrow.closeSubpath();
  painter.setPen(QPen(Qt::black, mm(0.2)));
  painter.setBrush(Qt::black);
  painter.drawPath(arrow);
  painter.setFont(page_.font(8, true));
  const QFontMetricsF m(painter.font());
  painter.drawText(QPointF(cx - m.horizontalAdvance(QStringLiteral("N")) / 2, box.top() + mm(4.2)),
                   tr("N"));
}

// Right of the map, at least 50 mm high, ticked in nT.
void MapFrame::drawColourBar() {
  const figures::Axes& a = axes_;
  QPainter& painter = page_.painter();
  const figures::Axes bar{
      QRectF(a.frame.right() + mm(8), a.frame.top(), mm(5), std::max(a.frame.height(), mm(50))), 0,
      1, lo_, hi_};
  for (int i = 0; i < 200; ++i) {
    const double v0 = lo_ + (hi_ - lo_) * i / 200.0, v1 = lo_ + (hi_ - lo_) * (i + 1) / 200.0;
    painter.fillRect(QRectF(bar.map(0, v1), bar.map(1, v0)),
                     figures::rampColour((v0 + v1) / 2, lo_, hi_));
  }
  painter.setPen(QPen(Qt::black, mm(0.25)));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(bar.frame);
  painter.setFont(page_.font(7));
  const QFontMetricsF m(painter.font());
  for (const Tick& t : valueTicks(lo_, hi_, 7)) {
    const double y = bar.map(0, t.value).y();
    painter.drawLine(QPointF(bar.frame.right(), y), QPointF(bar.frame.right() + mm(1.2), y));
    painter.drawText(QPointF(bar.frame.right() + mm(1.8), y + m.ascent() / 2.5), t.label);
  }
  page_.caption(QPointF(bar.frame.left() - mm(1), bar.frame.top() - mm(2)), tr("nT"), 8, true);
}

}  // namespace auvmag::widgets::report_pdf
