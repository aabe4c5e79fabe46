#pragma once
// Stacked time-series plots of a dive sharing one UTC time axis (raw/calibrated TMI and IGRF,
// residual, heading, attitude, depth/altitude). Each pixel column draws the min/max of the
// samples it covers (MinMaxDecimator), so zoom and pan stay fluid at ~10^6 samples.
// Left drag pans time, the wheel zooms time about the cursor, Ctrl+wheel zooms a panel's values,
// a double-click in a panel returns it to autoscale ('R' or a double-click on the time axis
// resets the whole view). Dragging on the time axis ruler, or Shift+dragging in a panel, selects
// a time range (e.g. a calibration interval).
// Each panel has a header line above its traces: the title with its unit, then each series'
// colour and name and, while the pointer (or a linked cursor) is on a time, its value there.
// The "Channels" button and the context menu show or hide panels and add a panel for any
// channel offered with setChannelChoices.

#include <QColor>
#include <QRectF>
#include <QString>
#include <QWidget>
#include <cstddef>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

class QMenu;
class QPainter;
class QScrollBar;
class QToolButton;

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
    /// Hatched over its shade: a cleaning mask (its reason as the label), told apart from a FoM.
    bool hatched = false;
  };

  /// A sample marked on a panel's traces (a spike): a filled ring while it is flagged, an
  /// open one while the analyst keeps it.
  struct Marker {
    double time_s = 0;
    double value = 0;
    bool filled = true;
  };

  /// Text drawn outside the traces (headers, tick labels, messages), for layout checks.
  struct TextItem {
    enum class Kind { Title, Legend, ValueTick, TimeTick, Message };
    Kind kind;
    int panel;  ///< -1 for the time axis
    QRectF rect;
    QString text;
  };

  /// A channel the analyst may add as a panel (e.g. a log column).
  struct ChannelChoice {
    QString key;  ///< also the panel's title
    QString unit;
  };
  /// Values of a channel, one per sample of the channels' time vector; null when unavailable.
  using ChannelValues = std::function<std::shared_ptr<const std::vector<double>>(const QString&)>;

  /// Removes all panels, series and channel choices (the time range is kept until the next
  /// series arrives).
  void clear();
  /// Returns the panel index (stable: hidden panels keep theirs); visible panels stack top to
  /// bottom with equal heights.
  int addPanel(const QString& title, const QString& unit);
  int panelCount() const;
  /// A hidden panel takes no room; its series stay (and keep autoscaling when shown again).
  void setPanelVisible(int panel, bool visible);
  bool isPanelVisible(int panel) const;
  /// Whether the visible panels need more height than the view has: each keeps room for four
  /// tick labels, and a scroll bar at the right moves them (the time axis stays).
  bool panelsScroll() const;
  /// Larger values lower on screen (depth); the title gets a "↓".
  void setPanelInverted(int panel, bool inverted);
  bool isPanelInverted(int panel) const;
  /// Said in a panel with no value in the visible time range, instead of an empty axis.
  void setPanelEmptyText(int panel, const QString& text);
  /// Whether any visible series of the panel has a value in the visible time range.
  bool panelHasData(int panel) const;

  /// The channels the Channels menu offers; picking one adds a panel with `values(key)` over
  /// `time_s` (see showChannel).
  void setChannelChoices(std::vector<ChannelChoice> choices,
                         std::shared_ptr<const std::vector<double>> time_s, ChannelValues values);
  const std::vector<ChannelChoice>& channelChoices() const;
  /// Shows the channel's panel, adding it (one series, titled by the key) the first time.
  /// Returns the panel, or -1 for a channel not offered or without values.
  int showChannel(const QString& key);
  /// The panel added for a channel, -1 if none.
  int channelPanel(const QString& key) const;
  /// The menu behind the Channels button (rebuilt each time it opens).
  QMenu* channelMenu() const;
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
  /// Where each interval's label goes in the top visible panel, same order as intervals(): labels
  /// of close intervals stack in up to three rows; one with no room left is not drawn (null rect).
  std::vector<QRectF> intervalLabelRects() const;
  /// Markers on one panel's traces (−1: none), replacing the previous ones.
  void setMarkers(int panel, std::vector<Marker> markers);
  const std::vector<Marker>& markers() const;
  int markerPanel() const;
  /// Where a marker is drawn (widget px); null when outside its panel's plot.
  QPointF markerPosition(int index) const;
  /// While on, a left drag in a panel selects a time range (as Shift+drag does) instead of
  /// panning: the workstation's mask tool.
  void setDragSelects(bool on);
  bool dragSelects() const;
  /// Vertical line across all panels (NaN hides it); linked from the map.
  void setCursorTime(double time_s);
  double cursorTime() const;

  /// Geometry, for tests and for linking: widget x (device-independent px) of a time and back,
  /// the plot rectangle of a panel, and the time-axis ruler rectangle at the bottom.
  double xForTime(double time_s) const;
  double timeAtX(double x) const;
  QRectF panelRect(int panel) const;
  /// The top visible panel (where the interval labels go); −1 when every panel is hidden.
  int firstVisiblePanel() const;
  QRectF timeAxisRect() const;
  /// Widget y of a value in a panel (with the current valueRange).
  double yForValue(int panel, double value) const;
  /// Y range shown in a panel (autoscaled to the visible data, 5 % margin, unless fixed),
  /// widened to the next tick labels where a short panel would show fewer than four.
  std::pair<double, double> valueRange(int panel) const;
  /// Fixes a panel's y range (as Ctrl+wheel does); NaN, NaN returns it to autoscale.
  void setValueRange(int panel, double lo, double hi);

  /// The value a series has at a time: its nearest sample within the series' gap limit
  /// (NaN outside its data, in a gap or where it has none).
  double valueAt(int series, double time_s) const;
  /// The header strip above a panel's traces (title, legend, read-out); empty if hidden.
  QRectF legendRect(int panel) const;
  /// "name value unit" at the cursor time, or just the name without a cursor value.
  QString legendText(int series) const;
  std::vector<TextItem> textItems() const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void timeRangeChanged(double start_s, double end_s);
  /// The user dragged a time range on the time-axis ruler, or Shift+dragged in a panel.
  void rangeSelected(double start_s, double end_s);
  void intervalClicked(int index);  ///< a click (no drag) inside a shaded interval
  void markerClicked(int index);    ///< a click within a few pixels of a marker
  /// A Ctrl+click on the marker panel away from any marker: the analyst marks that sample.
  void markRequested(double time_s);
  void cursorMoved(double time_s);  ///< hover over the plots or the time axis

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  struct Panel;
  struct Series;
  struct FrameCache;
  struct PanelLayout;
  struct TimeAxisLayout;

  double plotLeft() const;
  double headerHeight() const;
  double minPlotHeight() const;
  /// Where the panels (headers and traces) are drawn: above the time axis.
  QRectF panelsArea() const;
  /// How many pixels the panels need beyond panelsArea() (0: they fit).
  int scrollExcess() const;
  void updatePanelScroll();
  int visiblePanelCount() const;
  PanelLayout layoutPanel(int panel) const;
  TimeAxisLayout layoutTimeAxis() const;
  void layoutHeader(int panel, const QRectF& header, PanelLayout& layout) const;
  /// A series' value at the cursor with `decimals`; empty without one.
  QString readoutValue(int series, int decimals) const;
  void fillChannelMenu(QMenu& menu, int panel_under_pointer);
  void placeChannelButton();
  double plotWidth() const;
  int panelAt(const QPointF& position) const;
  std::pair<double, double> autoRange(int panel) const;
  /// A panel's range, widened to the next labels when it would show fewer than four.
  std::pair<double, double> labelledRange(int panel, std::pair<double, double> range) const;
  /// Zooms the time span by `factor` keeping `anchor_s` at the same x.
  void zoomTimeAbout(double anchor_s, double factor);
  double valueAtY(int panel, double y) const;
  void drawPanel(QPainter& painter, const PanelLayout& layout, const TimeAxisLayout& axis,
                 FrameCache& cache) const;
  void drawPanelGrid(QPainter& painter, const PanelLayout& layout,
                     const TimeAxisLayout& axis) const;
  void drawPanelIntervals(QPainter& painter, int panel, const QRectF& rect) const;
  void drawMarkers(QPainter& painter, const PanelLayout& layout) const;
  /// The marker within a few pixels of `position`, −1 if none.
  int markerAt(const QPointF& position) const;
  /// A click without a drag: a marker, a mark request or an interval.
  void click(const QPointF& position, Qt::KeyboardModifiers modifiers);
  void drawPanelHeader(QPainter& painter, const PanelLayout& layout) const;
  /// The frame, the value ticks and their labels (or the empty-panel message), outside the clip.
  void drawPanelFrame(QPainter& painter, const PanelLayout& layout) const;
  void drawSeries(QPainter& painter, const Series& series, const PanelLayout& layout,
                  FrameCache& cache) const;
  /// Fewer samples than pixel columns: samples [begin, end) and one beyond each edge.
  void drawSeriesSamples(QPainter& painter, const Series& series, const PanelLayout& layout,
                         std::size_t begin, std::size_t end) const;
  /// More samples than pixel columns: the min/max of each column.
  void drawSeriesColumns(QPainter& painter, const Series& series, const PanelLayout& layout,
                         FrameCache& cache) const;
  void drawTimeAxis(QPainter& painter, const TimeAxisLayout& axis) const;

  std::vector<Panel> panels_;
  std::vector<Series> series_;
  std::vector<Interval> intervals_;
  std::vector<Marker> markers_;
  int marker_panel_ = -1;
  bool drag_selects_ = false;
  std::vector<ChannelChoice> channel_choices_;
  std::shared_ptr<const std::vector<double>> channel_time_s_;
  ChannelValues channel_values_;
  QToolButton* channel_button_ = nullptr;
  QScrollBar* panel_scroll_ = nullptr;
  QMenu* channel_menu_ = nullptr;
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
