#pragma once
// TimeSeriesView's private parts, shared by its model and geometry (TimeSeriesView.cpp), its
// layout of texts (TimeSeriesViewLayout.cpp), its painting (TimeSeriesViewPaint.cpp), its mouse
// and keyboard handling (TimeSeriesViewInput.cpp) and its channel menu
// (TimeSeriesViewChannels.cpp). Not for use outside those files.

#include <QColor>
#include <QString>
#include <algorithm>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "display/min_max_decimator.hpp"
#include "plots/TimeSeriesView.hpp"
#include "render/AxisTicks.hpp"

namespace auvmag::widgets {

namespace time_series_view {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
inline constexpr double kMinSpan_s = 0.5;
// Every axis shows at least this many ticks, at any zoom.
inline constexpr int kMinTicks = 4;

}  // namespace time_series_view

struct TimeSeriesView::Panel {
  QString title;
  QString unit;
  double fixed_lo = time_series_view::kNaN;  // NaN: autoscale
  double fixed_hi = time_series_view::kNaN;
  bool visible = true;
  bool inverted = false;
  QString empty_text;  // empty: a generic message
  QString channel;     // the channel choice it shows, if added from the Channels menu
};

// Where a panel's texts and traces go in one frame; painting and textItems() share it.
struct TimeSeriesView::PanelLayout {
  struct Label {
    QRectF rect;
    QString text;
  };
  struct Entry {  // one series in the header: a colour swatch, then its name (and value)
    QRectF swatch;
    Label label;
    QColor colour;
  };
  int panel = -1;
  QRectF plot, header;
  std::pair<double, double> y_range;
  bool has_data = false;
  bool inverted = false;
  std::vector<Tick> ticks;    // every tick gets a grid line and a mark
  std::vector<Label> labels;  // the tick labels that fit without overlapping
  Label title;
  std::vector<Entry> entries;
  Label message;  // instead of ticks when the panel has no data

  // y = yOrigin() + (value - y_range.first) * yScale()
  double yOrigin() const { return inverted ? plot.top() : plot.bottom(); }
  double yScale() const {
    const double pixels_per_unit = plot.height() / (y_range.second - y_range.first);
    return inverted ? pixels_per_unit : -pixels_per_unit;
  }
  double y(double value) const { return yOrigin() + (value - y_range.first) * yScale(); }
};

struct TimeSeriesView::TimeAxisLayout {
  QRectF rect;
  std::vector<Tick> ticks;
  std::vector<PanelLayout::Label> labels;
  PanelLayout::Label date;
};

struct TimeSeriesView::Series {
  int panel = 0;
  QString name;
  QColor colour;
  bool visible = true;
  std::shared_ptr<const std::vector<double>> time_s;
  std::shared_ptr<const std::vector<double>> values;
  std::unique_ptr<display::MinMaxDecimator> decimator;  // points into *values
  double gap_s = std::numeric_limits<double>::infinity();
  // The last frame's columns: a repaint without a view change (the cursor linked from the map,
  // intervals, hover) draws them again without decimating.
  mutable display::PixelColumns cached_columns;
  mutable std::vector<display::ColumnExtent> cached_extents;

  /// Samples with time in [t0_s, t1_s].
  std::pair<std::size_t, std::size_t> indexRange(double t0_s, double t1_s) const {
    const auto begin = std::lower_bound(time_s->begin(), time_s->end(), t0_s);
    const auto end = std::upper_bound(begin, time_s->end(), t1_s);
    return {static_cast<std::size_t>(begin - time_s->begin()),
            static_cast<std::size_t>(end - time_s->begin())};
  }
};

// Per paint: the pixel columns (device pixels, shared by all panels) and their sample
// boundaries per time vector, so series sharing one time vector search it once a frame.
struct TimeSeriesView::FrameCache {
  double device_pixel_ratio = 1;
  display::PixelColumns columns;
  std::vector<std::pair<const std::vector<double>*, std::vector<std::size_t>>> boundaries;

  const std::vector<std::size_t>& boundariesFor(const std::vector<double>& time_s) {
    for (const auto& [t, b] : boundaries)
      if (t == &time_s) return b;
    boundaries.emplace_back(&time_s, display::columnBoundaries(time_s, columns));
    return boundaries.back().second;
  }
};

}  // namespace auvmag::widgets
