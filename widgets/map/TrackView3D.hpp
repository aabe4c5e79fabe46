#pragma once
// The dive in 3D: the vehicle's track at east, north, −depth × vertical exaggeration, coloured
// like the 2D map (by depth until told otherwise), with its legend in a column beside the
// scene, and the seabed under it (depth + altitude) as a thinner line, with axes labelled
// in true metres whatever the exaggeration. Trackball camera: left drag rotates, the wheel
// zooms, middle drag pans, 'r' refits.

#include <QImage>
#include <QString>
#include <array>
#include <memory>
#include <vector>

#include "geodesy/local_projection.hpp"
#include "io/dive_log.hpp"
#include "map/ColourScale.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace auvmag::widgets {

class MapLegend;

class TrackView3D : public VtkOpenGLWidget {
  Q_OBJECT

 public:
  explicit TrackView3D(QWidget* parent = nullptr);
  ~TrackView3D() override;

  /// Shows the log's positioned samples with depth (nullptr clears) and fits the camera.
  void setLog(std::shared_ptr<const io::DiveLog> log);
  const std::shared_ptr<const io::DiveLog>& log() const;
  /// Vertical exaggeration (> 0, default 5); throws std::invalid_argument otherwise.
  void setVerticalExaggeration(double factor);
  double verticalExaggeration() const;

  /// Colours the track by one value per log sample on `scale` (pass the 2D map's colour
  /// values, scale and legend title so both views agree). Without values, or with a count
  /// other than the log's, the track is coloured by depth as the map colours it (2–98 %,
  /// viridis, shallow dark).
  void setColouring(std::vector<double> values_per_sample, const ColourScale& scale,
                    const QString& title);
  /// The colour the track has at a sample (RGB 0 … 1; the NaN grey without a value).
  std::array<double, 3> colourOfSample(std::size_t sample) const;
  const MapLegend& legend() const;
  /// The view as drawn, legend included, in device pixels.
  QImage renderImage();

  const geodesy::LocalProjection& projection() const;
  /// The scene point (east, north, up × exaggeration in m) of a sample; NaN when the sample has
  /// no position or depth.
  std::array<double, 3> scenePoint(std::size_t sample) const;
  /// Depth range of the track (m; NaN, NaN without a track).
  std::array<double, 2> depthRange() const;
  static std::array<double, 3> backgroundColour();

 public slots:
  void resetCamera();

 protected:
  void resizeGL(int w, int h) override;

 private:
  void rebuild();
  void recolour();
  void placeLegend();

  struct Scene;
  std::unique_ptr<Scene> scene_;
};

}  // namespace auvmag::widgets
