#include "map/TrackMapView.hpp"

#include <QMouseEvent>
#include <QtGlobal>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <vtkCellData.h>
#include <vtkColorTransferFunction.h>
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

#include "common/error.hpp"
#include "display/map_geometry.hpp"
#include "gridding/utm.hpp"
#include "io/log_channels.hpp"

namespace auvmag::widgets {

using display::MapPoint;
using display::percentileRange;
using display::pointsInside;
using geodesy::LocalProjection;
using io::ChannelInfo;
using io::channelValues;
using io::numericChannels;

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

// Moreland's cool-warm diverging map (blue - white - red): the grid and the crossovers are
// signed fields around a level, and it stays distinct from the track's viridis.
vtkSmartPointer<vtkLookupTable> makeCoolWarm() {
  vtkNew<vtkColorTransferFunction> ctf;
  ctf->SetColorSpaceToDiverging();
  ctf->AddRGBPoint(0.0, 0.230, 0.299, 0.754);
  ctf->AddRGBPoint(1.0, 0.706, 0.016, 0.150);
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  const int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    double rgb[3];
    ctf->GetColor(static_cast<double>(i) / (n - 1), rgb);
    lut->SetTableValue(i, rgb[0], rgb[1], rgb[2], 1.0);
  }
  lut->SetNanColor(0.55, 0.55, 0.58, 1.0);
  lut->Build();
  return lut;
}

const std::array<double, 3> kTargetColour{0.96, 0.30, 0.92};
const std::array<double, 3> kMarkerColour{1.00, 0.60, 0.05};
const std::array<double, 3> kOutline{0.05, 0.05, 0.07};

// A lookup-table range for [lo, hi]: a constant still needs a non-empty one.
void setTableRange(vtkLookupTable* lut, double lo, double hi) {
  if (!(lo <= hi)) {
    lut->SetTableRange(0, 1);
    return;
  }
  const double pad = hi > lo ? 0.0 : std::max(1e-9, std::abs(lo) * 1e-6);
  lut->SetTableRange(lo - pad, hi + pad);
}

std::array<double, 3> colourOf(vtkLookupTable* lut, double value) {
  double rgb[3];
  lut->GetColor(value, rgb);
  return {rgb[0], rgb[1], rgb[2]};
}

void styleColourBar(vtkScalarBarActor* bar, vtkLookupTable* lut) {
  bar->SetLookupTable(lut);
  bar->SetOrientationToVertical();
  bar->SetNumberOfLabels(5);
  bar->SetLabelFormat("%-.5g");
  bar->SetMaximumWidthInPixels(110);
  bar->SetBarRatio(0.25);
  bar->GetPositionCoordinate()->SetValue(0.87, 0.12);
  bar->SetWidth(0.11);
  bar->SetHeight(0.76);
  bar->UnconstrainedFontSizeOn();
  bar->SetVerticalTitleSeparation(10);
  bar->SetTextPad(4);
  for (vtkTextProperty* text : {bar->GetTitleTextProperty(), bar->GetLabelTextProperty()}) {
    text->SetColor(kForeground[0], kForeground[1], kForeground[2]);
    text->SetFontFamilyToArial();
    text->ShadowOff();
    text->ItalicOff();
    text->BoldOff();
  }
  bar->GetTitleTextProperty()->SetFontSize(15);
  bar->GetTitleTextProperty()->BoldOn();
  bar->GetLabelTextProperty()->SetFontSize(13);
  bar->VisibilityOff();
}

// A 2D overlay in display pixels drawn as a filled shape with a dark outline.
struct ScreenShape {
  vtkNew<vtkPolyData> fill;
  vtkNew<vtkPolyDataMapper2D> fill_mapper;
  vtkNew<vtkActor2D> fill_actor;
  vtkNew<vtkPolyData> outline;
  vtkNew<vtkPolyDataMapper2D> outline_mapper;
  vtkNew<vtkActor2D> outline_actor;

