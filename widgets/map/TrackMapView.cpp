#include "map/TrackMapView.hpp"

#include <QMouseEvent>
#include <QtGlobal>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCommand.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkInteractorStyleImage.h>
#include <vtkLookupTable.h>
#include <vtkObjectFactory.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include "map/LogChannels.hpp"

namespace auvmag::widgets {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::array<double, 3> kBackground{0.13, 0.15, 0.18};
const std::array<double, 3> kForeground{0.92, 0.93, 0.95};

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

// Viridis (matplotlib), eight evenly spaced stops: perceptually uniform and readable by
// colour-blind users, unlike a rainbow.
vtkSmartPointer<vtkLookupTable> makeViridis() {
  static const double stops[8][3] = {
      {0x44, 0x01, 0x54}, {0x46, 0x32, 0x7e}, {0x36, 0x5c, 0x8d}, {0x27, 0x7f, 0x8e},
      {0x1f, 0xa1, 0x87}, {0x4a, 0xc1, 0x6d}, {0xa0, 0xda, 0x39}, {0xfd, 0xe7, 0x25}};
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  const int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const double t = 7.0 * i / (n - 1);
    const int k = std::min(6, static_cast<int>(t));
    const double w = t - k;
    double rgb[3];
    for (int c = 0; c < 3; ++c) rgb[c] = ((1 - w) * stops[k][c] + w * stops[k + 1][c]) / 255.0;
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->SetNanColor(0.55, 0.55, 0.58, 1.0);
  lut->Build();
  return lut;
}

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

}  // namespace

struct TrackMapView::Scene {
  std::shared_ptr<const io::DiveLog> log;
  LocalProjection projection;
  std::vector<ChannelInfo> channels;
  QString channel;
  std::array<double, 2> range{kNaN, kNaN};
  bool fit_on_resize = true;  ///< until the user navigates, a resize refits the track
  /// east min, east max, north min, north max of the positioned samples (min > max: none)
  std::array<double, 4> extent_m{1, 0, 1, 0};

  vtkNew<vtkPolyData> track;
  vtkNew<vtkPolyDataMapper> track_mapper;
  vtkNew<vtkActor> track_actor;
  /// A wider neutral line under the track, so both ends of the colour map stand out from
  /// the background (the dark viridis end would otherwise merge with it).
  vtkNew<vtkPolyDataMapper> halo_mapper;
  vtkNew<vtkActor> halo_actor;
  vtkSmartPointer<vtkLookupTable> lut = makeViridis();
  vtkNew<vtkScalarBarActor> colour_bar;

  vtkNew<vtkPolyData> ends;  ///< start (green) and end (red) markers
  vtkNew<vtkPolyDataMapper> ends_mapper;
  vtkNew<vtkActor> ends_actor;

  vtkNew<vtkPolyData> scale_bar;
  vtkNew<vtkPolyDataMapper2D> scale_bar_mapper;
  vtkNew<vtkActor2D> scale_bar_actor;
  vtkNew<vtkTextActor> scale_label;
  vtkNew<vtkTextActor> empty_label;
};

