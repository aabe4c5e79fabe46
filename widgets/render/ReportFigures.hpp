#pragma once
// Drawing primitives of the QA report's figures, on any QPainter (the PDF writer in practice):
// axes with ticks and unit labels, line series broken at gaps, error bars, a colour ramp for
// grids, histograms. Sizes are in the painter's device pixels; `px_per_mm` converts.

#include <QColor>
#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QString>
#include <vector>

#include "gridding/grid.hpp"

namespace auvmag::widgets::figures {

/// A plot frame on the page and the data range it shows.
struct Axes {
  QRectF frame;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;

  QPointF map(double x, double y) const;
};

/// Finite min and max of the values (with `pad` of the span added either side); a span of
/// zero becomes ±1 about the value, no finite value gives [0, 1].
void dataRange(const std::vector<double>& values, double pad, double& lo, double& hi);

/// Frame, 1-2-5 ticks with labels on the left and bottom axes, light grid lines, the axis
/// titles (with their units) centred below and rotated on the left.
void drawAxes(QPainter& painter, const Axes& axes, const QString& x_title, const QString& y_title,
              double px_per_mm, int max_x_ticks = 6, int max_y_ticks = 5);

/// Polyline of (x, y) clipped to the frame, broken at NaN and, when `wrap_jump` > 0, where
/// consecutive y differ by more than it (headings across 0°/360°).
void drawSeries(QPainter& painter, const Axes& axes, const std::vector<double>& x,
                const std::vector<double>& y, const QPen& pen, double wrap_jump = 0);

/// The colour of value v on the report's ramp over [lo, hi] (saturated outside).
QColor rampColour(double v, double lo, double hi);
/// The grid as an image, one pixel per cell (row 0 north), no-data cells transparent.
QImage gridImage(const gridding::Grid& grid, double lo_nT, double hi_nT);

/// A 1, 2 or 5 × 10^k length not longer than `max_m` (for scale bars).
double niceLength(double max_m);

/// Counts of `values` in `bins` equal bins over [lo, hi] (values outside are left out).
std::vector<int> histogram(const std::vector<double>& values, double lo, double hi, int bins);

}  // namespace auvmag::widgets::figures
