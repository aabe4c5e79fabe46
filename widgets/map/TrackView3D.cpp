#include "map/TrackView3D.hpp"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCubeAxesActor.h>
#include <vtkDoubleArray.h>
#include <vtkLookupTable.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "map/MapColourBars.hpp"
#include "map/MapLegend.hpp"

namespace auvmag::widgets {

using geodesy::LocalProjection;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::array<double, 3> kBackground{0.13, 0.15, 0.18};
const std::array<double, 3> kForeground{0.92, 0.93, 0.95};

// The track and seabed lines of a dive in scene coordinates, and the true heights they span.
struct TrackGeometry {
  TrackGeometry() {
    track_points->SetDataTypeToDouble();
    seabed_points->SetDataTypeToDouble();
  }
  vtkSmartPointer<vtkPoints> track_points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkCellArray> track_lines = vtkSmartPointer<vtkCellArray>::New();
  std::vector<std::size_t> samples;  ///< the log sample of each track point
  vtkSmartPointer<vtkPoints> seabed_points = vtkSmartPointer<vtkPoints>::New();
  vtkSmartPointer<vtkCellArray> seabed_lines = vtkSmartPointer<vtkCellArray>::New();
  double z_min_m = std::numeric_limits<double>::infinity(), z_max_m = -z_min_m;
};

/// Centred on the middle of the log's positions; nothing without a position.
std::optional<LocalProjection> centredProjection(const io::DiveLog& log) {
  double lat_min = std::numeric_limits<double>::infinity(), lat_max = -lat_min;
  double lon_min = lat_min, lon_max = -lat_min;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (!std::isfinite(log.lat_deg[i]) || !std::isfinite(log.lon_deg[i])) continue;
    lat_min = std::min(lat_min, log.lat_deg[i]);
    lat_max = std::max(lat_max, log.lat_deg[i]);
    lon_min = std::min(lon_min, log.lon_deg[i]);
    lon_max = std::max(lon_max, log.lon_deg[i]);
  }
  if (lat_min <= lat_max)
    return LocalProjection{0.5 * (lat_min + lat_max), 0.5 * (lon_min + lon_max)};
  return std::nullopt;
}

/// The log (with position and depth) as lines; `points` gets each sample's scene point (NaN
/// without position or depth).
TrackGeometry trackGeometry(const io::DiveLog& log, const LocalProjection& projection,
                            double exaggeration, std::vector<std::array<double, 3>>& points) {
  TrackGeometry g;
  const bool has_altitude = log.altitude_m.size() == log.size();
  std::vector<vtkIdType> track_run, seabed_run;
  // A sample without position, depth (or altitude, for the seabed) breaks its line.
  auto flush = [](std::vector<vtkIdType>& run, vtkCellArray* lines) {
    if (run.size() >= 2) lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
    run.clear();
  };
  points.assign(log.size(), {kNaN, kNaN, kNaN});
  std::vector<double> east_m, north_m;
  projection.toLocal(log.lat_deg, log.lon_deg, east_m, north_m);
  for (std::size_t i = 0; i < log.size(); ++i) {
    const double lat = log.lat_deg[i], lon = log.lon_deg[i], depth = log.depth_m[i];
    if (!std::isfinite(lat) || !std::isfinite(lon) || !std::isfinite(depth)) {
      flush(track_run, g.track_lines);
      flush(seabed_run, g.seabed_lines);
      continue;
    }
    points[i] = {east_m[i], north_m[i], -depth * exaggeration};
    track_run.push_back(g.track_points->InsertNextPoint(points[i].data()));
    g.samples.push_back(i);
    g.z_min_m = std::min(g.z_min_m, -depth);
    g.z_max_m = std::max(g.z_max_m, -depth);
    const double altitude = has_altitude ? log.altitude_m[i] : kNaN;
    if (std::isfinite(altitude)) {
      const double bottom = -(depth + altitude);
      seabed_run.push_back(
          g.seabed_points->InsertNextPoint(east_m[i], north_m[i], bottom * exaggeration));
      g.z_min_m = std::min(g.z_min_m, bottom);
    } else {
      flush(seabed_run, g.seabed_lines);
    }
  }
  flush(track_run, g.track_lines);
  flush(seabed_run, g.seabed_lines);
  return g;
}

/// The axes box around the track (and the seabed, if any); the box is exaggerated, the labels
/// are not: the z axis reads true heights.
void fitAxes(vtkCubeAxesActor* axes, vtkPolyData* track, vtkPolyData* seabed, double z_min_m,
             double z_max_m) {
  double bounds[6];
  track->GetBounds(bounds);
  if (seabed) {
    double seabed_bounds[6];
    seabed->GetBounds(seabed_bounds);
    for (int k = 0; k < 6; k += 2) {
      bounds[k] = std::min(bounds[k], seabed_bounds[k]);
      bounds[k + 1] = std::max(bounds[k + 1], seabed_bounds[k + 1]);
    }
  }
  axes->SetBounds(bounds);
  axes->SetXAxisRange(bounds[0], bounds[1]);
  axes->SetYAxisRange(bounds[2], bounds[3]);
  axes->SetZAxisRange(z_min_m, z_max_m > z_min_m ? z_max_m : z_min_m + 1e-6);
}

}  // namespace

