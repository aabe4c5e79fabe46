#pragma once
// Plan view of a dive: the track in local east/north metres, coloured by one channel, with a
// colour bar, a scale bar and a north arrow; optionally a UTM grid under the track, crossover
// markers, known targets and a vehicle marker over it. Left drag pans (or draws a lasso in
// lasso mode), the wheel zooms about the cursor, 'r' refits.

#include <QImage>
#include <QString>
#include <QStringList>
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "crossovers/crossovers.hpp"
#include "geodesy/local_projection.hpp"
#include "gridding/grid.hpp"
#include "io/dive_log.hpp"
#include "io/targets.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace auvmag::widgets {

struct TrackMapScene;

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
  /// finite samples, (min, max) by default (NaN, NaN when there are none).
  std::array<double, 2> colourRange() const;

  /// An extra colour channel, one value per log sample (e.g. the processed tmi_cal or
  /// anomaly); replaces an extra channel of that name and hides a log channel of that name.
  /// Listed by availableChannels(); setLog() removes them. Throws auvmag::Error unless
  /// there is a log and values_per_sample has log()->size() values.
  void setExtraChannel(const QString& name, const QString& unit,
                       std::vector<double> values_per_sample);
  void removeExtraChannels();

  /// Percentiles (0 … 100) of the values at which the track's and the grid's colour maps
  /// saturate; (0, 100) by default. Throws std::invalid_argument unless 0 <= low <= high <= 100.
  void setSaturationPercentiles(double low_pct, double high_pct);
  std::array<double, 2> saturationPercentiles() const;
  /// The colour the track gets for `value` (RGB, 0 … 1).
  std::array<double, 3> trackColourOf(double value) const;

  /// A grid drawn under the track, cell by cell where its UTM coordinates put it, with its own
  /// colour bar (`field (unit)`, diverging blue–white–red map); NaN cells are not drawn.
  /// nullptr removes it. Without a positioned log the projection centres on the grid.
  void setGrid(std::shared_ptr<const gridding::Grid> grid, const QString& field,
               const QString& unit);
  const std::shared_ptr<const gridding::Grid>& grid() const;
  /// The grid's colour range in use (its saturation percentiles; NaN, NaN without a grid).
  std::array<double, 2> gridColourRange() const;
  std::array<double, 3> gridColourOf(double value) const;
  void setTrackVisible(bool visible);
  bool isTrackVisible() const;

  /// Crossings as square markers coloured by their difference over a symmetric range
  /// ±max(|low|, |high|) of the differences' saturation percentiles, with their own colour bar.
  void setCrossovers(const crossovers::CrossoverResult& result);
  void clearCrossovers();
  std::array<double, 2> crossoverColourRange() const;
  std::array<double, 3> crossoverColourOf(double difference) const;

  /// Known targets, drawn as triangles with their names.
  void setTargets(std::vector<io::Target> targets);
  const std::vector<io::Target>& targets() const;
  static std::array<double, 3> targetColour();

  /// A cross marking e.g. the vehicle at the cursor time; a NaN coordinate hides it.
  void setMarker(double lat_deg, double lon_deg);
  static std::array<double, 3> markerColour();
  /// Moves the view so that the point is at the widget's centre, keeping the zoom.
  void centreOn(double lat_deg, double lon_deg);

  /// "lat, lon  |  UTM 31N 512345.6 E 6712345.7 N" (only "lat, lon" beyond the UTM latitudes).
  static QString coordinateText(double lat_deg, double lon_deg);

  /// While on, a left drag draws a polygon instead of panning and its release emits
  /// lassoSelected(). Off by default.
  void setLassoMode(bool on);
  bool lassoMode() const;

  /// Makes `other` use this view's camera: a pan or zoom in either re-renders both. Linking to
  /// a third view joins it to the same camera. unlinkCamera() gives this view its own copy.
  void linkCamera(TrackMapView* other);
  void unlinkCamera();

  /// The view as drawn (grabFramebuffer()), in device pixels.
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
  void addColourBars();
  void addScreenActors();
  void installInteractorStyle();
  void rebuildTrack();
  void recolour();
  void rebuildGrid();
  void updateGridRange();
  void rebuildCrossovers();
  void rebuildTargets();
  void rebuildLasso();
  void layoutColourBars();
  /// Everything drawn at a fixed pixel size (scale bar, north arrow, symbols, labels),
  /// recomputed before each frame.
  void updateScreenOverlays();
  void updateSymbols(bool visible);
  void observeCamera();
  void forgetCamera();

  using Scene = TrackMapScene;
  std::unique_ptr<Scene> scene_;
};

}  // namespace auvmag::widgets
