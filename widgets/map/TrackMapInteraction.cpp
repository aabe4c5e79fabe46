// How TrackMapView answers the mouse and keys: map-style navigation (the VTK interactor
// style), the lasso drawn with a left drag in lasso mode, and the map point under the cursor.

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkInteractorStyleImage.h>
#include <vtkObjectFactory.h>
#include <vtkRenderWindowInteractor.h>

#include <QMouseEvent>
#include <functional>

#include "map/TrackMapScene.hpp"

namespace auvmag::widgets {
namespace {

// Map-style navigation: left drag pans (vtkInteractorStyleImage would change window/level),
// the wheel zooms about the point under the cursor, 'r' refits; the 3D keys of the base
// styles (slice orientation, wireframe, quit) do not apply to a plan view.
class MapInteractorStyle : public vtkInteractorStyleImage {
 public:
  static MapInteractorStyle* New();
  vtkTypeMacro(MapInteractorStyle, vtkInteractorStyleImage)

      std::function<void()> on_reset;
  std::function<void()> on_user_navigation;

  void OnLeftButtonDown() override {
    const int* position = Interactor->GetEventPosition();
    FindPokedRenderer(position[0], position[1]);
    if (!CurrentRenderer) return;
    GrabFocus(EventCallbackCommand);
    if (on_user_navigation) on_user_navigation();
    StartPan();
  }
  void OnLeftButtonUp() override {
    if (State == VTKIS_PAN) {
      EndPan();
      if (Interactor) ReleaseFocus();
    }
  }
  void OnMouseWheelForward() override { zoomAtCursor(1.2); }
  void OnMouseWheelBackward() override { zoomAtCursor(1 / 1.2); }
  void OnChar() override {
    const char key = Interactor->GetKeyCode();
    if ((key == 'r' || key == 'R') && on_reset) on_reset();
  }

 private:
  void zoomAtCursor(double factor) {
    const int* position = Interactor->GetEventPosition();
    FindPokedRenderer(position[0], position[1]);
    if (!CurrentRenderer) return;
    if (on_user_navigation) on_user_navigation();
    vtkCamera* camera = CurrentRenderer->GetActiveCamera();
    double focal[3];
    camera->GetFocalPoint(focal);
    ComputeWorldToDisplay(CurrentRenderer, focal[0], focal[1], focal[2], focal);
    const double depth = focal[2];
    double before[4], after[4];
    ComputeDisplayToWorld(CurrentRenderer, position[0], position[1], depth, before);
    camera->SetParallelScale(camera->GetParallelScale() / factor);
    ComputeDisplayToWorld(CurrentRenderer, position[0], position[1], depth, after);
    // Keep the world point under the cursor fixed.
    double f[3], p[3];
    camera->GetFocalPoint(f);
    camera->GetPosition(p);
    for (int k = 0; k < 2; ++k) {
      f[k] += before[k] - after[k];
      p[k] += before[k] - after[k];
    }
    camera->SetFocalPoint(f);
    camera->SetPosition(p);
    CurrentRenderer->ResetCameraClippingRange();
    Interactor->Render();
  }
};
vtkStandardNewMacro(MapInteractorStyle)

}  // namespace

void TrackMapView::installInteractorStyle() {
  auto style = vtkSmartPointer<MapInteractorStyle>::New();
  style->SetInteractionModeToImage2D();
  style->on_reset = [this] { resetCamera(); };
  style->on_user_navigation = [this] { scene_->fit_on_resize = false; };
  interactor()->SetInteractorStyle(style);
}

void TrackMapView::setLassoMode(bool on) {
  Scene& s = *scene_;
  s.lasso_mode = on;
  s.lasso_active = false;
  if (!on) s.lasso.clear();
  rebuildLasso();
  requestRender();
}

bool TrackMapView::lassoMode() const { return scene_->lasso_mode; }

void TrackMapView::rebuildLasso() {
  Scene& s = *scene_;
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto line = vtkSmartPointer<vtkCellArray>::New();
  std::vector<vtkIdType> ids;
  for (const MapPoint& p : s.lasso) ids.push_back(points->InsertNextPoint(p.east_m, p.north_m, 3));
  if (ids.size() >= 2) {
    ids.push_back(ids.front());  // drawn closed, as it is tested
    line->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  s.lasso_line->SetPoints(points);
  s.lasso_line->SetLines(line);
  s.lasso_line->Modified();
  s.lasso_actor->SetVisibility(ids.size() >= 2);
}

void TrackMapView::mousePressEvent(QMouseEvent* event) {
  Scene& s = *scene_;
  if (s.lasso_mode && event->button() == Qt::LeftButton) {
    const auto en = mapPointAt(event->position());
    s.lasso = {{en.east_m, en.north_m}};
    s.lasso_active = true;
    rebuildLasso();
    requestRender();
    event->accept();
    return;
  }
  if (event->button() == Qt::LeftButton) s.press_position = event->position();
  VtkOpenGLWidget::mousePressEvent(event);
}

void TrackMapView::mouseReleaseEvent(QMouseEvent* event) {
  Scene& s = *scene_;
  if (s.lasso_active && event->button() == Qt::LeftButton) {
    const auto en = mapPointAt(event->position());
    s.lasso.push_back({en.east_m, en.north_m});
    s.lasso_active = false;
    rebuildLasso();
    requestRender();
    event->accept();
    std::vector<std::pair<double, double>> vertices_deg;
    vertices_deg.reserve(s.lasso.size());
    for (const MapPoint& p : s.lasso) {
      const LocalProjection::LatLon ll = s.projection.toGeographic(p.east_m, p.north_m);
      vertices_deg.emplace_back(ll.lat_deg, ll.lon_deg);
    }
    emit lassoPolygon(std::move(vertices_deg));
    emit lassoSelected(pointsInside(s.lasso, s.sample_east_m, s.sample_north_m));
    return;
  }
  VtkOpenGLWidget::mouseReleaseEvent(event);
  // A click, not the end of a pan: the pointer stayed where it was pressed.
  if (event->button() == Qt::LeftButton &&
      (event->position() - s.press_position).manhattanLength() <= 3) {
    if (const int id = pickAt(event->position()); id != 0) emit pickClicked(id);
  }
}

LocalProjection::EastNorth TrackMapView::mapPointAt(const QPointF& position) const {
  vtkRenderer* ren = renderer();
  const double dpr = devicePixelRatioF();
  const int* size_px = ren->GetSize();
  ren->SetDisplayPoint(position.x() * dpr, size_px[1] - 1 - position.y() * dpr, 0);
  ren->DisplayToWorld();
  double world[4];
  ren->GetWorldPoint(world);
  if (world[3] != 0)
    for (int k = 0; k < 3; ++k) world[k] /= world[3];
  return {world[0], world[1]};
}

void TrackMapView::mouseMoveEvent(QMouseEvent* event) {
  VtkOpenGLWidget::mouseMoveEvent(event);
  const LocalProjection::EastNorth en = mapPointAt(event->position());
  if (scene_->lasso_active) {
    scene_->lasso.push_back({en.east_m, en.north_m});
    rebuildLasso();
    requestRender();
  }
  if (!scene_->log || !scene_->log->hasPosition()) return;
  const LocalProjection::LatLon ll = scene_->projection.toGeographic(en.east_m, en.north_m);
  emit cursorMoved(en.east_m, en.north_m, ll.lat_deg, ll.lon_deg);
}

void TrackMapView::leaveEvent(QEvent* event) {
  VtkOpenGLWidget::leaveEvent(event);
  emit cursorLeft();
}

}  // namespace auvmag::widgets
