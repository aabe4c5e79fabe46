// TrackMapView's cleaning overlay: the analyst's polygon masks, the masked stretches of track
// and the spikes, over the coloured track and under the lasso.

#include <vtkProperty.h>

#include <algorithm>
#include <cmath>

#include "map/TrackMapScene.hpp"
#include "map/TrackMapView.hpp"

namespace auvmag::widgets {
namespace {

// A day-long dive masked for hours would otherwise hand VTK a grey line of 10^5 points; the
// stretches are read at overview zoom, where a point every few samples is as fine as a pixel.
constexpr std::size_t kMaxMaskedPoints = 40'000;

const std::array<double, 3> kMaskOutline{1.0, 0.55, 0.10};
const std::array<double, 3> kMaskedTrack{0.62, 0.64, 0.66};
const std::array<double, 3> kSpike{0.90, 0.15, 0.15};

void setUpActor(vtkPolyData* data, vtkPolyDataMapper* mapper, vtkActor* actor,
                const std::array<double, 3>& colour) {
  mapper->SetInputData(data);
  mapper->ScalarVisibilityOff();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->LightingOff();
  actor->VisibilityOff();
}

bool finitePoint(const TrackMapScene& s, std::size_t i) {
  return i < s.sample_east_m.size() && std::isfinite(s.sample_east_m[i]) &&
         std::isfinite(s.sample_north_m[i]);
}

}  // namespace

void TrackMapView::addCleaningActors() {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  setUpActor(s.masked_track, s.masked_track_mapper, s.masked_track_actor, kMaskedTrack);
  s.masked_track_actor->GetProperty()->SetLineWidth(3.0f);
  setUpActor(s.spike_points, s.spike_points_mapper, s.spike_points_actor, kSpike);
  s.spike_points_actor->GetProperty()->SetPointSize(7.0f);
  s.spike_points_actor->GetProperty()->RenderPointsAsSpheresOn();
  setUpActor(s.mask_lines, s.mask_lines_mapper, s.mask_lines_actor, kMaskOutline);
  s.mask_lines_actor->GetProperty()->SetLineWidth(2.0f);
  for (vtkActor* a :
       {s.masked_track_actor.Get(), s.spike_points_actor.Get(), s.mask_lines_actor.Get()})
    ren->AddActor(a);
}

void TrackMapView::setCleaningOverlay(
    std::vector<std::vector<std::pair<double, double>>> polygons_deg,
    const std::vector<bool>& masked_samples, std::vector<std::size_t> spike_samples) {
  Scene& s = *scene_;
  std::vector<std::uint32_t> masked, spikes(spike_samples.begin(), spike_samples.end());
  for (std::size_t i = 0; i < masked_samples.size(); ++i)
    if (masked_samples[i]) masked.push_back(static_cast<std::uint32_t>(i));
  // The window hands the overlay over on every document change: a frame of a day-long track
  // in software OpenGL is a tenth of a second, not to be spent on an unchanged overlay.
  if (polygons_deg == s.mask_polygons_deg && masked == s.masked_samples &&
      spikes == s.spike_samples)
    return;
  s.mask_polygons_deg = std::move(polygons_deg);
  s.masked_samples = std::move(masked);
  s.spike_samples = std::move(spikes);
  rebuildCleaning();
  requestRender();
}

std::size_t TrackMapView::cleaningPolygonCount() const { return scene_->mask_polygons_deg.size(); }

std::size_t TrackMapView::maskedTrackPoints() const { return scene_->masked_track_points; }

void TrackMapView::rebuildCleaning() {
  Scene& s = *scene_;
  auto polygon_points = vtkSmartPointer<vtkPoints>::New();
  auto polygon_lines = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& polygon : s.mask_polygons_deg) {
    std::vector<vtkIdType> ids;
    for (const auto& [lat, lon] : polygon) {
      const auto en = s.projection.toLocal(lat, lon);
      ids.push_back(polygon_points->InsertNextPoint(en.east_m, en.north_m, 2.5));
    }
    if (ids.size() < 2) continue;
    ids.push_back(ids.front());
    polygon_lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
  }
  s.mask_lines->SetPoints(polygon_points);
  s.mask_lines->SetLines(polygon_lines);
  s.mask_lines->Modified();
  s.mask_lines_actor->SetVisibility(polygon_lines->GetNumberOfCells() > 0);

  // Runs of consecutive masked samples, each a grey polyline.
  auto track_points = vtkSmartPointer<vtkPoints>::New();
  auto track_lines = vtkSmartPointer<vtkCellArray>::New();
  const std::size_t stride = std::max<std::size_t>(1, s.masked_samples.size() / kMaxMaskedPoints);
  std::vector<vtkIdType> run;
  const auto flush = [&] {
    if (run.size() >= 2)
      track_lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
    run.clear();
  };
  for (std::size_t k = 0; k < s.masked_samples.size(); ++k) {
    const std::size_t i = s.masked_samples[k];
    const bool run_breaks = k > 0 && s.masked_samples[k - 1] + 1 != i;
    if (run_breaks || !finitePoint(s, i)) flush();
    const bool run_end = k + 1 == s.masked_samples.size() || s.masked_samples[k + 1] != i + 1;
    if (finitePoint(s, i) && (run.empty() || k % stride == 0 || run_end))
      run.push_back(track_points->InsertNextPoint(s.sample_east_m[i], s.sample_north_m[i], 0.5));
  }
  flush();
  s.masked_track->SetPoints(track_points);
  s.masked_track->SetLines(track_lines);
  s.masked_track->Modified();
  s.masked_track_points = static_cast<std::size_t>(track_points->GetNumberOfPoints());
  s.masked_track_actor->SetVisibility(track_lines->GetNumberOfCells() > 0);

  auto spike_points = vtkSmartPointer<vtkPoints>::New();
  auto spike_verts = vtkSmartPointer<vtkCellArray>::New();
  for (const std::uint32_t i : s.spike_samples) {
    if (!finitePoint(s, i)) continue;
    const vtkIdType id =
        spike_points->InsertNextPoint(s.sample_east_m[i], s.sample_north_m[i], 1.5);
    spike_verts->InsertNextCell(1, &id);
  }
  s.spike_points->SetPoints(spike_points);
  s.spike_points->SetVerts(spike_verts);
  s.spike_points->Modified();
  s.spike_points_actor->SetVisibility(spike_verts->GetNumberOfCells() > 0);
}

}  // namespace auvmag::widgets
