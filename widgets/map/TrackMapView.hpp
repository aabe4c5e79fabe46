#pragma once
// Plan view of a dive: the track in local east/north metres, coloured by one channel, with a
// scale bar and a north arrow; optionally a UTM grid under the track (hill-shaded on request),
// crossover markers, known targets and a vehicle marker over it. Each layer has a visibility,
// an opacity and a size; the coloured ones have their legend in a column at the right, beside
// the data. Left drag pans (or draws a lasso in lasso mode), the wheel zooms about the cursor,
// 'r' refits.

#include <QImage>
#include <QString>
#include <QStringList>
#include <array>
#include <cstddef>
#include <memory>
#include <utility>
#include <vector>

#include "crossovers/crossovers.hpp"
#include "geodesy/local_projection.hpp"
#include "gridding/grid.hpp"
#include "io/dive_log.hpp"
#include "io/targets.hpp"
#include "map/ColourScale.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace auvmag::widgets {

struct TrackMapScene;
class MapLegend;

enum class MapLayer { Track, Grid, Crossovers, Targets };
constexpr int kMapLayerCount = 4;

/// A detected target (the Targets dock) on the map: a disc numbered with its id, a linear
/// feature's trace as a line through its picks, in the colour of the analyst's verdict.
struct MapPick {
  int id = 0;
  double lat_deg = 0, lon_deg = 0;
  std::vector<std::pair<double, double>> trace_deg;  ///< (lat, lon); empty for a point target
  std::array<double, 3> colour{1, 1, 1};             ///< RGB, 0 … 1
};

/// One dive of a campaign on the map, in its own colour: its track thinned for drawing, made by
/// diveTrackOf on any thread.
struct DiveTrack {
  QString name;
  std::array<double, 3> colour{1, 1, 1};  ///< RGB, 0 … 1
  std::size_t samples = 0;                ///< the dive's samples (all of them, not the drawn)
  std::size_t positioned = 0;             ///< of which with a position
  /// Polylines of (lat, lon), broken where the position is missing.
  std::vector<std::vector<std::pair<double, double>>> runs_deg;
};

/// The dive's track as a DiveTrack: a point every 1/1000 of its extent and at every turn of
/// more than 20°, so a lawnmower's line ends stay square at a few thousand points a dive.
DiveTrack diveTrackOf(const io::DiveLog& log, const QString& name,
                      const std::array<double, 3>& colour);

struct LayerStyle {
  bool visible = true;
  double opacity = 1;  ///< 0 … 1
  double size_px = 3;  ///< line width (track) or marker size (crossovers, targets)
};

class TrackMapView : public VtkOpenGLWidget {
  Q_OBJECT

 public:
  explicit TrackMapView(QWidget* parent = nullptr);
  ~TrackMapView() override;

  /// Shows the log (nullptr clears the view) and fits the camera to its track. The colour
  /// channel is kept if the new log has it, otherwise it falls back to depth (or the first).
  void setLog(std::shared_ptr<const io::DiveLog> log);
  const std::shared_ptr<const io::DiveLog>& log() const;

  /// Names of the numeric channels of the current log (see numericChannels()).
  QStringList availableChannels() const;
  QString colourChannel() const;
  /// Colours the track by `name`; returns false (and changes nothing) if the log lacks it.
  bool setColourChannel(const QString& name);
  /// The colour range of the track in use: the saturation percentiles of the colour channel's
  /// finite samples, 2 % and 98 % by default (NaN, NaN when there are none).
  std::array<double, 2> colourRange() const;
  /// The track's, grid's and crossovers' colour scales in use (invalid when not shown).
  const ColourScale& trackScale() const;
  const ColourScale& gridScale() const;
  const ColourScale& crossoverScale() const;
  /// The colour channel's values, one per log sample (empty without).
  const std::vector<double>& colourValues() const;
  /// The points of the track line the last render drew: a coarse line at overview zoom, the
  /// fine one (a point every 1/2000 of the extent) zoomed in.
  std::size_t drawnTrackPoints() const;
  /// "Track: anomaly (nT)", in the user's language.
  QString trackLegendTitle() const;

