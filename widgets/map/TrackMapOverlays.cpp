// What TrackMapView draws at a fixed pixel size over the map: north arrow, scale bar, target
// symbols and their names, the marker, and the notice of an empty view.

#include <vtkCoordinate.h>
#include <vtkTextProperty.h>

#include <QString>
#include <array>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "map/TrackMapScene.hpp"

namespace auvmag::widgets {
namespace {

// A scale-bar length of 1, 2 or 5 × 10^k metres not longer than max_m.
double niceLength_m(double max_m) {
  const double decade = std::pow(10.0, std::floor(std::log10(max_m)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * decade <= max_m) return m * decade;
  return decade;
}

QString lengthLabel(double length_m) {
  if (length_m >= 1000) return TrackMapView::tr("%1 km").arg(length_m / 1000);
  if (length_m >= 1) return TrackMapView::tr("%1 m").arg(length_m);
  return TrackMapView::tr("%1 cm").arg(length_m * 100);
}

void polygon(vtkPoints* points, vtkCellArray* fill, vtkCellArray* outline,
             std::initializer_list<std::array<double, 2>> corners) {
  std::vector<vtkIdType> ids;
  for (const auto& c : corners) ids.push_back(points->InsertNextPoint(c[0], c[1], 0));
  fill->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  ids.push_back(ids.front());
  outline->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
}

// North arrow, top right: the map's north is always up (the camera never rolls).
void drawNorthArrow(TrackMapScene& s, const int* size_px, double dpr, bool visible) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto fill = vtkSmartPointer<vtkCellArray>::New();
  auto outline = vtkSmartPointer<vtkCellArray>::New();
  const double x = size_px[0] - 36 * dpr, tip = size_px[1] - 30 * dpr;
  const double base = tip - 32 * dpr, half = 9 * dpr, notch = base + 9 * dpr;
  polygon(points, fill, outline, {{x, tip}, {x - half, base}, {x, notch}, {x + half, base}});
  s.north_arrow.setGeometry(points, fill, outline);
  s.north_arrow.setVisible(visible);
  s.north_label->SetVisibility(visible);
  s.north_label->GetTextProperty()->SetFontSize(static_cast<int>(15 * dpr));
  s.north_label->SetDisplayPosition(static_cast<int>(x), static_cast<int>(tip + 3 * dpr));
}

// Targets: a triangle on the position, the name to its right.
void drawTargetSymbols(TrackMapScene& s, vtkRenderer* ren, double dpr) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto fill = vtkSmartPointer<vtkCellArray>::New();
  auto outline = vtkSmartPointer<vtkCellArray>::New();
  const LayerStyle& style = s.style(MapLayer::Targets);
  const double r = style.size_px * dpr;
  for (std::size_t i = 0; i < s.targets.size(); ++i) {
    const auto p = toDisplay(ren, s.projection, s.targets[i].lat_deg, s.targets[i].lon_deg);
    polygon(
        points, fill, outline,
        {{p[0], p[1] + r}, {p[0] - 0.87 * r, p[1] - 0.5 * r}, {p[0] + 0.87 * r, p[1] - 0.5 * r}});
    vtkTextActor* label = s.target_labels[i];
    label->GetTextProperty()->SetFontSize(static_cast<int>(13 * dpr));
    label->SetDisplayPosition(static_cast<int>(p[0] + r + 3 * dpr), static_cast<int>(p[1]));
  }
  s.target_symbols.setGeometry(points, fill, outline);
  s.target_symbols.setVisible(style.visible && !s.targets.empty());
}

// The marker: a cross with a dark outline around an open centre, so the track under it stays
// visible.
void drawMarker(TrackMapScene& s, vtkRenderer* ren, double dpr) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto fill = vtkSmartPointer<vtkCellArray>::New();
  auto outline = vtkSmartPointer<vtkCellArray>::New();
  const bool shown = std::isfinite(s.marker_lat_deg) && std::isfinite(s.marker_lon_deg);
  if (shown) {
    const auto p = toDisplay(ren, s.projection, s.marker_lat_deg, s.marker_lon_deg);
    const double inner = 4 * dpr, outer = 13 * dpr, w = 2.5 * dpr;
    for (int k = 0; k < 4; ++k) {
      // Arm k points along (dx, dy).
      const double dx = k == 0 ? 1 : k == 1 ? -1 : 0, dy = k == 2 ? 1 : k == 3 ? -1 : 0;
      const double ox = -dy * w, oy = dx * w;  // half width across the arm
      polygon(points, fill, outline,
              {{p[0] + dx * inner + ox, p[1] + dy * inner + oy},
               {p[0] + dx * outer + ox, p[1] + dy * outer + oy},
               {p[0] + dx * outer - ox, p[1] + dy * outer - oy},
               {p[0] + dx * inner - ox, p[1] + dy * inner - oy}});
    }
  }
  s.marker.setGeometry(points, fill, outline);
  s.marker.setVisible(shown);
}

}  // namespace