  void setUp(vtkRenderer* ren, const std::array<double, 3>& colour, float outline_width) {
    fill_mapper->SetInputData(fill);
    fill_actor->SetMapper(fill_mapper);
    fill_actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
    outline_mapper->SetInputData(outline);
    outline_actor->SetMapper(outline_mapper);
    outline_actor->GetProperty()->SetColor(kOutline[0], kOutline[1], kOutline[2]);
    outline_actor->GetProperty()->SetLineWidth(outline_width);
    ren->AddActor2D(fill_actor);
    ren->AddActor2D(outline_actor);
  }
  void setVisible(bool visible) {
    fill_actor->SetVisibility(visible);
    outline_actor->SetVisibility(visible);
  }
};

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

  /// Per-sample east/north (NaN without position), for the lasso.
  std::vector<double> sample_east_m, sample_north_m;
  /// The sample each drawn track point shows (the track is thinned for drawing).
  std::vector<std::uint32_t> drawn_samples;
  bool track_visible = true;

  struct ExtraChannel {
    QString name, unit;
    std::vector<double> values;
  };
  std::vector<ExtraChannel> extras;
  double saturation_low_pct = 0, saturation_high_pct = 100;

  std::shared_ptr<const gridding::Grid> grid;
  QString grid_field, grid_unit;
  std::array<double, 2> grid_range{kNaN, kNaN};
  std::array<double, 4> grid_extent_m{1, 0, 1, 0};
  vtkNew<vtkPolyData> grid_cells;
  vtkNew<vtkPolyDataMapper> grid_mapper;
  vtkNew<vtkActor> grid_actor;
  vtkSmartPointer<vtkLookupTable> grid_lut = makeCoolWarm();
  vtkNew<vtkScalarBarActor> grid_bar;

  std::vector<crossovers::Crossing> crossings;
  QString crossover_field;
  std::array<double, 2> crossover_range{kNaN, kNaN};
  vtkNew<vtkPolyData> crossover_points;
  vtkNew<vtkPolyDataMapper> crossover_mapper;
  vtkNew<vtkActor> crossover_actor;
  vtkNew<vtkPolyDataMapper> crossover_outline_mapper;
  vtkNew<vtkActor> crossover_outline_actor;
  vtkSmartPointer<vtkLookupTable> crossover_lut = makeCoolWarm();
  vtkNew<vtkScalarBarActor> crossover_bar;

  std::vector<io::Target> targets;
  ScreenShape target_symbols;
  std::vector<vtkSmartPointer<vtkTextActor>> target_labels;

  double marker_lat_deg = kNaN, marker_lon_deg = kNaN;
  ScreenShape marker;
  ScreenShape north_arrow;
  vtkNew<vtkTextActor> north_label;

  bool lasso_mode = false, lasso_active = false;
  std::vector<MapPoint> lasso;
  vtkNew<vtkPolyData> lasso_line;
  vtkNew<vtkPolyDataMapper> lasso_mapper;
  vtkNew<vtkActor> lasso_actor;

  vtkSmartPointer<vtkCamera> observed_camera;
  unsigned long camera_observer = 0;
  bool painting = false;

  /// Values of the named channel, extra channels first (empty if none has it).
  std::vector<double> valuesOf(const QString& name, QString* unit) const {
    for (const ExtraChannel& e : extras)
      if (e.name == name) {
        if (unit) *unit = e.unit;
        return e.values;
      }
    if (!log) return {};
    for (const ChannelInfo& c : channels)
      if (QString::fromStdString(c.name) == name) {
        if (unit) *unit = QString::fromStdString(c.unit);
        return channelValues(*log, c.name);
      }
    return {};
  }
  bool hasContent() const {
    return (log && log->hasPosition()) || grid || !crossings.empty() || !targets.empty();
  }
};

TrackMapView::TrackMapView(QWidget* parent) : VtkOpenGLWidget(parent), scene_(new Scene) {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  ren->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  ren->GetActiveCamera()->ParallelProjectionOn();

  // The grid lies under everything (z = -1) and is added first.
  s.grid_mapper->SetInputData(s.grid_cells);
  s.grid_mapper->SetLookupTable(s.grid_lut);
  s.grid_mapper->SetScalarModeToUseCellData();
  s.grid_mapper->UseLookupTableScalarRangeOn();
  s.grid_mapper->ScalarVisibilityOn();
  s.grid_actor->SetMapper(s.grid_mapper);
  s.grid_actor->GetProperty()->LightingOff();
  s.grid_actor->VisibilityOff();
  ren->AddActor(s.grid_actor);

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

  styleColourBar(s.colour_bar, s.lut);
  ren->AddActor2D(s.colour_bar);

  styleColourBar(s.grid_bar, s.grid_lut);
  ren->AddActor2D(s.grid_bar);

  // Crossovers at z = 2, over the track: a dark square behind a coloured one.
  s.crossover_outline_mapper->SetInputData(s.crossover_points);
  s.crossover_outline_mapper->ScalarVisibilityOff();
  s.crossover_outline_actor->SetMapper(s.crossover_outline_mapper);
  s.crossover_outline_actor->GetProperty()->SetColor(kOutline[0], kOutline[1], kOutline[2]);
  s.crossover_outline_actor->GetProperty()->LightingOff();
  s.crossover_outline_actor->SetPosition(0, 0, -0.1);
  s.crossover_mapper->SetInputData(s.crossover_points);
  s.crossover_mapper->SetLookupTable(s.crossover_lut);
  s.crossover_mapper->SetScalarModeToUsePointData();
  s.crossover_mapper->UseLookupTableScalarRangeOn();
  s.crossover_actor->SetMapper(s.crossover_mapper);
  s.crossover_actor->GetProperty()->LightingOff();
  ren->AddActor(s.crossover_outline_actor);
  ren->AddActor(s.crossover_actor);
  styleColourBar(s.crossover_bar, s.crossover_lut);
  ren->AddActor2D(s.crossover_bar);

  s.lasso_mapper->SetInputData(s.lasso_line);
  s.lasso_mapper->ScalarVisibilityOff();
  s.lasso_actor->SetMapper(s.lasso_mapper);
  s.lasso_actor->GetProperty()->SetColor(1.0, 0.92, 0.25);
  s.lasso_actor->GetProperty()->SetLineWidth(2.0f);
  s.lasso_actor->GetProperty()->LightingOff();
  s.lasso_actor->VisibilityOff();
  ren->AddActor(s.lasso_actor);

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
    static_cast<TrackMapView*>(self)->updateScreenOverlays();
  });
  ren->AddObserver(vtkCommand::StartEvent, before_render);
  observeCamera();

  rebuildTrack();
}

