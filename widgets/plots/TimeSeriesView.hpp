#pragma once
// Stacked time-series plots of a dive sharing one UTC time axis (raw/calibrated TMI and IGRF,
// residual, heading, attitude, depth/altitude). Each pixel column draws the min/max of the
// samples it covers (MinMaxDecimator), so zoom and pan stay fluid at ~10^6 samples.
// Left drag pans time, the wheel zooms time about the cursor, Ctrl+wheel zooms a panel's values,
// a double-click in a panel returns it to autoscale ('R' or a double-click on the time axis
// resets the whole view). Dragging on the time axis ruler, or Shift+dragging in a panel, selects
// a time range (e.g. a calibration interval).

#include <QColor>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

class QPainter;

namespace auvmag::widgets {

struct Tick;

class TimeSeriesView : public QWidget {
  Q_OBJECT

 public:
  explicit TimeSeriesView(QWidget* parent = nullptr);
  ~TimeSeriesView() override;

  struct Interval {
    double start_s = 0, end_s = 0;
    QColor colour;
    QString label;
    bool selected = false;
  };

  /// Removes all panels and series (the time range is kept until the next series arrives).
  void clear();
  /// Returns the panel index; panels stack top to bottom with equal heights.
  int addPanel(const QString& title, const QString& unit);
  int panelCount() const;
  /// A line in `panel`; time_s strictly increasing Unix seconds (shared by series, no copy),
  /// values same length, NaN = no value. Returns the series id. Builds the decimator. The first
  /// series shows the whole data range. Throws std::invalid_argument for a bad panel, lengths
  /// that differ or times that do not strictly increase.
  int addSeries(int panel, const QString& name, std::shared_ptr<const std::vector<double>> time_s,
                std::shared_ptr<const std::vector<double>> values, const QColor& colour);
  /// Replaces a series' values (e.g. a live filter preview over the visible range; NaN elsewhere).
  /// Throws std::invalid_argument if the length differs from the series' times.
  void setSeriesValues(int series, std::shared_ptr<const std::vector<double>> values);
  void setSeriesVisible(int series, bool visible);
  /// The values a series shows (null for an unknown id), and whether it is drawn.
  std::shared_ptr<const std::vector<double>> seriesValues(int series) const;
  bool isSeriesVisible(int series) const;
  int seriesCount() const;

  /// Clamps to a minimum span of 0.5 s (about the middle); ignores non-finite times.
  void setTimeRange(double start_s, double end_s);
  std::pair<double, double> timeRange() const;
  /// Over all series; NaN, NaN when there is none.
  std::pair<double, double> dataTimeRange() const;
  /// Whole data range, every panel's y autoscaled.
  void resetView();
  /// Keeps the span.
  void centreOn(double time_s);

  /// Shaded bands across all panels (FoMs); a selected one is shaded darker and outlined.
  void setIntervals(std::vector<Interval> intervals);
  const std::vector<Interval>& intervals() const;
  /// Where each interval's label goes in the top panel, same order as intervals(): labels of
  /// close intervals stack in up to three rows; one with no room left is not drawn (null rect).
  std::vector<QRectF> intervalLabelRects() const;
  /// Vertical line across all panels (NaN hides it); linked from the map.
  void setCursorTime(double time_s);
  double cursorTime() const;

  /// Geometry, for tests and for linking: widget x (device-independent px) of a time and back,
  /// the plot rectangle of a panel, and the time-axis ruler rectangle at the bottom.
  double xForTime(double time_s) const;
  double timeAtX(double x) const;
  QRectF panelRect(int panel) const;
  QRectF timeAxisRect() const;
  /// Widget y of a value in a panel (with the current valueRange).
  double yForValue(int panel, double value) const;
  /// Y range shown in a panel (autoscaled to the visible data, 5 % margin, unless fixed).
  std::pair<double, double> valueRange(int panel) const;
  /// Fixes a panel's y range (as Ctrl+wheel does); NaN, NaN returns it to autoscale.
  void setValueRange(int panel, double lo, double hi);

  /// Readable default line colours on a light background (cycled by index).
  static QColor defaultColour(int index);

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void timeRangeChanged(double start_s, double end_s);
  /// The user dragged a time range on the time-axis ruler, or Shift+dragged in a panel.
  void rangeSelected(double start_s, double end_s);
  void intervalClicked(int index);  ///< a click (no drag) inside a shaded interval
  void cursorMoved(double time_s);  ///< hover over the plots or the time axis

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

 private:
  struct Panel;
  struct Series;
  struct FrameCache;

  double plotLeft() const;
  double plotWidth() const;
  int panelAt(const QPointF& position) const;
  std::pair<double, double> autoRange(int panel) const;
  /// Zooms the time span by `factor` keeping `anchor_s` at the same x.
  void zoomTimeAbout(double anchor_s, double factor);
  void drawPanel(QPainter& painter, int panel, FrameCache& cache) const;
  void drawPanelGrid(QPainter& painter, const QRectF& rect, std::pair<double, double> y_range,
                     const std::vector<Tick>& value_ticks, const std::vector<Tick>& time_ticks,
                     const QColor& grid) const;
  void drawPanelIntervals(QPainter& painter, int panel, const QRectF& rect) const;
  void drawPanelLegend(QPainter& painter, int panel, const QRectF& rect, const QColor& grid) const;
  /// The frame, the value ticks and labels and the rotated title, outside the clip.
  void drawPanelFrame(QPainter& painter, int panel, const QRectF& rect,
                      std::pair<double, double> y_range,
                      const std::vector<Tick>& value_ticks) const;
  void drawSeries(QPainter& painter, const Series& series, const QRectF& rect,
                  std::pair<double, double> y_range, FrameCache& cache) const;
  /// Fewer samples than pixel columns: samples [begin, end) and one beyond each edge.
  void drawSeriesSamples(QPainter& painter, const Series& series, const QRectF& rect,
                         std::pair<double, double> y_range, std::size_t begin,
                         std::size_t end) const;
  /// More samples than pixel columns: the min/max of each column.
  void drawSeriesColumns(QPainter& painter, const Series& series, const QRectF& rect,
                         std::pair<double, double> y_range, FrameCache& cache) const;
  void drawIntervals(QPainter& painter) const;
  void drawTimeAxis(QPainter& painter) const;

  std::vector<Panel> panels_;
  std::vector<Series> series_;
  std::vector<Interval> intervals_;
  double t0_s_ = 0;
  double t1_s_ = 1;
  bool range_set_ = false;
  double cursor_s_;

  enum class Drag { None, Pan, Select };
  Drag drag_ = Drag::None;
  QPointF press_position_;
  std::pair<double, double> press_range_{0, 0};
  double drag_x_ = 0;
  bool moved_ = false;
};

}  // namespace auvmag::widgets
