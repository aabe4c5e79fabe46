// A campaign's dives on TrackMapView: one line set under the log's track, a colour per dive,
// the selected dive drawn again over the others on a light halo, and the camera's fit to one.

#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "map/TrackMapScene.hpp"

namespace auvmag::widgets {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDivesZ = -0.5;  // over the grid (−1), under the log's track (0)
const std::array<double, 3> kHalo{0.95, 0.96, 0.98};

std::array<double, 4> emptyExtent() { return {kInf, -kInf, kInf, -kInf}; }

void grow(std::array<double, 4>& extent, double east_m, double north_m) {
  extent = {std::min(extent[0], east_m), std::max(extent[1], east_m), std::min(extent[2], north_m),
            std::max(extent[3], north_m)};
}

// A run of positions thinned to a point every spacing_m and at each turn of more than 20°.
std::vector<std::pair<double, double>> thinRun(const io::DiveLog& log,
                                               const std::vector<std::size_t>& run,
                                               const std::vector<double>& east_m,
                                               const std::vector<double>& north_m,
                                               double spacing_m) {
  const double kCosTurn = std::cos(20 * M_PI / 180);
  std::vector<std::pair<double, double>> out;
  std::size_t kept = run.front();
  for (std::size_t j = 0; j < run.size(); ++j) {
    const std::size_t i = run[j];
    bool keep = j == 0 || j + 1 == run.size() ||
                std::hypot(east_m[i] - east_m[kept], north_m[i] - north_m[kept]) >= spacing_m;
    if (!keep) {
      const std::size_t a = run[j - 1], b = run[j + 1];
      const double ax = east_m[i] - east_m[a], ay = north_m[i] - north_m[a];
      const double bx = east_m[b] - east_m[i], by = north_m[b] - north_m[i];
      // A turn measured over one sample step is noise at 20 Hz: only turns seen from the last
      // kept point a spacing back count.
      keep = std::hypot(east_m[i] - east_m[kept], north_m[i] - north_m[kept]) >= 0.25 * spacing_m &&
             ax * bx + ay * by < kCosTurn * std::hypot(ax, ay) * std::hypot(bx, by);
    }
    if (!keep) continue;
    out.emplace_back(log.lat_deg[i], log.lon_deg[i]);
    kept = i;
  }
  return out;
}

}  // namespace

DiveTrack diveTrackOf(const io::DiveLog& log, const QString& name,
                      const std::array<double, 3>& colour) {
  DiveTrack track;
  track.name = name;
  track.colour = colour;
  track.samples = log.size();
  if (!log.hasPosition()) return track;
  double lat_min = kInf, lat_max = -kInf, lon_min = kInf, lon_max = -kInf;
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (!std::isfinite(log.lat_deg[i]) || !std::isfinite(log.lon_deg[i])) continue;
    lat_min = std::min(lat_min, log.lat_deg[i]);
    lat_max = std::max(lat_max, log.lat_deg[i]);
    lon_min = std::min(lon_min, log.lon_deg[i]);
    lon_max = std::max(lon_max, log.lon_deg[i]);
    ++track.positioned;
  }
  if (track.positioned == 0) return track;
  const LocalProjection projection(0.5 * (lat_min + lat_max), 0.5 * (lon_min + lon_max));
  std::vector<double> east_m, north_m;
  projection.toLocal(log.lat_deg, log.lon_deg, east_m, north_m);
  std::array<double, 4> extent = emptyExtent();
  for (std::size_t i = 0; i < log.size(); ++i)
    if (std::isfinite(east_m[i])) grow(extent, east_m[i], north_m[i]);
  const double spacing_m =
      std::max(std::hypot(extent[1] - extent[0], extent[3] - extent[2]) / 1000, 1e-3);
  std::vector<std::size_t> run;
  const auto flush = [&] {
    if (run.size() >= 2) track.runs_deg.push_back(thinRun(log, run, east_m, north_m, spacing_m));
    run.clear();
  };
  for (std::size_t i = 0; i < log.size(); ++i) {
    if (!std::isfinite(east_m[i])) {
      flush();
      continue;
    }
    run.push_back(i);
  }
  flush();
  return track;
}

void TrackMapView::addDiveActors() {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  s.dives_mapper->SetInputData(s.dives);
  s.dives_mapper->SetScalarModeToUsePointData();
  s.dives_mapper->SetColorModeToDirectScalars();
  s.dives_actor->SetMapper(s.dives_mapper);
  s.dives_actor->GetProperty()->LightingOff();
  s.selected_halo_mapper->SetInputData(s.selected_dive_line);
  s.selected_halo_mapper->ScalarVisibilityOff();
  s.selected_halo_actor->SetMapper(s.selected_halo_mapper);
  s.selected_halo_actor->GetProperty()->SetColor(kHalo[0], kHalo[1], kHalo[2]);
  s.selected_halo_actor->GetProperty()->LightingOff();
  s.selected_dive_mapper->SetInputData(s.selected_dive_line);
  s.selected_dive_mapper->ScalarVisibilityOff();
  s.selected_dive_actor->SetMapper(s.selected_dive_mapper);
  s.selected_dive_actor->GetProperty()->LightingOff();
  for (vtkActor* a :
       {s.dives_actor.Get(), s.selected_halo_actor.Get(), s.selected_dive_actor.Get()}) {
    a->VisibilityOff();
    ren->AddActor(a);
  }
}