void TrackMapView::addScreenActors() {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  addPickActors();  // under the known targets: a match leaves the known target's name readable
  s.target_symbols.setUp(ren, kTargetColour, 2.0f);
  s.marker.setUp(ren, kMarkerColour, 1.5f);
  s.north_arrow.setUp(ren, kForeground, 1.5f);
  s.north_label->SetInput(tr("N").toUtf8().constData());
  s.north_label->GetTextProperty()->SetColor(kForeground[0], kForeground[1], kForeground[2]);
  s.north_label->GetTextProperty()->SetFontFamilyToArial();
  s.north_label->GetTextProperty()->BoldOn();
  s.north_label->GetTextProperty()->SetJustificationToCentered();
  ren->AddActor2D(s.north_label);

  s.scale_bar_mapper->SetInputData(s.scale_bar);
  s.scale_bar_actor->SetMapper(s.scale_bar_mapper);
  s.scale_bar_actor->GetProperty()->SetColor(kForeground[0], kForeground[1], kForeground[2]);
  s.scale_bar_actor->GetProperty()->SetLineWidth(2.0f);
  ren->AddActor2D(s.scale_bar_actor);
  s.scale_label->GetTextProperty()->SetColor(kForeground[0], kForeground[1], kForeground[2]);
  s.scale_label->GetTextProperty()->SetFontSize(13);
  s.scale_label->GetTextProperty()->SetFontFamilyToArial();
  s.scale_label->GetTextProperty()->SetJustificationToCentered();
  ren->AddActor2D(s.scale_label);

  styleEmptyNotice(
      s.empty_label,
      tr("Open a dive log (File ▸ Open…) or drop CSV files here").toUtf8().constData());
  ren->AddActor2D(s.empty_label);
}

void TrackMapView::updateSymbols(bool visible) {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  const double dpr = devicePixelRatioF();
  drawNorthArrow(s, ren->GetSize(), dpr, visible);
  drawPicks(s, ren, dpr);
  drawTargetSymbols(s, ren, dpr);
  drawMarker(s, ren, dpr);
  updateCrossoverSize();
  updateTrackDetail(s, ren, dpr);
}

void TrackMapView::updateScreenOverlays() {
  Scene& s = *scene_;
  const int* size_px = renderer()->GetSize();
  vtkCamera* camera = renderer()->GetActiveCamera();
  const bool visible = s.hasContent() && size_px[0] > 0 && size_px[1] > 0;
  s.scale_bar_actor->SetVisibility(visible);
  s.scale_label->SetVisibility(visible);
  updateSymbols(visible);
  if (!visible) return;
  const double metres_per_px = 2 * camera->GetParallelScale() / size_px[1];
  const double length_m = niceLength_m(0.2 * size_px[0] * metres_per_px);
  const double length_px = length_m / metres_per_px;
  const double dpr = devicePixelRatioF();
  const double x0 = 24 * dpr, y0 = 22 * dpr, tick = 6 * dpr;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->InsertNextPoint(x0, y0 + tick, 0);
  points->InsertNextPoint(x0, y0, 0);
  points->InsertNextPoint(x0 + length_px, y0, 0);
  points->InsertNextPoint(x0 + length_px, y0 + tick, 0);
  auto line = vtkSmartPointer<vtkCellArray>::New();
  const vtkIdType ids[4] = {0, 1, 2, 3};
  line->InsertNextCell(4, ids);
  s.scale_bar->SetPoints(points);
  s.scale_bar->SetLines(line);
  s.scale_bar->Modified();
  s.scale_label->SetInput(lengthLabel(length_m).toUtf8().constData());
  s.scale_label->GetTextProperty()->SetFontSize(static_cast<int>(13 * dpr));
  s.scale_label->SetDisplayPosition(static_cast<int>(x0 + length_px / 2),
                                    static_cast<int>(y0 + tick));
}

}  // namespace auvmag::widgets