TrackMapView::~TrackMapView() {
  // The observers and the style's callbacks refer to this view; the renderer, interactor and
  // a camera shared with a linked view outlive this destructor.
  forgetCamera();
  renderer()->RemoveObservers(vtkCommand::StartEvent);
  interactor()->SetInteractorStyle(nullptr);
}

void TrackMapView::observeCamera() {
  Scene& s = *scene_;
  s.observed_camera = renderer()->GetActiveCamera();
  auto on_modified = vtkSmartPointer<vtkCallbackCommand>::New();
  on_modified->SetClientData(this);
  // A camera shared with a linked view changes under the other view's navigation too.
  on_modified->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    auto* view = static_cast<TrackMapView*>(self);
    if (!view->scene_->painting) view->requestRender();
  });
  s.camera_observer = s.observed_camera->AddObserver(vtkCommand::ModifiedEvent, on_modified);
}

void TrackMapView::forgetCamera() {
  Scene& s = *scene_;
  if (s.observed_camera) s.observed_camera->RemoveObserver(s.camera_observer);
  s.observed_camera = nullptr;
}

void TrackMapView::linkCamera(TrackMapView* other) {
  if (!other || other == this) return;
  other->forgetCamera();
  other->renderer()->SetActiveCamera(renderer()->GetActiveCamera());
  other->observeCamera();
  // The shared camera is this view's: a resize of the other must not refit it to its track.
  other->scene_->fit_on_resize = false;
  other->requestRender();
}

void TrackMapView::unlinkCamera() {
  auto own = vtkSmartPointer<vtkCamera>::New();
  own->DeepCopy(renderer()->GetActiveCamera());
  forgetCamera();
  renderer()->SetActiveCamera(own);
  observeCamera();
  requestRender();
}

void TrackMapView::paintGL() {
  scene_->painting = true;
  VtkOpenGLWidget::paintGL();
  scene_->painting = false;
}

QImage TrackMapView::renderImage() { return grabFramebuffer(); }

const std::shared_ptr<const io::DiveLog>& TrackMapView::log() const { return scene_->log; }
const LocalProjection& TrackMapView::projection() const { return scene_->projection; }
std::array<double, 3> TrackMapView::backgroundColour() { return kBackground; }
std::array<double, 2> TrackMapView::colourRange() const { return scene_->range; }
QString TrackMapView::colourChannel() const { return scene_->channel; }

QStringList TrackMapView::availableChannels() const {
  QStringList names;
  for (const ChannelInfo& c : scene_->channels) names << QString::fromStdString(c.name);
  for (const Scene::ExtraChannel& e : scene_->extras)
    if (!names.contains(e.name)) names << e.name;
  return names;
}

void TrackMapView::setExtraChannel(const QString& name, const QString& unit,
                                   std::vector<double> values_per_sample) {
  Scene& s = *scene_;
  if (!s.log || values_per_sample.size() != s.log->size())
    throw Error("extra channel '" + name.toStdString() + "' has " +
                std::to_string(values_per_sample.size()) + " values for a log of " +
                std::to_string(s.log ? s.log->size() : 0) + " samples");
  auto same = [&](const Scene::ExtraChannel& e) { return e.name == name; };
  s.extras.erase(std::remove_if(s.extras.begin(), s.extras.end(), same), s.extras.end());
  s.extras.push_back({name, unit, std::move(values_per_sample)});
  if (name == s.channel) {
    recolour();
    requestRender();
  }
}

void TrackMapView::removeExtraChannels() {
  Scene& s = *scene_;
  s.extras.clear();
  const QStringList names = availableChannels();
  if (names.contains(s.channel)) {
    recolour();
    requestRender();
    return;
  }
  s.channel = names.contains(QStringLiteral("depth"))
                  ? QStringLiteral("depth")
                  : (names.isEmpty() ? QString() : names.front());
  recolour();
  requestRender();
  emit colourChannelChanged(s.channel);
}