TrackMapView::TrackMapView(QWidget* parent) : VtkOpenGLWidget(parent), scene_(new Scene) {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  ren->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  ren->GetActiveCamera()->ParallelProjectionOn();

  s.halo_mapper->SetInputData(s.track);
  s.halo_mapper->ScalarVisibilityOff();
  s.halo_actor->SetMapper(s.halo_mapper);
  s.halo_actor->GetProperty()->SetColor(0.40, 0.43, 0.48);
  s.halo_actor->GetProperty()->SetLineWidth(6.0f);
  s.halo_actor->GetProperty()->LightingOff();
  ren->AddActor(s.halo_actor);  // first, so that the track draws over it at equal depth

  s.track_mapper->SetInputData(s.track);
  s.track_mapper->SetLookupTable(s.lut);
  s.track_mapper->SetScalarModeToUsePointData();
  s.track_mapper->UseLookupTableScalarRangeOff();
  s.track_mapper->ScalarVisibilityOn();
  s.track_mapper->InterpolateScalarsBeforeMappingOn();
  s.track_actor->SetMapper(s.track_mapper);
  s.track_actor->GetProperty()->SetLineWidth(3.0f);
  s.track_actor->GetProperty()->LightingOff();
  ren->AddActor(s.track_actor);

  s.ends_mapper->SetInputData(s.ends);
  s.ends_mapper->SetScalarModeToUsePointData();
  s.ends_mapper->SetColorModeToDirectScalars();
  s.ends_actor->SetMapper(s.ends_mapper);
  s.ends_actor->GetProperty()->SetPointSize(11.0f);
  s.ends_actor->GetProperty()->RenderPointsAsSpheresOn();
  s.ends_actor->GetProperty()->LightingOff();
  ren->AddActor(s.ends_actor);

  s.colour_bar->SetLookupTable(s.lut);
  s.colour_bar->SetOrientationToVertical();
  s.colour_bar->SetNumberOfLabels(5);
  s.colour_bar->SetLabelFormat("%-.5g");
  s.colour_bar->SetMaximumWidthInPixels(110);
  s.colour_bar->SetBarRatio(0.25);
  s.colour_bar->GetPositionCoordinate()->SetValue(0.87, 0.12);
  s.colour_bar->SetWidth(0.11);
  s.colour_bar->SetHeight(0.76);
  s.colour_bar->UnconstrainedFontSizeOn();
  s.colour_bar->SetVerticalTitleSeparation(10);
  s.colour_bar->SetTextPad(4);
  for (vtkTextProperty* text : {s.colour_bar->GetTitleTextProperty(),
                                s.colour_bar->GetLabelTextProperty()}) {
    text->SetColor(kForeground[0], kForeground[1], kForeground[2]);
    text->SetFontFamilyToArial();
    text->ShadowOff();
    text->ItalicOff();
    text->BoldOff();
  }
  s.colour_bar->GetTitleTextProperty()->SetFontSize(15);
  s.colour_bar->GetTitleTextProperty()->BoldOn();
  s.colour_bar->GetLabelTextProperty()->SetFontSize(13);
  s.colour_bar->VisibilityOff();
  ren->AddActor2D(s.colour_bar);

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

  s.empty_label->SetInput(tr("Open a dive log (File ▸ Open…) or drop CSV files here").toUtf8().constData());
  s.empty_label->GetTextProperty()->SetColor(0.62, 0.65, 0.70);
  s.empty_label->GetTextProperty()->SetFontSize(16);
  s.empty_label->GetTextProperty()->SetFontFamilyToArial();
  s.empty_label->GetTextProperty()->SetJustificationToCentered();
  s.empty_label->GetTextProperty()->SetVerticalJustificationToCentered();
  s.empty_label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  s.empty_label->GetPositionCoordinate()->SetValue(0.5, 0.5);
  ren->AddActor2D(s.empty_label);

  auto style = vtkSmartPointer<MapInteractorStyle>::New();
  style->SetInteractionModeToImage2D();
  style->on_reset = [this] { resetCamera(); };
  style->on_user_navigation = [this] { scene_->fit_on_resize = false; };
  interactor()->SetInteractorStyle(style);

  // The scale bar follows the zoom: recompute it just before each frame.
  auto before_render = vtkSmartPointer<vtkCallbackCommand>::New();
  before_render->SetClientData(this);
  before_render->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<TrackMapView*>(self)->updateScaleBar();
  });
  ren->AddObserver(vtkCommand::StartEvent, before_render);

  rebuildTrack();
}

TrackMapView::~TrackMapView() {
  // The observer and the style's callbacks refer to this view; the renderer and interactor
  // belong to the base class and outlive this destructor.
  renderer()->RemoveObservers(vtkCommand::StartEvent);
  interactor()->SetInteractorStyle(nullptr);
}

const std::shared_ptr<const io::DiveLog>& TrackMapView::log() const { return scene_->log; }
const LocalProjection& TrackMapView::projection() const { return scene_->projection; }
std::array<double, 3> TrackMapView::backgroundColour() { return kBackground; }
std::array<double, 2> TrackMapView::colourRange() const { return scene_->range; }
QString TrackMapView::colourChannel() const { return scene_->channel; }

QStringList TrackMapView::availableChannels() const {
  QStringList names;
  for (const ChannelInfo& c : scene_->channels) names << QString::fromStdString(c.name);
  return names;
}