  /// An extra colour channel, one value per log sample (e.g. the processed tmi_cal or
  /// anomaly); replaces an extra channel of that name and hides a log channel of that name.
  /// Listed by availableChannels(); setLog() removes them. Throws auvmag::Error unless
  /// there is a log and values_per_sample has log()->size() values.
  void setExtraChannel(const QString& name, const QString& unit,
                       std::vector<double> values_per_sample);
  /// The same, sharing values the caller keeps (no copy of a day-long dive's channel).
  void setExtraChannel(const QString& name, const QString& unit,
                       std::shared_ptr<const std::vector<double>> values_per_sample);
  void removeExtraChannels();

  /// Percentiles (0 … 100) of the values at which the track's and the grid's colour maps
  /// saturate; (2, 98) by default. Throws std::invalid_argument unless 0 <= low <= high <= 100.
  void setSaturationPercentiles(double low_pct, double high_pct);
  std::array<double, 2> saturationPercentiles() const;
  /// Linear by default; equalisation gives each colour as many of the track's (grid's) values.
  void setColourStretch(ColourStretch stretch);
  ColourStretch colourStretch() const;
  /// The colour the track gets for `value` (RGB, 0 … 1).
  std::array<double, 3> trackColourOf(double value) const;

  /// A grid drawn under the track, cell by cell where its UTM coordinates put it, with its own
  /// legend ("Grid: field (unit)", diverging blue–white–red map); NaN cells are not drawn.
  /// nullptr removes it. Without a positioned log the projection centres on the grid.
  void setGrid(std::shared_ptr<const gridding::Grid> grid, const QString& field,
               const QString& unit);
  const std::shared_ptr<const gridding::Grid>& grid() const;
  /// The grid's colour range in use (its saturation percentiles; NaN, NaN without a grid).
  std::array<double, 2> gridColourRange() const;
  /// The colour of a grid value before hill-shading.
  std::array<double, 3> gridColourOf(double value) const;
  /// The grid's value at a position (NaN outside the grid, on a NaN cell or without a grid).
  double gridValueAt(double lat_deg, double lon_deg) const;
  /// Shades the grid as relief lit from the north-west (off by default).
  void setHillShading(bool on);
  bool hillShading() const;

  void setLayerStyle(MapLayer layer, const LayerStyle& style);
  LayerStyle layerStyle(MapLayer layer) const;
  static LayerStyle defaultLayerStyle(MapLayer layer);
  /// The grid's value and the nearest track sample's (within 10 px) at a map point, e.g.
  /// "grid 12.3 nT  ·  track anomaly 11.8 nT"; empty where there is neither.
  QString valueReadout(double east_m, double north_m) const;

  /// Gives this view and `other` one colour scale for the track and one for the crossovers,
  /// computed over both views' values (e.g. raw | calibrated side by side); nullptr unshares.
  void shareColourScales(TrackMapView* other);
  /// Hides the legend column (e.g. the left view of a shared pair); shown by default.
  void setLegendVisible(bool visible);
  const MapLegend& legend() const;

  /// Crossings as square markers of a constant size on screen (the layer's size, smaller while
  /// the median crossing would touch its nearest neighbour), coloured by their difference over
  /// a symmetric range ±max(|low|, |high|) of the differences' saturation percentiles, with
  /// their own legend.
  void setCrossovers(const crossovers::CrossoverResult& result);
  void clearCrossovers();
  std::array<double, 2> crossoverColourRange() const;
  std::array<double, 3> crossoverColourOf(double difference) const;

  /// Known targets, drawn as triangles with their names.
  void setTargets(std::vector<io::Target> targets);
  const std::vector<io::Target>& targets() const;
  static std::array<double, 3> targetColour();

  /// Detected targets, drawn in the Targets layer's style over the known targets; setLog()
  /// keeps them (they are geographic).
  void setPicks(std::vector<MapPick> picks);
  const std::vector<MapPick>& picks() const;
  /// Rings the pick numbered `id` in white (0: none).
  void setSelectedPick(int id);
  int selectedPick() const;
  /// The pick whose disc (or trace) is under a widget position, within a few pixels; 0 none.
  int pickAt(const QPointF& position) const;
  /// A pick's position in widget pixels (origin top left) as the last render placed it.
  QPointF pickPosition(int id) const;

  /// A campaign's dives, each a line in its colour under the log's track, drawn in the Track
  /// layer's style with a legend of their names; they keep their place when setLog() changes
  /// the log. Without a log they set the projection and the camera's fit.
  void setDiveTracks(std::vector<DiveTrack> tracks);
  const std::vector<DiveTrack>& diveTracks() const;
  /// Draws dive `index` over the others, wider and ringed, the others dimmed (−1: none).
  void setSelectedDive(int index);
  int selectedDive() const;
  /// Fits the camera to dive `index`'s track (the whole campaign for −1).
  void fitDive(int index);