void TrackMapView::setSaturationPercentiles(double low_pct, double high_pct) {
  if (!(0 <= low_pct && low_pct <= high_pct && high_pct <= 100))
    throw std::invalid_argument("saturation percentiles must satisfy 0 <= low <= high <= 100");
  scene_->saturation_low_pct = low_pct;
  scene_->saturation_high_pct = high_pct;
  recolour();
  updateGridRange();
  rebuildCrossovers();
  requestRender();
}

std::array<double, 2> TrackMapView::saturationPercentiles() const {
  return {scene_->saturation_low_pct, scene_->saturation_high_pct};
}

std::array<double, 3> TrackMapView::trackColourOf(double value) const {
  return colourOf(scene_->lut, value);
}

void TrackMapView::setLog(std::shared_ptr<const io::DiveLog> log) {
  Scene& s = *scene_;
  s.log = std::move(log);
  s.extras.clear();
  s.lasso.clear();
  s.channels = s.log ? numericChannels(*s.log) : std::vector<ChannelInfo>{};
  const QStringList names = availableChannels();
  QString channel = s.channel;
  if (!names.contains(channel))
    channel = names.contains(QStringLiteral("depth")) ? QStringLiteral("depth")
                                                      : (names.isEmpty() ? QString() : names.front());
  const bool channel_changed = channel != s.channel;
  s.channel = channel;
  rebuildTrack();
  // The projection may have moved with the new log.
  rebuildGrid();
  rebuildCrossovers();
  rebuildTargets();
  rebuildLasso();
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
  // Float positions: local metres within a few kilometres need no more than 0.1 mm.
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto end_points = vtkSmartPointer<vtkPoints>::New();
  auto end_verts = vtkSmartPointer<vtkCellArray>::New();
  auto end_colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  end_colours->SetNumberOfComponents(3);

  const io::DiveLog* log = s.log.get();
  s.extent_m = {1, 0, 1, 0};
  s.sample_east_m.clear();
  s.sample_north_m.clear();
  const bool has_track = log && log->hasPosition();
  if (!has_track && s.grid) {
    const gridding::Grid& g = *s.grid;
    double lat, lon;
    gridding::fromUtm({g.utm_zone, g.northern}, g.west_m + 0.5 * g.cols * g.cell_m,
                      g.north_m - 0.5 * g.rows * g.cell_m, lat, lon);
    s.projection = {lat, lon};
  }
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
    s.projection.toLocal(log->lat_deg, log->lon_deg, s.sample_east_m, s.sample_north_m);

    s.extent_m = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t i = 0; i < log->size(); ++i) {
      const LocalProjection::EastNorth en{s.sample_east_m[i], s.sample_north_m[i]};
      if (!std::isfinite(en.east_m)) continue;
      s.extent_m = {std::min(s.extent_m[0], en.east_m), std::max(s.extent_m[1], en.east_m),
                    std::min(s.extent_m[2], en.north_m), std::max(s.extent_m[3], en.north_m)};
    }
    // A drawn point at most every 1/2000 of the track's extent: a day-long dive has ~10^6
    // samples 0.15 m apart, far more than a screen shows, and each drawn segment costs the GL
    // (software rasterisers bin every one). Run ends are always kept, and a sample without a
    // position breaks the line instead of joining across the gap.
    const double spacing_m =
        std::hypot(s.extent_m[1] - s.extent_m[0], s.extent_m[3] - s.extent_m[2]) / 2000.0;
    s.drawn_samples.clear();
    std::vector<vtkIdType> run;
    auto flush = [&] {
      if (run.size() >= 2) lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
      run.clear();
    };
    vtkIdType first = -1, last = -1;
    double kept_e = kNaN, kept_n = kNaN;
    for (std::size_t i = 0; i < log->size(); ++i) {
      const double e = s.sample_east_m[i], n = s.sample_north_m[i];
      if (!std::isfinite(e)) {
        flush();
        continue;
      }
      const bool run_end = i + 1 == log->size() || !std::isfinite(s.sample_east_m[i + 1]);
      if (!run.empty() && !run_end && std::hypot(e - kept_e, n - kept_n) < spacing_m) continue;
      const vtkIdType id = points->InsertNextPoint(e, n, 0);
      s.drawn_samples.push_back(static_cast<std::uint32_t>(i));
      kept_e = e;
      kept_n = n;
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
  s.empty_label->SetVisibility(!s.hasContent());
  if (log && !has_track)
    s.empty_label->SetInput(tr("This log has no positions (lat, lon): no track to show")
                                .toUtf8().constData());
  recolour();
}