struct TrackView3D::Scene {
  std::shared_ptr<const io::DiveLog> log;
  LocalProjection projection;
  double exaggeration = 5;
  std::array<double, 2> depth_range{kNaN, kNaN};
  std::vector<std::array<double, 3>> points;  ///< per sample, NaN without position or depth

  vtkNew<vtkPolyData> track;
  vtkNew<vtkPolyDataMapper> track_mapper;
  vtkNew<vtkActor> track_actor;
  vtkNew<vtkPolyData> seabed;
  vtkNew<vtkPolyDataMapper> seabed_mapper;
  vtkNew<vtkActor> seabed_actor;
  /// The mapper sees positions on the palette (0 … 1), as the 2D map's do.
  vtkSmartPointer<vtkLookupTable> lut = makeViridis();
  std::vector<std::size_t> track_samples;
  std::vector<double> values;  ///< the 2D map's colour values, one per log sample
  ColourScale given_scale, scale;
  QString given_title, title;
  MapLegend* legend = nullptr;
  vtkNew<vtkCubeAxesActor> axes;
  vtkNew<vtkTextActor> empty_label;
};

TrackView3D::TrackView3D(QWidget* parent) : VtkOpenGLWidget(parent), scene_(new Scene) {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  ren->SetBackground(kBackground[0], kBackground[1], kBackground[2]);

  s.track_mapper->SetInputData(s.track);
  s.track_mapper->SetLookupTable(s.lut);
  s.track_mapper->UseLookupTableScalarRangeOn();
  s.track_mapper->SetScalarModeToUsePointData();
  s.track_mapper->InterpolateScalarsBeforeMappingOn();
  s.track_actor->SetMapper(s.track_mapper);
  s.track_actor->GetProperty()->SetLineWidth(3.0f);
  s.track_actor->GetProperty()->LightingOff();
  ren->AddActor(s.track_actor);

  s.seabed_mapper->SetInputData(s.seabed);
  s.seabed_mapper->ScalarVisibilityOff();
  s.seabed_actor->SetMapper(s.seabed_mapper);
  s.seabed_actor->GetProperty()->SetColor(0.78, 0.62, 0.42);
  s.seabed_actor->GetProperty()->SetLineWidth(2.0f);
  s.seabed_actor->GetProperty()->LightingOff();
  ren->AddActor(s.seabed_actor);

  s.legend = new MapLegend(this);
  s.legend->setObjectName(QStringLiteral("legend3D"));
  s.legend->hide();

  s.axes->SetCamera(ren->GetActiveCamera());
  s.axes->SetXTitle(tr("east (m)").toUtf8().constData());
  s.axes->SetYTitle(tr("north (m)").toUtf8().constData());
  s.axes->SetZTitle(tr("height (m)").toUtf8().constData());
  s.axes->SetFlyModeToOuterEdges();
  s.axes->SetGridLineLocation(vtkCubeAxesActor::VTK_GRID_LINES_FURTHEST);
  s.axes->DrawXGridlinesOn();
  s.axes->DrawYGridlinesOn();
  s.axes->DrawZGridlinesOn();
  for (int axis = 0; axis < 3; ++axis) {
    s.axes->GetTitleTextProperty(axis)->SetColor(kForeground[0], kForeground[1], kForeground[2]);
    s.axes->GetLabelTextProperty(axis)->SetColor(kForeground[0], kForeground[1], kForeground[2]);
  }
  for (vtkProperty* p : {s.axes->GetXAxesLinesProperty(), s.axes->GetYAxesLinesProperty(),
                         s.axes->GetZAxesLinesProperty()})
    p->SetColor(0.7, 0.72, 0.76);
  for (vtkProperty* p : {s.axes->GetXAxesGridlinesProperty(), s.axes->GetYAxesGridlinesProperty(),
                         s.axes->GetZAxesGridlinesProperty()})
    p->SetColor(0.32, 0.35, 0.40);
  ren->AddActor(s.axes);

  styleEmptyNotice(
      s.empty_label,
      tr("Open a dive log with positions and depth to see it in 3D").toUtf8().constData());
  ren->AddActor2D(s.empty_label);

  rebuild();
}

TrackView3D::~TrackView3D() = default;

const std::shared_ptr<const io::DiveLog>& TrackView3D::log() const { return scene_->log; }
double TrackView3D::verticalExaggeration() const { return scene_->exaggeration; }
const LocalProjection& TrackView3D::projection() const { return scene_->projection; }
std::array<double, 2> TrackView3D::depthRange() const { return scene_->depth_range; }
std::array<double, 3> TrackView3D::backgroundColour() { return kBackground; }

std::array<double, 3> TrackView3D::scenePoint(std::size_t sample) const {
  if (sample >= scene_->points.size()) return {kNaN, kNaN, kNaN};
  return scene_->points[sample];
}

void TrackView3D::setLog(std::shared_ptr<const io::DiveLog> log) {
  scene_->log = std::move(log);
  rebuild();
  resetCamera();
}