  /// A cross marking e.g. the vehicle at the cursor time; a NaN coordinate hides it.
  void setMarker(double lat_deg, double lon_deg);
  static std::array<double, 3> markerColour();
  /// Moves the view so that the point is at the centre of the data (beside the legend),
  /// keeping the zoom.
  void centreOn(double lat_deg, double lon_deg);
  /// Centres on the point and zooms in until the view is at most `height_m` tall (never out).
  void zoomTo(double lat_deg, double lon_deg, double height_m);

  /// "lat, lon  |  UTM 31N 512345.6 E 6712345.7 N" (only "lat, lon" beyond the UTM latitudes).
  static QString coordinateText(double lat_deg, double lon_deg);

  /// The cleaning on the map: polygon masks outlined (vertices (lat, lon)), the track
  /// stretches of the masked samples drawn grey over the colours, and the spikes (sample
  /// indices) as red dots. Empty arguments remove them; setLog() does too.
  void setCleaningOverlay(std::vector<std::vector<std::pair<double, double>>> polygons_deg,
                          const std::vector<bool>& masked_samples,
                          std::vector<std::size_t> spike_samples);
  std::size_t cleaningPolygonCount() const;
  /// Track points drawn grey as masked.
  std::size_t maskedTrackPoints() const;

  /// While on, a left drag draws a polygon instead of panning and its release emits
  /// lassoSelected() and lassoPolygon(). Off by default.
  void setLassoMode(bool on);
  bool lassoMode() const;

  /// Makes `other` use this view's camera: a pan or zoom in either re-renders both. Linking to
  /// a third view joins it to the same camera. unlinkCamera() gives this view its own copy.
  void linkCamera(TrackMapView* other);
  void unlinkCamera();

  /// The view as drawn, legends included, in device pixels.
  QImage renderImage();

  /// The projection of the current log (centred on its position bounding box).
  const geodesy::LocalProjection& projection() const;
  static std::array<double, 3> backgroundColour();
  /// The map point under a widget position (device-independent pixels, origin top left).
  geodesy::LocalProjection::EastNorth mapPointAt(const QPointF& position) const;

 public slots:
  /// Fits the whole track into the view.
  void resetCamera();

 signals:
  void colourChannelChanged(const QString& name);
  /// The pointer moved over the map (only while a track is shown).
  void cursorMoved(double east_m, double north_m, double lat_deg, double lon_deg);
  void cursorLeft();
  /// Indices of the log's samples inside the lasso polygon (even-odd rule), ascending.
  void lassoSelected(std::vector<std::size_t> sample_indices);
  /// The lasso's vertices (lat, lon) as drawn, emitted just before lassoSelected().
  void lassoPolygon(std::vector<std::pair<double, double>> vertices_deg);
  /// A click (press and release without a drag) on a pick's disc or trace.
  void pickClicked(int id);

 protected:
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  // Construction: the renderer's props, in the order they draw in, then the navigation.
  void addWorldActors();
  void addLegend();
  void addScreenActors();
  void installInteractorStyle();
  void rebuildTrack();
  void recolour();
  void rebuildGrid();
  void updateGridRange();
  void recolourGrid();
  void applyLayerStyles();
  /// The legends of the visible coloured layers, and the data's viewport beside them.
  void updateLegend();
  void rebuildCrossovers();
  void rebuildTargets();
  void addDiveActors();
  void rebuildDiveTracks();
  void styleDiveTracks();
  /// Points the camera at the local extent (east min, east max, north min, north max).
  void fitCamera(std::array<double, 4> bounds_m);
  void addPickActors();
  void rebuildPicks();
  void rebuildLasso();
  void addCleaningActors();
  void rebuildCleaning();
  /// Everything drawn at a fixed pixel size (scale bar, north arrow, symbols, labels),
  /// recomputed before each frame.
  void updateScreenOverlays();
  void updateSymbols(bool visible);
  void updateCrossoverSize();
  void observeCamera();
  void forgetCamera();

  using Scene = TrackMapScene;
  std::unique_ptr<Scene> scene_;
};

}  // namespace auvmag::widgets