void TrackMapView::recolour() {
  Scene& s = *scene_;
  s.range = {kNaN, kNaN};
  std::vector<double> values;
  QString unit;
  if (s.log && s.log->hasPosition()) values = s.valuesOf(s.channel, &unit);
  if (values.empty()) {
    s.track->GetPointData()->SetScalars(nullptr);
    s.track_mapper->ScalarVisibilityOff();
    s.track_actor->GetProperty()->SetColor(kForeground[0], kForeground[1], kForeground[2]);
    s.track->Modified();
    layoutColourBars();
    return;
  }
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetName(s.channel.toUtf8().constData());
  scalars->SetNumberOfValues(static_cast<vtkIdType>(s.drawn_samples.size()));
  for (std::size_t k = 0; k < s.drawn_samples.size(); ++k)
    scalars->SetValue(static_cast<vtkIdType>(k), values[s.drawn_samples[k]]);
  s.track->GetPointData()->SetScalars(scalars);
  s.track->Modified();
  s.track_mapper->ScalarVisibilityOn();
  s.range = percentileRange(values, s.saturation_low_pct, s.saturation_high_pct);
  setTableRange(s.lut, s.range[0], s.range[1]);
  s.track_mapper->SetScalarRange(s.lut->GetTableRange());
  const QString title = unit.isEmpty() ? s.channel : tr("%1 (%2)").arg(s.channel, unit);
  s.colour_bar->SetTitle(title.toUtf8().constData());
  layoutColourBars();
}

void TrackMapView::layoutColourBars() {
  Scene& s = *scene_;
  const bool track_bar = s.track_visible && s.range[0] <= s.range[1];
  const bool grid_bar = s.grid && s.grid_range[0] <= s.grid_range[1];
  const bool crossover_bar = !s.crossings.empty() && s.crossover_range[0] <= s.crossover_range[1];
  std::vector<vtkScalarBarActor*> shown;
  for (auto [bar, visible] : {std::pair{s.colour_bar.Get(), track_bar},
                              std::pair{s.grid_bar.Get(), grid_bar},
                              std::pair{s.crossover_bar.Get(), crossover_bar}}) {
    bar->SetVisibility(visible);
    if (visible) shown.push_back(bar);
  }
  // The bars share the right-hand column (12 … 88 % of the height), top to bottom.
  const double top = 0.88, column = 0.76, gap = shown.size() > 1 ? 0.03 : 0.0;
  const double slot = column / std::max<std::size_t>(1, shown.size());
  for (std::size_t k = 0; k < shown.size(); ++k) {
    shown[k]->GetPositionCoordinate()->SetValue(0.87, top - (k + 1) * slot);
    shown[k]->SetHeight(slot - gap);
  }
}

void TrackMapView::setTrackVisible(bool visible) {
  Scene& s = *scene_;
  s.track_visible = visible;
  for (vtkActor* a : {s.track_actor.Get(), s.halo_actor.Get(), s.ends_actor.Get()})
    a->SetVisibility(visible);
  layoutColourBars();
  requestRender();
}

bool TrackMapView::isTrackVisible() const { return scene_->track_visible; }

void TrackMapView::setGrid(std::shared_ptr<const gridding::Grid> grid, const QString& field,
                           const QString& unit) {
  Scene& s = *scene_;
  s.grid = std::move(grid);
  s.grid_field = field;
  s.grid_unit = unit;
  if (!(s.log && s.log->hasPosition())) {
    // The projection follows the grid: everything placed through it moves.
    rebuildTrack();
    rebuildCrossovers();
    rebuildTargets();
    rebuildLasso();
  }
  rebuildGrid();
  s.empty_label->SetVisibility(!s.hasContent());
  if (s.fit_on_resize) resetCamera();
  requestRender();
}

const std::shared_ptr<const gridding::Grid>& TrackMapView::grid() const { return scene_->grid; }
std::array<double, 2> TrackMapView::gridColourRange() const { return scene_->grid_range; }
std::array<double, 3> TrackMapView::gridColourOf(double value) const {
  return colourOf(scene_->grid_lut, value);
}

