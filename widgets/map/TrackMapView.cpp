#include "map/TrackMapView.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkRenderWindowInteractor.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/error.hpp"
#include "gridding/utm.hpp"
#include "map/TrackMapScene.hpp"

namespace auvmag::widgets {

TrackMapView::TrackMapView(QWidget* parent) : VtkOpenGLWidget(parent), scene_(new Scene) {
  vtkRenderer* ren = renderer();
  ren->SetBackground(kBackground[0], kBackground[1], kBackground[2]);
  ren->GetActiveCamera()->ParallelProjectionOn();

  addWorldActors();
  addDiveActors();
  addLegend();
  addScreenActors();
  installInteractorStyle();

  // The scale bar follows the zoom: recompute it just before each frame.
  auto before_render = vtkSmartPointer<vtkCallbackCommand>::New();
  before_render->SetClientData(this);
  before_render->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
    static_cast<TrackMapView*>(self)->updateScreenOverlays();
  });
  ren->AddObserver(vtkCommand::StartEvent, before_render);
  observeCamera();

  rebuildTrack();
  applyLayerStyles();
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

QImage TrackMapView::renderImage() {
  QImage image = grabFramebuffer();
  scene_->legend->paintOver(image);
  return image;
}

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
  setExtraChannel(name, unit,
                  std::make_shared<const std::vector<double>>(std::move(values_per_sample)));
}

void TrackMapView::setExtraChannel(const QString& name, const QString& unit,
                                   std::shared_ptr<const std::vector<double>> values_per_sample) {
  Scene& s = *scene_;
  const std::size_t n = values_per_sample ? values_per_sample->size() : 0;
  if (!s.log || n != s.log->size())
    throw Error("extra channel '" + name.toStdString() + "' has " + std::to_string(n) +
                " values for a log of " + std::to_string(s.log ? s.log->size() : 0) + " samples");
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
  return scene_->track_scale.colour(value);
}

void TrackMapView::setLog(std::shared_ptr<const io::DiveLog> log) {
  Scene& s = *scene_;
  s.log = std::move(log);
  s.extras.clear();
  s.lasso.clear();
  s.mask_polygons_deg.clear();
  s.masked_samples.clear();
  s.spike_samples.clear();
  s.channels = s.log ? numericChannels(*s.log) : std::vector<ChannelInfo>{};
  const QStringList names = availableChannels();
  QString channel = s.channel;
  if (!names.contains(channel))
    channel = names.contains(QStringLiteral("depth"))
                  ? QStringLiteral("depth")
                  : (names.isEmpty() ? QString() : names.front());
  const bool channel_changed = channel != s.channel;
  s.channel = channel;
  rebuildTrack();
  // The projection may have moved with the new log.
  rebuildDiveTracks();
  rebuildGrid();
  rebuildCrossovers();
  rebuildTargets();
  rebuildLasso();
  rebuildCleaning();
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
    rebuildCleaning();
    rebuildDiveTracks();
  }
  rebuildGrid();
  s.empty_label->SetVisibility(!s.hasContent());
  if (s.fit_on_resize) resetCamera();
  requestRender();
}

const std::shared_ptr<const gridding::Grid>& TrackMapView::grid() const { return scene_->grid; }
std::array<double, 2> TrackMapView::gridColourRange() const { return scene_->grid_range; }
std::array<double, 3> TrackMapView::gridColourOf(double value) const {
  return scene_->grid_scale.colour(value);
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
  return scene_->crossover_scale.colour(difference);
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

void TrackMapView::zoomTo(double lat_deg, double lon_deg, double height_m) {
  centreOn(lat_deg, lon_deg);
  vtkCamera* camera = renderer()->GetActiveCamera();
  if (camera->GetParallelScale() > height_m / 2) camera->SetParallelScale(height_m / 2);
  requestRender();
}

QString TrackMapView::coordinateText(double lat_deg, double lon_deg) {
  if (!std::isfinite(lat_deg) || !std::isfinite(lon_deg)) return {};
  const QString geographic = tr("%1, %2").arg(lat_deg, 0, 'f', 6).arg(lon_deg, 0, 'f', 6);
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

void TrackMapView::resetCamera() {
  Scene& s = *scene_;
  s.fit_on_resize = true;
  // Without a track the view shows the campaign's dives, or 100 m around the origin.
  std::array<double, 4> bounds{-50, 50, -50, 50};
  if (s.extent_m[0] <= s.extent_m[1])
    bounds = s.extent_m;
  else if (s.dives_extent_m[0] <= s.dives_extent_m[1])
    bounds = s.dives_extent_m;
  if (s.grid_extent_m[0] <= s.grid_extent_m[1]) {
    const bool track = s.extent_m[0] <= s.extent_m[1] || s.dives_extent_m[0] <= s.dives_extent_m[1];
    bounds[0] = track ? std::min(bounds[0], s.grid_extent_m[0]) : s.grid_extent_m[0];
    bounds[1] = track ? std::max(bounds[1], s.grid_extent_m[1]) : s.grid_extent_m[1];
    bounds[2] = track ? std::min(bounds[2], s.grid_extent_m[2]) : s.grid_extent_m[2];
    bounds[3] = track ? std::max(bounds[3], s.grid_extent_m[3]) : s.grid_extent_m[3];
  }
  fitCamera(bounds);
}

void TrackMapView::fitCamera(std::array<double, 4> bounds) {
  vtkCamera* camera = renderer()->GetActiveCamera();
  const double width_m = std::max(bounds[1] - bounds[0], 1.0);
  const double height_m = std::max(bounds[3] - bounds[2], 1.0);
  // The data's viewport excludes the legend column.
  const double* viewport = renderer()->GetViewport();
  const double data_width = width() * (viewport[2] - viewport[0]);
  const double aspect = height() > 0 && data_width > 0 ? data_width / height() : 1.5;
  // Keep the track clear of the scale bar and the north arrow.
  const double scale = std::max({height_m / (2 * 0.80), width_m / (2 * 0.88 * aspect), 5.0});
  const double cx = 0.5 * (bounds[0] + bounds[1]);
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
  updateLegend();
  if (scene_->fit_on_resize) {
    resetCamera();
    scene_->fit_on_resize = true;
  }
}

}  // namespace auvmag::widgets