void TrackMapView::setLog(std::shared_ptr<const io::DiveLog> log) {
  Scene& s = *scene_;
  s.log = std::move(log);
  s.channels = s.log ? numericChannels(*s.log) : std::vector<ChannelInfo>{};
  const QStringList names = availableChannels();
  QString channel = s.channel;
  if (!names.contains(channel))
    channel = names.contains(QStringLiteral("depth")) ? QStringLiteral("depth")
                                                      : (names.isEmpty() ? QString() : names.front());
  const bool channel_changed = channel != s.channel;
  s.channel = channel;
  rebuildTrack();
  resetCamera();
  if (channel_changed) emit colourChannelChanged(s.channel);
}

bool TrackMapView::setColourChannel(const QString& name) {
  if (!availableChannels().contains(name)) return false;
  if (name == scene_->channel) return true;
  scene_->channel = name;
  recolour();
  requestRender();
  emit colourChannelChanged(name);
  return true;
}

void TrackMapView::rebuildTrack() {
  Scene& s = *scene_;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto end_points = vtkSmartPointer<vtkPoints>::New();
  auto end_verts = vtkSmartPointer<vtkCellArray>::New();
  auto end_colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  end_colours->SetNumberOfComponents(3);

  const io::DiveLog* log = s.log.get();
  s.extent_m = {1, 0, 1, 0};
  const bool has_track = log && log->hasPosition();
  if (has_track) {
    double lat_min = std::numeric_limits<double>::infinity(), lat_max = -lat_min;
    double lon_min = lat_min, lon_max = -lat_min;
    for (std::size_t i = 0; i < log->size(); ++i) {
      const double lat = log->lat_deg[i], lon = log->lon_deg[i];
      if (!std::isfinite(lat) || !std::isfinite(lon)) continue;
      lat_min = std::min(lat_min, lat);
      lat_max = std::max(lat_max, lat);
      lon_min = std::min(lon_min, lon);
      lon_max = std::max(lon_max, lon);
    }
    if (lat_min <= lat_max) s.projection = {0.5 * (lat_min + lat_max), 0.5 * (lon_min + lon_max)};

    // Every sample is a point so that the colour array lines up with the samples; a sample
    // without a position breaks the line instead of joining across the gap.
    points->SetNumberOfPoints(static_cast<vtkIdType>(log->size()));
    std::vector<vtkIdType> run;
    auto flush = [&] {
      if (run.size() >= 2) lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
      run.clear();
    };
    vtkIdType first = -1, last = -1;
    s.extent_m = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < log->size(); ++i) {
      const double lat = log->lat_deg[i], lon = log->lon_deg[i];
      const auto id = static_cast<vtkIdType>(i);
      if (!std::isfinite(lat) || !std::isfinite(lon)) {
        points->SetPoint(id, 0, 0, 0);
        flush();
        continue;
      }
      const auto en = s.projection.toLocal(lat, lon);
      points->SetPoint(id, en.east_m, en.north_m, 0);
      s.extent_m = {std::min(s.extent_m[0], en.east_m), std::max(s.extent_m[1], en.east_m),
                    std::min(s.extent_m[2], en.north_m), std::max(s.extent_m[3], en.north_m)};
      run.push_back(id);
      if (first < 0) first = id;
      last = id;
    }
    flush();
    if (first >= 0) {
      const unsigned char start_rgb[3] = {46, 204, 113}, end_rgb[3] = {231, 76, 60};
      double p[3];
      for (auto [id, rgb] : {std::pair{first, start_rgb}, std::pair{last, end_rgb}}) {
        points->GetPoint(id, p);
        p[2] = 1;  // in front of the track (the camera looks down from +z)
        const vtkIdType vid = end_points->InsertNextPoint(p);
        end_verts->InsertNextCell(1, &vid);
        end_colours->InsertNextTypedTuple(rgb);
      }
    }
  }
  s.track->SetPoints(points);
  s.track->SetLines(lines);
  s.ends->SetPoints(end_points);
  s.ends->SetVerts(end_verts);
  s.ends->GetPointData()->SetScalars(end_colours);
  s.ends->Modified();
  s.empty_label->SetVisibility(!has_track);
  if (log && !has_track)
    s.empty_label->SetInput(tr("This log has no positions (lat, lon): no track to show")
                                .toUtf8().constData());
  recolour();
}

