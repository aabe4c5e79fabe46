#pragma once
// What the map tests (test_map_*.cpp, run under xvfb-run with map_main.cpp) share: the survey
// frame at 43.05° N 5.95° E, the six-line survey most of them draw, and the view's image, its
// pixels and their colours.

#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QImage>
#include <QPoint>
#include <QTest>
#include <QWidget>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "geodesy/local_projection.hpp"
#include "io/dive_log.hpp"
#include "map/TrackMapView.hpp"

namespace auvmag::testing::map {

inline constexpr double kLat0_deg = 43.05, kLon0_deg = 5.95;

/// East and north in metres from (kLat0_deg, kLon0_deg): where the tests place their samples.
inline const geodesy::LocalProjection& surveyFrame() {
  static const geodesy::LocalProjection frame(kLat0_deg, kLon0_deg);
  return frame;
}

/// Six 300 m lines running east, 40 m apart, a sample every 2 m, a second apart; line k at a
/// depth of 10 m + k × `depth_step_m`.
inline std::shared_ptr<io::DiveLog> linesLog(double depth_step_m) {
  auto log = std::make_shared<io::DiveLog>();
  for (int line = 0; line < 6; ++line)
    for (int i = 0; i <= 150; ++i) {
      const auto ll = surveyFrame().toGeographic(2.0 * i, 40.0 * line);
      log->time_s.push_back(1714554000.0 + static_cast<double>(log->time_s.size()));
      log->lat_deg.push_back(ll.lat_deg);
      log->lon_deg.push_back(ll.lon_deg);
      log->depth_m.push_back(10.0 + depth_step_m * line);
    }
  return log;
}

inline void show(QWidget& w, int width, int height) {
  w.resize(width, height);
  w.show();
  REQUIRE(QTest::qWaitForWindowExposed(&w));
}

/// The view as drawn once the pending events are handled.
inline QImage frame(widgets::TrackMapView& view) {
  QApplication::processEvents();
  return view.renderImage().convertToFormat(QImage::Format_RGB32);
}

/// A point of the view's own local frame → pixel of its image (origin top left, device pixels).
inline QPoint localPixel(widgets::TrackMapView& view, double east_m, double north_m,
                         int image_height) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(east_m, north_m, 0);
  const double* d = c->GetComputedDoubleDisplayValue(view.renderer());
  return {static_cast<int>(std::lround(d[0])),
          static_cast<int>(std::lround(image_height - 1 - d[1]))};
}

/// A point of surveyFrame() → pixel of the view's image.
inline QPoint surveyPixel(widgets::TrackMapView& view, double east_m, double north_m,
                          int image_height) {
  const auto ll = surveyFrame().toGeographic(east_m, north_m);
  const auto en = view.projection().toLocal(ll.lat_deg, ll.lon_deg);
  return localPixel(view, en.east_m, en.north_m, image_height);
}

/// The sum over red, green and blue of |pixel − colour| in 0–255 steps.
inline double colourDistance(QRgb a, const std::array<double, 3>& b) {
  return std::abs(qRed(a) - 255 * b[0]) + std::abs(qGreen(a) - 255 * b[1]) +
         std::abs(qBlue(a) - 255 * b[2]);
}

}  // namespace auvmag::testing::map
