#pragma once
// Plan view of a dive: the track in local east/north metres, coloured by one channel, with a
// colour bar and a scale bar. Left drag pans, the wheel zooms about the cursor, 'r' refits.

#include <QString>
#include <QStringList>
#include <array>
#include <memory>

#include "io/dive_log.hpp"
#include "map/LocalProjection.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace auvmag::widgets {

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
  /// Value range of the colour channel over its finite samples (NaN, NaN when there are none).
  std::array<double, 2> colourRange() const;

  /// The projection of the current log (centred on its position bounding box).
  const LocalProjection& projection() const;
  static std::array<double, 3> backgroundColour();
  /// The map point under a widget position (device-independent pixels, origin top left).
  LocalProjection::EastNorth mapPointAt(const QPointF& position) const;

 public slots:
  /// Fits the whole track into the view.
  void resetCamera();

 signals:
  void colourChannelChanged(const QString& name);
  /// The pointer moved over the map (only while a track is shown).
  void cursorMoved(double east_m, double north_m, double lat_deg, double lon_deg);
  void cursorLeft();

 protected:
  void resizeGL(int w, int h) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void leaveEvent(QEvent* event) override;

 private:
  void rebuildTrack();
  void recolour();
  void updateScaleBar();

  struct Scene;
  std::unique_ptr<Scene> scene_;
};

}  // namespace auvmag::widgets