void TrackMapView::recolour() {
  Scene& s = *scene_;
  s.range = {kNaN, kNaN};
  std::vector<double> values;
  const ChannelInfo* info = nullptr;
  if (s.log && s.log->hasPosition()) {
    for (const ChannelInfo& c : s.channels)
      if (QString::fromStdString(c.name) == s.channel) info = &c;
    if (info) values = channelValues(*s.log, info->name);
  }
  if (!info || values.empty()) {
    s.track->GetPointData()->SetScalars(nullptr);
    s.track_mapper->ScalarVisibilityOff();
    s.track_actor->GetProperty()->SetColor(kForeground[0], kForeground[1], kForeground[2]);
    s.colour_bar->VisibilityOff();
    s.track->Modified();
    return;
  }
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetName(info->name.c_str());
  scalars->SetNumberOfValues(static_cast<vtkIdType>(values.size()));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t i = 0; i < values.size(); ++i) {
    scalars->SetValue(static_cast<vtkIdType>(i), values[i]);
    if (std::isfinite(values[i])) {
      lo = std::min(lo, values[i]);
      hi = std::max(hi, values[i]);
    }
  }
  s.track->GetPointData()->SetScalars(scalars);
  s.track->Modified();
  s.track_mapper->ScalarVisibilityOn();
  if (lo <= hi) {
    s.range = {lo, hi};
    // A constant channel still needs a non-empty range for the lookup table.
    const double pad = hi > lo ? 0.0 : std::max(1e-9, std::abs(lo) * 1e-6);
    s.track_mapper->SetScalarRange(lo - pad, hi + pad);
    s.lut->SetTableRange(lo - pad, hi + pad);
  } else {
    s.track_mapper->SetScalarRange(0, 1);
    s.lut->SetTableRange(0, 1);
  }
  const QString title = tr("%1 (%2)").arg(QString::fromStdString(info->name),
                                                      QString::fromStdString(info->unit));
  s.colour_bar->SetTitle(title.toUtf8().constData());
  s.colour_bar->SetVisibility(lo <= hi);
}

void TrackMapView::resetCamera() {
  Scene& s = *scene_;
  s.fit_on_resize = true;
  vtkCamera* camera = renderer()->GetActiveCamera();
  // Without a track the view shows 100 m around the origin.
  double bounds[4] = {-50, 50, -50, 50};
  if (s.extent_m[0] <= s.extent_m[1]) std::copy(s.extent_m.begin(), s.extent_m.end(), bounds);
  const double width_m = std::max(bounds[1] - bounds[0], 1.0);
  const double height_m = std::max(bounds[3] - bounds[2], 1.0);
  const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.5;
  // Keep the track clear of the colour bar (right 13 % of the view) and of the scale bar.
  const double scale =
      std::max({height_m / (2 * 0.80), width_m / (2 * 0.78 * aspect), 5.0});
  const double view_width_m = 2 * scale * aspect;
  const double cx = 0.5 * (bounds[0] + bounds[1]) + 0.065 * view_width_m;
  const double cy = 0.5 * (bounds[2] + bounds[3]) - 0.02 * 2 * scale;
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(cx, cy, 0);
  camera->SetPosition(cx, cy, 1000);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(scale);
  renderer()->ResetCameraClippingRange(bounds[0], bounds[1], bounds[2], bounds[3], -10, 10);
  requestRender();
}

void TrackMapView::resizeGL(int w, int h) {
  VtkOpenGLWidget::resizeGL(w, h);
  if (scene_->fit_on_resize) {
    resetCamera();
    scene_->fit_on_resize = true;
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
  if (!scene_->log || !scene_->log->hasPosition()) return;
  const LocalProjection::EastNorth en = mapPointAt(event->position());
  const LocalProjection::LatLon ll = scene_->projection.toGeographic(en.east_m, en.north_m);
  emit cursorMoved(en.east_m, en.north_m, ll.lat_deg, ll.lon_deg);
}

void TrackMapView::leaveEvent(QEvent* event) {
  VtkOpenGLWidget::leaveEvent(event);
  emit cursorLeft();
}

void TrackMapView::updateScaleBar() {
  Scene& s = *scene_;
  const int* size_px = renderer()->GetSize();
  vtkCamera* camera = renderer()->GetActiveCamera();
  const bool visible = s.log && s.log->hasPosition() && size_px[0] > 0 && size_px[1] > 0;
  s.scale_bar_actor->SetVisibility(visible);
  s.scale_label->SetVisibility(visible);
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