void TrackMapView::rebuildGrid() {
  Scene& s = *scene_;
  s.grid_extent_m = {1, 0, 1, 0};
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  const gridding::Grid* g = s.grid.get();
  if (g && g->cols > 0 && g->rows > 0 &&
      g->values.size() == static_cast<std::size_t>(g->cols) * static_cast<std::size_t>(g->rows)) {
    // Cell corners go UTM -> lat/lon -> the map's projection, so the cells land where the map's
    // own positions are, whatever the two projections' difference in scale and rotation. Only
    // every kStep-th corner is projected exactly and the others interpolated bilinearly: over
    // kStep cells the composed map departs from bilinear by about (kStep cell)^2 / (8 R), under
    // a millimetre for cells below 100 m, and the exact projection dominates the cost.
    constexpr int kStep = 8;
    const gridding::UtmZone zone{g->utm_zone, g->northern};
    const int nx = g->cols + 1, ny = g->rows + 1;
    auto exact = [&](int c, int r) {
      double lat, lon;
      gridding::fromUtm(zone, g->west_m + c * g->cell_m, g->north_m - r * g->cell_m, lat, lon);
      return s.projection.toLocal(lat, lon);
    };
    // The lattice of exactly projected corners: columns/rows 0, kStep, 2 kStep, … and the last.
    std::vector<int> lattice_c, lattice_r;
    for (int c = 0; c < nx; c += kStep) lattice_c.push_back(c);
    if (lattice_c.back() != nx - 1) lattice_c.push_back(nx - 1);
    for (int r = 0; r < ny; r += kStep) lattice_r.push_back(r);
    if (lattice_r.back() != ny - 1) lattice_r.push_back(ny - 1);
    std::vector<LocalProjection::EastNorth> node(lattice_c.size() * lattice_r.size());
    for (std::size_t j = 0; j < lattice_r.size(); ++j)
      for (std::size_t i = 0; i < lattice_c.size(); ++i)
        node[j * lattice_c.size() + i] = exact(lattice_c[i], lattice_r[j]);
    points->SetNumberOfPoints(static_cast<vtkIdType>(nx) * ny);
    s.grid_extent_m = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (int r = 0; r < ny; ++r)
      for (int c = 0; c < nx; ++c) {
        const std::size_t i = std::min<std::size_t>(c / kStep, lattice_c.size() - 2);
        const std::size_t j = std::min<std::size_t>(r / kStep, lattice_r.size() - 2);
        const std::size_t i1 = std::min(i + 1, lattice_c.size() - 1);
        const std::size_t j1 = std::min(j + 1, lattice_r.size() - 1);
        const double u = i1 == i ? 0.0
                                 : static_cast<double>(c - lattice_c[i]) / (lattice_c[i1] - lattice_c[i]);
        const double v = j1 == j ? 0.0
                                 : static_cast<double>(r - lattice_r[j]) / (lattice_r[j1] - lattice_r[j]);
        const std::size_t w = lattice_c.size();
        const auto& a = node[j * w + i];
        const auto& b = node[j * w + i1];
        const auto& d = node[j1 * w + i];
        const auto& e = node[j1 * w + i1];
        const LocalProjection::EastNorth en{
            (1 - v) * ((1 - u) * a.east_m + u * b.east_m) + v * ((1 - u) * d.east_m + u * e.east_m),
            (1 - v) * ((1 - u) * a.north_m + u * b.north_m) + v * ((1 - u) * d.north_m + u * e.north_m)};
        points->SetPoint(static_cast<vtkIdType>(r) * nx + c, en.east_m, en.north_m, -1);
        s.grid_extent_m = {std::min(s.grid_extent_m[0], en.east_m),
                           std::max(s.grid_extent_m[1], en.east_m),
                           std::min(s.grid_extent_m[2], en.north_m),
                           std::max(s.grid_extent_m[3], en.north_m)};
      }
    // NaN cells get no quad, so the map shows through them.
    for (int r = 0; r < g->rows; ++r)
      for (int c = 0; c < g->cols; ++c) {
        const double v = g->at(c, r);
        if (!std::isfinite(v)) continue;
        const vtkIdType a = static_cast<vtkIdType>(r) * nx + c;
        const vtkIdType ids[4] = {a, a + 1, a + nx + 1, a + nx};
        quads->InsertNextCell(4, ids);
        scalars->InsertNextValue(v);
      }
  }
  s.grid_cells->SetPoints(points);
  s.grid_cells->SetPolys(quads);
  s.grid_cells->GetCellData()->SetScalars(scalars);
  s.grid_cells->Modified();
  s.grid_actor->SetVisibility(quads->GetNumberOfCells() > 0);
  updateGridRange();
}

// The colour range alone: a new saturation must not re-project every cell corner.
void TrackMapView::updateGridRange() {
  Scene& s = *scene_;
  s.grid_range = {kNaN, kNaN};
  if (s.grid_actor->GetVisibility())
    s.grid_range = percentileRange(s.grid->values, s.saturation_low_pct, s.saturation_high_pct);
  setTableRange(s.grid_lut, s.grid_range[0], s.grid_range[1]);
  const QString title = s.grid_unit.isEmpty() ? s.grid_field
                                              : tr("%1 (%2)").arg(s.grid_field, s.grid_unit);
  s.grid_bar->SetTitle(title.toUtf8().constData());
  layoutColourBars();
}

void TrackMapView::setCrossovers(const crossovers::CrossoverResult& result) {
  scene_->crossings = result.crossings;
  scene_->crossover_field = QString::fromStdString(result.field);
  rebuildCrossovers();
  scene_->empty_label->SetVisibility(!scene_->hasContent());
  requestRender();
}

void TrackMapView::clearCrossovers() {
  scene_->crossings.clear();
  rebuildCrossovers();
  scene_->empty_label->SetVisibility(!scene_->hasContent());
  requestRender();
}

std::array<double, 2> TrackMapView::crossoverColourRange() const { return scene_->crossover_range; }
std::array<double, 3> TrackMapView::crossoverColourOf(double difference) const {
  return colourOf(scene_->crossover_lut, difference);
}

