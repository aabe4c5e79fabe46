#pragma once
// The dive in 3D: the vehicle's track at east, north, −depth × vertical exaggeration, coloured
// by depth, and the seabed under it (depth + altitude) as a thinner line, with axes labelled
// in true metres whatever the exaggeration. Trackball camera: left drag rotates, the wheel
// zooms, middle drag pans, 'r' refits.

#include <QString>
#include <array>
#include <memory>

#include "geodesy/local_projection.hpp"
#include "io/dive_log.hpp"
#include "vtk/VtkOpenGLWidget.hpp"

namespace auvmag::widgets {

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

  const geodesy::LocalProjection& projection() const;
  /// The scene point (east, north, up × exaggeration in m) of a sample; NaN when the sample has
  /// no position or depth.
  std::array<double, 3> scenePoint(std::size_t sample) const;
  /// Depth range of the track's colouring (m; NaN, NaN without a track).
  std::array<double, 2> depthRange() const;
  static std::array<double, 3> backgroundColour();

 public slots:
  void resetCamera();

 private:
  void rebuild();

  struct Scene;
  std::unique_ptr<Scene> scene_;
};

}  // namespace auvmag::widgets