void TrackMapView::setDiveTracks(std::vector<DiveTrack> tracks) {
  Scene& s = *scene_;
  s.dive_tracks = std::move(tracks);
  s.selected_dive = -1;
  if (!(s.log && s.log->hasPosition())) {
    // The projection follows the dives: everything placed through it moves.
    rebuildTrack();
    rebuildGrid();
    rebuildCrossovers();
    rebuildTargets();
    rebuildLasso();
    rebuildCleaning();
  }
  rebuildDiveTracks();
  s.empty_label->SetVisibility(!s.hasContent());
  if (s.fit_on_resize) resetCamera();
  requestRender();
}

const std::vector<DiveTrack>& TrackMapView::diveTracks() const { return scene_->dive_tracks; }
int TrackMapView::selectedDive() const { return scene_->selected_dive; }

void TrackMapView::setSelectedDive(int index) {
  Scene& s = *scene_;
  s.selected_dive = index >= 0 && index < static_cast<int>(s.dive_tracks.size()) ? index : -1;
  rebuildDiveTracks();
  requestRender();
}

void TrackMapView::fitDive(int index) {
  const Scene& s = *scene_;
  if (index < 0 || index >= static_cast<int>(s.dive_extent_m.size())) {
    if (s.dives_extent_m[0] <= s.dives_extent_m[1]) fitCamera(s.dives_extent_m);
    return;
  }
  if (s.dive_extent_m[index][0] <= s.dive_extent_m[index][1]) fitCamera(s.dive_extent_m[index]);
  scene_->fit_on_resize = false;
}

void TrackMapView::rebuildDiveTracks() {
  Scene& s = *scene_;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetNumberOfComponents(3);
  auto selected_points = vtkSmartPointer<vtkPoints>::New();
  selected_points->SetDataTypeToFloat();
  auto selected_lines = vtkSmartPointer<vtkCellArray>::New();
  s.dives_extent_m = emptyExtent();
  s.dive_extent_m.assign(s.dive_tracks.size(), emptyExtent());
  for (std::size_t k = 0; k < s.dive_tracks.size(); ++k) {
    const DiveTrack& track = s.dive_tracks[k];
    const bool selected = static_cast<int>(k) == s.selected_dive;
    unsigned char rgb[3];
    for (int c = 0; c < 3; ++c)
      rgb[c] = static_cast<unsigned char>(std::lround(255 * std::clamp(track.colour[c], 0.0, 1.0)));
    for (const auto& run : track.runs_deg) {
      std::vector<vtkIdType> ids, selected_ids;
      for (const auto& [lat, lon] : run) {
        const auto en = s.projection.toLocal(lat, lon);
        ids.push_back(points->InsertNextPoint(en.east_m, en.north_m, kDivesZ));
        colours->InsertNextTypedTuple(rgb);
        grow(s.dive_extent_m[k], en.east_m, en.north_m);
        if (selected)
          selected_ids.push_back(selected_points->InsertNextPoint(en.east_m, en.north_m, -0.3));
      }
      lines->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      if (selected)
        selected_lines->InsertNextCell(static_cast<vtkIdType>(selected_ids.size()),
                                       selected_ids.data());
    }
    if (s.dive_extent_m[k][0] <= s.dive_extent_m[k][1]) {
      grow(s.dives_extent_m, s.dive_extent_m[k][0], s.dive_extent_m[k][2]);
      grow(s.dives_extent_m, s.dive_extent_m[k][1], s.dive_extent_m[k][3]);
    }
  }
  s.dives->SetPoints(points);
  s.dives->SetLines(lines);
  s.dives->GetPointData()->SetScalars(colours);
  s.dives->Modified();
  s.selected_dive_line->SetPoints(selected_points);
  s.selected_dive_line->SetLines(selected_lines);
  s.selected_dive_line->Modified();
  if (s.selected_dive >= 0) {
    const auto& c = s.dive_tracks[s.selected_dive].colour;
    s.selected_dive_actor->GetProperty()->SetColor(c[0], c[1], c[2]);
  }
  applyLayerStyles();
}

// The Track layer's style; with a dive selected the others fade, so that it stands out.
void TrackMapView::styleDiveTracks() {
  Scene& s = *scene_;
  const LayerStyle& style = s.style(MapLayer::Track);
  const double dpr = devicePixelRatioF();
  const bool shown = style.visible && !s.dive_tracks.empty();
  const bool selected = shown && s.selected_dive >= 0;
  s.dives_actor->SetVisibility(shown);
  s.dives_actor->GetProperty()->SetOpacity(style.opacity * (selected ? 0.45 : 1.0));
  s.dives_actor->GetProperty()->SetLineWidth(static_cast<float>(style.size_px * dpr));
  s.selected_halo_actor->SetVisibility(selected);
  s.selected_dive_actor->SetVisibility(selected);
  s.selected_halo_actor->GetProperty()->SetLineWidth(static_cast<float>((style.size_px + 5) * dpr));
  s.selected_dive_actor->GetProperty()->SetLineWidth(static_cast<float>((style.size_px + 1) * dpr));
  for (vtkActor* a : {s.selected_halo_actor.Get(), s.selected_dive_actor.Get()})
    a->GetProperty()->SetOpacity(style.opacity);
}

}  // namespace auvmag::widgets