void TrackMapView::rebuildCrossovers() {
  Scene& s = *scene_;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto differences = vtkSmartPointer<vtkDoubleArray>::New();
  std::vector<double> all;
  for (const crossovers::Crossing& c : s.crossings) {
    all.push_back(c.difference());
    const auto en = s.projection.toLocal(c.lat_deg, c.lon_deg);
    const vtkIdType id = points->InsertNextPoint(en.east_m, en.north_m, 2);
    verts->InsertNextCell(1, &id);
    differences->InsertNextValue(c.difference());
  }
  const auto range = percentileRange(all, s.saturation_low_pct, s.saturation_high_pct);
  // Symmetric, so that white is "no difference" and the sign reads as red or blue.
  const double half = std::max(std::abs(range[0]), std::abs(range[1]));
  s.crossover_range = std::isfinite(half) ? std::array<double, 2>{-half, half}
                                          : std::array<double, 2>{kNaN, kNaN};
  setTableRange(s.crossover_lut, s.crossover_range[0], s.crossover_range[1]);
  s.crossover_points->SetPoints(points);
  s.crossover_points->SetVerts(verts);
  s.crossover_points->GetPointData()->SetScalars(differences);
  s.crossover_points->Modified();
  const double dpr = devicePixelRatioF();
  s.crossover_actor->GetProperty()->SetPointSize(static_cast<float>(10 * dpr));
  s.crossover_outline_actor->GetProperty()->SetPointSize(static_cast<float>(14 * dpr));
  const bool visible = !s.crossings.empty();
  s.crossover_actor->SetVisibility(visible);
  s.crossover_outline_actor->SetVisibility(visible);
  s.crossover_bar->SetTitle(
      tr("Δ%1 (nT)").arg(s.crossover_field).toUtf8().constData());
  layoutColourBars();
}

void TrackMapView::setTargets(std::vector<io::Target> targets) {
  scene_->targets = std::move(targets);
  rebuildTargets();
  scene_->empty_label->SetVisibility(!scene_->hasContent());
  requestRender();
}

const std::vector<io::Target>& TrackMapView::targets() const { return scene_->targets; }
std::array<double, 3> TrackMapView::targetColour() { return kTargetColour; }
std::array<double, 3> TrackMapView::markerColour() { return kMarkerColour; }

void TrackMapView::rebuildTargets() {
  Scene& s = *scene_;
  for (vtkTextActor* label : s.target_labels) renderer()->RemoveActor2D(label);
  s.target_labels.clear();
  for (const io::Target& t : s.targets) {
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(t.name.c_str());
    vtkTextProperty* text = label->GetTextProperty();
    text->SetColor(kForeground[0], kForeground[1], kForeground[2]);
    text->SetFontFamilyToArial();
    text->BoldOn();
    text->ShadowOn();
    text->SetVerticalJustificationToCentered();
    renderer()->AddActor2D(label);
    s.target_labels.push_back(label);
  }
}

void TrackMapView::setMarker(double lat_deg, double lon_deg) {
  scene_->marker_lat_deg = lat_deg;
  scene_->marker_lon_deg = lon_deg;
  requestRender();
}

void TrackMapView::centreOn(double lat_deg, double lon_deg) {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg)) return;
  const auto en = scene_->projection.toLocal(lat_deg, lon_deg);
  scene_->fit_on_resize = false;
  vtkCamera* camera = renderer()->GetActiveCamera();
  double position[3];
  camera->GetPosition(position);
  camera->SetFocalPoint(en.east_m, en.north_m, 0);
  camera->SetPosition(en.east_m, en.north_m, position[2]);
  renderer()->ResetCameraClippingRange();
  requestRender();
}

QString TrackMapView::coordinateText(double lat_deg, double lon_deg) {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg)) return {};
  const QString geographic =
      tr("%1, %2").arg(lat_deg, 0, 'f', 6).arg(lon_deg, 0, 'f', 6);
  try {
    const gridding::UtmZone zone = gridding::utmZoneAt(lat_deg, lon_deg);
    double east_m, north_m;
    gridding::toUtm(zone, lat_deg, lon_deg, east_m, north_m);
    return tr("%1  |  UTM %2%3 %4 E %5 N")
        .arg(geographic)
        .arg(zone.zone)
        .arg(zone.northern ? tr("N") : tr("S"))
        .arg(east_m, 0, 'f', 1)
        .arg(north_m, 0, 'f', 1);
  } catch (const Error&) {
    return geographic;  // polar (UPS) latitudes have no UTM zone
  }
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
    emit lassoSelected(pointsInside(s.lasso, s.sample_east_m, s.sample_north_m));
    return;
  }
  VtkOpenGLWidget::mouseReleaseEvent(event);
}

