#pragma once
// A grid drawn as a map on a report page, with what every map of the reports carries: easting
// and northing axes, a scale bar, the north arrow and the colour bar in nT. The project
// report's maps (ReportMapChapter.cpp) and the campaign's mosaic draw through it.

#include <QCoreApplication>

#include "gridding/grid.hpp"
#include "render/ReportFigures.hpp"
#include "render/ReportPage.hpp"

namespace auvmag::widgets::report_pdf {

class MapFrame {
  Q_DECLARE_TR_FUNCTIONS(Report)

 public:
  /// Places `grid` (with cells) below the page's cursor, `width_mm` wide at most, leaving
  /// `below_mm` under it for what follows; colours saturate at lo_nT and hi_nT.
  MapFrame(ReportPage& page, const gridding::Grid& grid, double lo_nT, double hi_nT,
           double width_mm = 138, double below_mm = 40);

  const figures::Axes& axes() const { return axes_; }
  /// Page pixels per metre.
  double scale() const { return scale_; }

  /// The grid's cells and the axes.
  void drawGrid();
  /// Where the grid has data, in pale grey, and the axes: the ground under tracks.
  void drawCoverage();
  /// The scale bar, the north arrow and, with `colour_bar`, the colour bar.
  void drawFurniture(bool colour_bar = true);

 private:
  double mm(double v) const { return page_.mm(v); }
  void drawScaleBar(double bar_m);
  void drawNorthArrow();
  void drawColourBar();
  void drawAxes();

  ReportPage& page_;
  const gridding::Grid& grid_;
  double lo_, hi_;
  double scale_ = 1;
  figures::Axes axes_;
};

}  // namespace auvmag::widgets::report_pdf