void TrackView3D::setVerticalExaggeration(double factor) {
  if (!(factor > 0) || !std::isfinite(factor))
    throw std::invalid_argument("the vertical exaggeration must be a positive number");
  scene_->exaggeration = factor;
  rebuild();
  resetCamera();
}

void TrackView3D::rebuild() {
  Scene& s = *scene_;
  const io::DiveLog* log = s.log.get();
  s.points.clear();
  s.depth_range = {kNaN, kNaN};
  TrackGeometry g;

  const bool usable = log && log->hasPosition() && log->depth_m.size() == log->size();
  if (usable) {
    if (const std::optional<LocalProjection> centred = centredProjection(*log))
      s.projection = *centred;
    g = trackGeometry(*log, s.projection, s.exaggeration, s.points);
  }
  s.track->SetPoints(g.track_points);
  s.track->SetLines(g.track_lines);
  s.track_samples = std::move(g.samples);
  s.track->Modified();
  s.seabed->SetPoints(g.seabed_points);
  s.seabed->SetLines(g.seabed_lines);
  s.seabed->Modified();

  const bool has_track = g.track_lines->GetNumberOfCells() > 0;
  if (has_track) {
    s.depth_range = {-g.z_max_m, -g.z_max_m};
    for (std::size_t i : s.track_samples)
      s.depth_range = {std::min(s.depth_range[0], log->depth_m[i]),
                       std::max(s.depth_range[1], log->depth_m[i])};
    fitAxes(s.axes, s.track, g.seabed_points->GetNumberOfPoints() > 0 ? s.seabed.Get() : nullptr,
            g.z_min_m, g.z_max_m);
  }
  s.track_actor->SetVisibility(has_track);
  s.seabed_actor->SetVisibility(has_track && s.seabed->GetNumberOfLines() > 0);
  s.axes->SetVisibility(has_track);
  s.empty_label->SetVisibility(!has_track);
  recolour();
}

void TrackView3D::setColouring(std::vector<double> values_per_sample, const ColourScale& scale,
                               const QString& title) {
  Scene& s = *scene_;
  s.values = std::move(values_per_sample);
  s.given_scale = scale;
  s.given_title = title;
  recolour();
}

void TrackView3D::recolour() {
  Scene& s = *scene_;
  const io::DiveLog* log = s.log.get();
  const bool given = log && s.values.size() == log->size() && !s.values.empty();
  const std::vector<double>* values = given ? &s.values : (log ? &log->depth_m : nullptr);
  s.scale = given ? s.given_scale
                  : (log ? ColourScale::fromValues(log->depth_m, 2, 98, ColourStretch::Linear,
                                                   Palette::Viridis)
                         : ColourScale{});
  s.title = given ? s.given_title
                  : tr("Track: %1 (%2)").arg(channelDisplayName(QStringLiteral("depth")), tr("m"));
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetNumberOfValues(static_cast<vtkIdType>(s.track_samples.size()));
  for (std::size_t k = 0; k < s.track_samples.size(); ++k)
    scalars->SetValue(static_cast<vtkIdType>(k), s.scale.position((*values)[s.track_samples[k]]));
  s.track->GetPointData()->SetScalars(scalars);
  s.track->Modified();
  std::vector<LegendEntry> entries;
  if (!s.track_samples.empty() && s.scale.valid()) entries.push_back({s.title, s.scale, {}});
  s.legend->setEntries(std::move(entries));
  placeLegend();
  requestRender();
}

std::array<double, 3> TrackView3D::colourOfSample(std::size_t sample) const {
  const Scene& s = *scene_;
  const io::DiveLog* log = s.log.get();
  if (!log || sample >= log->size()) return ColourScale::paletteColour(s.scale.palette(), kNaN);
  const bool given = s.values.size() == log->size() && !s.values.empty();
  return s.scale.colour(given ? s.values[sample] : log->depth_m[sample]);
}

const MapLegend& TrackView3D::legend() const { return *scene_->legend; }

QImage TrackView3D::renderImage() {
  QImage image = grabFramebuffer();
  scene_->legend->paintOver(image);
  return image;
}

void TrackView3D::resizeGL(int w, int h) {
  VtkOpenGLWidget::resizeGL(w, h);
  placeLegend();
}

// The legend has its own column: the scene's viewport ends where it starts, so it never
// covers the axes' labels.
void TrackView3D::placeLegend() {
  renderer()->SetViewport(0, 0, scene_->legend->placeInParent(true), 1);
}

void TrackView3D::resetCamera() {
  vtkRenderer* ren = renderer();
  vtkCamera* camera = ren->GetActiveCamera();
  // Looking north and down at 35° from the south-west, the usual view of a dive block.
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(-0.45, -1.0, 0.8);
  camera->SetViewUp(0, 0, 1);
  double bounds[6];
  if (scene_->track_actor->GetVisibility()) {
    scene_->axes->GetBounds(bounds);
    ren->ResetCamera(bounds);
  } else {
    ren->ResetCamera();
  }
  // Room for the axis labels.
  camera->Zoom(0.8);
  ren->ResetCameraClippingRange();
  requestRender();
}

}  // namespace auvmag::widgets