void TrackMapView::resetCamera() {
  Scene& s = *scene_;
  s.fit_on_resize = true;
  vtkCamera* camera = renderer()->GetActiveCamera();
  // Without a track the view shows 100 m around the origin.
  double bounds[4] = {-50, 50, -50, 50};
  if (s.extent_m[0] <= s.extent_m[1]) std::copy(s.extent_m.begin(), s.extent_m.end(), bounds);
  if (s.grid_extent_m[0] <= s.grid_extent_m[1]) {
    const bool track = s.extent_m[0] <= s.extent_m[1];
    bounds[0] = track ? std::min(bounds[0], s.grid_extent_m[0]) : s.grid_extent_m[0];
    bounds[1] = track ? std::max(bounds[1], s.grid_extent_m[1]) : s.grid_extent_m[1];
    bounds[2] = track ? std::min(bounds[2], s.grid_extent_m[2]) : s.grid_extent_m[2];
    bounds[3] = track ? std::max(bounds[3], s.grid_extent_m[3]) : s.grid_extent_m[3];
  }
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

void TrackMapView::updateSymbols(bool visible) {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  const int* size_px = ren->GetSize();
  const double dpr = devicePixelRatioF();
  auto toDisplay = [&](double lat_deg, double lon_deg) {
    const auto en = s.projection.toLocal(lat_deg, lon_deg);
    ren->SetWorldPoint(en.east_m, en.north_m, 0, 1);
    ren->WorldToDisplay();
    double d[3];
    ren->GetDisplayPoint(d);
    return std::array<double, 2>{d[0], d[1]};
  };
  auto polygon = [](vtkPoints* points, vtkCellArray* fill, vtkCellArray* outline,
                    std::initializer_list<std::array<double, 2>> corners) {
    std::vector<vtkIdType> ids;
    for (const auto& c : corners) ids.push_back(points->InsertNextPoint(c[0], c[1], 0));
    fill->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    ids.push_back(ids.front());
    outline->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  };

  // North arrow, top right: the map's north is always up (the camera never rolls).
  {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto fill = vtkSmartPointer<vtkCellArray>::New();
    auto outline = vtkSmartPointer<vtkCellArray>::New();
    const double x = size_px[0] - 36 * dpr, tip = size_px[1] - 30 * dpr;
    const double base = tip - 32 * dpr, half = 9 * dpr, notch = base + 9 * dpr;
    polygon(points, fill, outline, {{x, tip}, {x - half, base}, {x, notch}, {x + half, base}});
    for (vtkPolyData* data : {s.north_arrow.fill.Get(), s.north_arrow.outline.Get()})
      data->SetPoints(points);
    s.north_arrow.fill->SetPolys(fill);
    s.north_arrow.outline->SetLines(outline);
    s.north_arrow.fill->Modified();
    s.north_arrow.outline->Modified();
    s.north_arrow.setVisible(visible);
    s.north_label->SetVisibility(visible);
    s.north_label->GetTextProperty()->SetFontSize(static_cast<int>(15 * dpr));
    s.north_label->SetDisplayPosition(static_cast<int>(x), static_cast<int>(tip + 3 * dpr));
  }

  // Targets: a triangle on the position, the name to its right.
  {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto fill = vtkSmartPointer<vtkCellArray>::New();
    auto outline = vtkSmartPointer<vtkCellArray>::New();
    const double r = 8 * dpr;
    for (std::size_t i = 0; i < s.targets.size(); ++i) {
      const auto p = toDisplay(s.targets[i].lat_deg, s.targets[i].lon_deg);
      polygon(points, fill, outline,
              {{p[0], p[1] + r}, {p[0] - 0.87 * r, p[1] - 0.5 * r}, {p[0] + 0.87 * r, p[1] - 0.5 * r}});
      vtkTextActor* label = s.target_labels[i];
      label->GetTextProperty()->SetFontSize(static_cast<int>(13 * dpr));
      label->SetDisplayPosition(static_cast<int>(p[0] + r + 3 * dpr), static_cast<int>(p[1]));
    }
    for (vtkPolyData* data : {s.target_symbols.fill.Get(), s.target_symbols.outline.Get()})
      data->SetPoints(points);
    s.target_symbols.fill->SetPolys(fill);
    s.target_symbols.outline->SetLines(outline);
    s.target_symbols.fill->Modified();
    s.target_symbols.outline->Modified();
    s.target_symbols.setVisible(!s.targets.empty());
  }

  // The marker: a cross with a dark outline around an open centre, so the track under it
  // stays visible.
  {
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto fill = vtkSmartPointer<vtkCellArray>::New();
    auto outline = vtkSmartPointer<vtkCellArray>::New();
    const bool shown = std::isfinite(s.marker_lat_deg) && std::isfinite(s.marker_lon_deg);
    if (shown) {
      const auto p = toDisplay(s.marker_lat_deg, s.marker_lon_deg);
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
    for (vtkPolyData* data : {s.marker.fill.Get(), s.marker.outline.Get()})
      data->SetPoints(points);
    s.marker.fill->SetPolys(fill);
    s.marker.outline->SetLines(outline);
    s.marker.fill->Modified();
    s.marker.outline->Modified();
    s.marker.setVisible(shown);
  }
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
