// TrackMapView's world actors, in local east/north metres: the grid under everything, the track
// (thinned for drawing) with its halo and end markers, the crossovers over it, the targets'
// labels and the lasso.

#include "map/TrackMapScene.hpp"

#include <vtkDoubleArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkProperty.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "display/hill_shade.hpp"
#include "gridding/utm.hpp"

namespace auvmag::widgets {
namespace {

// The projection centred on the positions' bounding box, each sample's east/north and the
// track's extent.
void projectSamples(TrackMapScene& s, const io::DiveLog& log) {
  double lat_min = std::numeric_limits<double>::infinity(), lat_max = -lat_min;
  double lon_min = lat_min, lon_max = -lat_min;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const double lat = log.lat_deg[i], lon = log.lon_deg[i];
    if (!std::isfinite(lat) || !std::isfinite(lon)) continue;
    lat_min = std::min(lat_min, lat);
    lat_max = std::max(lat_max, lat);
    lon_min = std::min(lon_min, lon);
    lon_max = std::max(lon_max, lon);
  }
  if (lat_min <= lat_max) s.projection = {0.5 * (lat_min + lat_max), 0.5 * (lon_min + lon_max)};
  s.projection.toLocal(log.lat_deg, log.lon_deg, s.sample_east_m, s.sample_north_m);

  s.extent_m = {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < log.size(); ++i) {
    const LocalProjection::EastNorth en{s.sample_east_m[i], s.sample_north_m[i]};
    if (!std::isfinite(en.east_m)) continue;
    s.extent_m = {std::min(s.extent_m[0], en.east_m), std::max(s.extent_m[1], en.east_m),
                  std::min(s.extent_m[2], en.north_m), std::max(s.extent_m[3], en.north_m)};
  }
}

// The positioned samples as polylines thinned for drawing (s.drawn_samples), and the coarse
// line over a subset of the same points; the ids of the first and last drawn point, −1 without
// any.
// The coarse line over a run of fine points: a point every s.coarse_spacing_m, the run's ends
// and every turn of more than kTurn, so that line ends are not cut across.
std::vector<vtkIdType> coarseRun(const TrackMapScene& s, const std::vector<vtkIdType>& run,
                                 const std::vector<std::array<double, 2>>& at) {
  const double kCosTurn = std::cos(20 * M_PI / 180);  // kTurn: 20°
  std::vector<vtkIdType> coarse;
  std::size_t kept = 0;
  for (std::size_t j = 0; j < run.size(); ++j) {
    bool keep = j == 0 || j + 1 == run.size() ||
                std::hypot(at[j][0] - at[kept][0], at[j][1] - at[kept][1]) >= s.coarse_spacing_m;
    if (!keep) {
      const double ax = at[j][0] - at[j - 1][0], ay = at[j][1] - at[j - 1][1];
      const double bx = at[j + 1][0] - at[j][0], by = at[j + 1][1] - at[j][1];
      keep = ax * bx + ay * by < kCosTurn * std::hypot(ax, ay) * std::hypot(bx, by);
    }
    if (!keep) continue;
    coarse.push_back(run[j]);
    kept = j;
  }
  return coarse;
}

// The positioned samples as polylines thinned for drawing (s.drawn_samples), and the coarse
// line over a subset of the same points; the ids of the first and last drawn point, −1 without
// any.
std::pair<vtkIdType, vtkIdType> thinTrack(TrackMapScene& s, const io::DiveLog& log,
                                          vtkPoints* points, vtkCellArray* lines,
                                          vtkCellArray* coarse_lines) {
  // A drawn point at most every 1/2000 of the track's extent: a day-long dive has ~10^6
  // samples 0.15 m apart, far more than a screen shows, and each drawn segment costs the GL
  // (software rasterisers bin every one). Run ends are always kept, and a sample without a
  // position breaks the line instead of joining across the gap. The coarse line keeps a point
  // every 1/400 of the extent: at full extent that is ~3 px, so the track's colours read the
  // same, for a fifth of the segments.
  const double diagonal_m =
      std::hypot(s.extent_m[1] - s.extent_m[0], s.extent_m[3] - s.extent_m[2]);
  const double spacing_m = diagonal_m / 2000.0;
  s.coarse_spacing_m = diagonal_m / 400.0;
  s.drawn_samples.clear();
  std::vector<vtkIdType> run;
  std::vector<std::array<double, 2>> run_at;
  auto flush = [&] {
    if (run.size() >= 2) {
      lines->InsertNextCell(static_cast<vtkIdType>(run.size()), run.data());
      const std::vector<vtkIdType> coarse = coarseRun(s, run, run_at);
      coarse_lines->InsertNextCell(static_cast<vtkIdType>(coarse.size()), coarse.data());
    }
    run.clear();
    run_at.clear();
  };
  vtkIdType first = -1, last = -1;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const double e = s.sample_east_m[i], n = s.sample_north_m[i];
    if (!std::isfinite(e)) {
      flush();
      continue;
    }
    const bool run_end = i + 1 == log.size() || !std::isfinite(s.sample_east_m[i + 1]);
    if (!run.empty() && !run_end &&
        std::hypot(e - run_at.back()[0], n - run_at.back()[1]) < spacing_m)
      continue;
    const vtkIdType id = points->InsertNextPoint(e, n, 0);
    s.drawn_samples.push_back(static_cast<std::uint32_t>(i));
    run.push_back(id);
    run_at.push_back({e, n});
    if (first < 0) first = id;
    last = id;
  }
  flush();
  return {first, last};
}

// The grid's outline as a mesh of at most kMeshCells × kMeshCells quads whose nodes go exactly
// UTM -> lat/lon -> the map's projection and carry their grid position as texture coordinates
// (t = 0 at the southern edge, the image's first row), and the grid's extent.
void buildGridMesh(TrackMapScene& s, const gridding::Grid& g, vtkPolyData* mesh) {
  // Within a triangle the texture is placed affinely. The composed projection departs from
  // that by about h^2 / (8 R) over a quad of side h (R the Earth's radius): under 0.1 mm for a
  // 2 km grid (h = 60 m) and 4 cm for a 50 km one, far below a cell and a pixel.
  constexpr int kMeshCells = 32;
  const gridding::UtmZone zone{g.utm_zone, g.northern};
  const int nx = std::min(kMeshCells, g.cols) + 1, ny = std::min(kMeshCells, g.rows) + 1;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(nx) * ny);
  auto tcoords = vtkSmartPointer<vtkFloatArray>::New();
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny);
  s.grid_extent_m = {
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
      std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const double u = static_cast<double>(i) / (nx - 1), v = static_cast<double>(j) / (ny - 1);
      double lat, lon;
      gridding::fromUtm(zone, g.west_m + u * g.cols * g.cell_m, g.north_m - v * g.rows * g.cell_m,
                        lat, lon);
      const auto en = s.projection.toLocal(lat, lon);
      const vtkIdType id = static_cast<vtkIdType>(j) * nx + i;
      points->SetPoint(id, en.east_m, en.north_m, -1);
      tcoords->SetTuple2(id, u, 1 - v);
      s.grid_extent_m = {
          std::min(s.grid_extent_m[0], en.east_m), std::max(s.grid_extent_m[1], en.east_m),
          std::min(s.grid_extent_m[2], en.north_m), std::max(s.grid_extent_m[3], en.north_m)};
    }
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const vtkIdType a = static_cast<vtkIdType>(j) * nx + i;
      const vtkIdType ids[4] = {a, a + 1, a + nx + 1, a + nx};
      quads->InsertNextCell(4, ids);
    }
  mesh->SetPoints(points);
  mesh->SetPolys(quads);
  mesh->GetPointData()->SetTCoords(tcoords);
  mesh->Modified();
}

// Quadratic, but a survey has hundreds of crossings, not millions; past a few thousand every
// kth point is a fair sample of the spacing.
double medianNearestDistance_m(const std::vector<MapPoint>& points) {
  if (points.size() < 2) return std::numeric_limits<double>::infinity();
  const std::size_t step = std::max<std::size_t>(1, points.size() / 2000);
  std::vector<double> nearest;
  for (std::size_t i = 0; i < points.size(); i += step) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < points.size(); ++j)
      if (j != i)
        best = std::min(best, std::hypot(points[j].east_m - points[i].east_m,
                                         points[j].north_m - points[i].north_m));
    nearest.push_back(best);
  }
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return nearest[nearest.size() / 2];
}

}  // namespace

void updateTrackDetail(TrackMapScene& s, vtkRenderer* ren, double device_pixel_ratio) {
  const int* size_px = ren->GetSize();
  bool coarse = false;
  if (size_px[1] > 0 && s.coarse_spacing_m > 0) {
    const double metres_per_px =
        2 * ren->GetActiveCamera()->GetParallelScale() / size_px[1] * device_pixel_ratio;
    coarse = s.coarse_spacing_m <= kCoarseMaxGap_px * metres_per_px;
  }
  vtkPolyData* wanted = coarse ? s.track_coarse.Get() : s.track.Get();
  if (s.track_mapper->GetInput() == wanted) return;
  s.track_mapper->SetInputData(wanted);
  s.halo_mapper->SetInputData(wanted);
}

void TrackMapView::addWorldActors() {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  // The grid lies under everything (z = -1) and is added first. Its image carries the colours
  // (hill-shade and opacity applied); nearest-texel sampling keeps the cells' edges sharp.
  s.grid_texture->SetInputData(s.grid_image);
  s.grid_texture->InterpolateOff();
  s.grid_texture->RepeatOff();
  s.grid_texture->EdgeClampOn();
  s.grid_texture->SetColorModeToDirectScalars();
  s.grid_mapper->SetInputData(s.grid_mesh);
  s.grid_mapper->ScalarVisibilityOff();
  s.grid_actor->SetMapper(s.grid_mapper);
  s.grid_actor->SetTexture(s.grid_texture);
  s.grid_actor->GetProperty()->SetColor(1, 1, 1);
  s.grid_actor->GetProperty()->LightingOff();
  s.grid_actor->VisibilityOff();
  ren->AddActor(s.grid_actor);

  s.halo_mapper->SetInputData(s.track);
  s.halo_mapper->ScalarVisibilityOff();
  s.halo_actor->SetMapper(s.halo_mapper);
  s.halo_actor->GetProperty()->SetColor(0.40, 0.43, 0.48);
  s.halo_actor->GetProperty()->LightingOff();
  ren->AddActor(s.halo_actor);  // first, so that the track draws over it at equal depth

  s.track_mapper->SetInputData(s.track);
  s.track_mapper->SetLookupTable(s.lut);
  s.track_mapper->SetScalarModeToUsePointData();
  s.track_mapper->UseLookupTableScalarRangeOn();
  s.track_mapper->ScalarVisibilityOn();
  s.track_mapper->InterpolateScalarsBeforeMappingOn();
  s.track_actor->SetMapper(s.track_mapper);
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

  // Crossovers at z = 2, over the track: a dark square behind a coloured one.
  s.crossover_outline_mapper->SetInputData(s.crossover_points);
  s.crossover_outline_mapper->ScalarVisibilityOff();
  s.crossover_outline_actor->SetMapper(s.crossover_outline_mapper);
  s.crossover_outline_actor->GetProperty()->SetColor(kOutline[0], kOutline[1], kOutline[2]);
  s.crossover_outline_actor->GetProperty()->LightingOff();
  s.crossover_outline_actor->SetPosition(0, 0, -0.1);
  s.crossover_outline_actor->GetProperty()->SetOpacity(1.0);
  s.crossover_mapper->SetInputData(s.crossover_points);
  s.crossover_mapper->SetLookupTable(s.crossover_lut);
  s.crossover_mapper->SetScalarModeToUsePointData();
  s.crossover_mapper->UseLookupTableScalarRangeOn();
  s.crossover_actor->SetMapper(s.crossover_mapper);
  s.crossover_actor->GetProperty()->LightingOff();
  ren->AddActor(s.crossover_outline_actor);
  ren->AddActor(s.crossover_actor);

  addCleaningActors();

  s.lasso_mapper->SetInputData(s.lasso_line);
  s.lasso_mapper->ScalarVisibilityOff();
  s.lasso_actor->SetMapper(s.lasso_mapper);
  s.lasso_actor->GetProperty()->SetColor(1.0, 0.92, 0.25);
  s.lasso_actor->GetProperty()->SetLineWidth(2.0f);
  s.lasso_actor->GetProperty()->LightingOff();
  s.lasso_actor->VisibilityOff();
  ren->AddActor(s.lasso_actor);
}

void TrackMapView::rebuildTrack() {
  Scene& s = *scene_;
  // Float positions: local metres within a few kilometres need no more than 0.1 mm.
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto coarse_lines = vtkSmartPointer<vtkCellArray>::New();
  auto end_points = vtkSmartPointer<vtkPoints>::New();
  auto end_verts = vtkSmartPointer<vtkCellArray>::New();
  auto end_colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  end_colours->SetNumberOfComponents(3);

  const io::DiveLog* log = s.log.get();
  s.extent_m = {1, 0, 1, 0};
  s.sample_east_m.clear();
  s.sample_north_m.clear();
  const bool has_track = log && log->hasPosition();
  if (!has_track && !s.dive_tracks.empty()) {
    // The dives' bounding box, as a log's would be.
    double lat_min = 90, lat_max = -90, lon_min = 180, lon_max = -180;
    for (const DiveTrack& d : s.dive_tracks)
      for (const auto& run : d.runs_deg)
        for (const auto& [lat, lon] : run) {
          lat_min = std::min(lat_min, lat);
          lat_max = std::max(lat_max, lat);
          lon_min = std::min(lon_min, lon);
          lon_max = std::max(lon_max, lon);
        }
    if (lat_min <= lat_max) s.projection = {0.5 * (lat_min + lat_max), 0.5 * (lon_min + lon_max)};
  } else if (!has_track && s.grid) {
    const gridding::Grid& g = *s.grid;
    double lat, lon;
    gridding::fromUtm({g.utm_zone, g.northern}, g.west_m + 0.5 * g.cols * g.cell_m,
                      g.north_m - 0.5 * g.rows * g.cell_m, lat, lon);
    s.projection = {lat, lon};
  }
  if (has_track) {
    projectSamples(s, *log);
    const auto [first, last] = thinTrack(s, *log, points, lines, coarse_lines);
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
  s.track_coarse->SetPoints(points);
  s.track_coarse->SetLines(coarse_lines);
  s.ends->SetPoints(end_points);
  s.ends->SetVerts(end_verts);
  s.ends->GetPointData()->SetScalars(end_colours);
  s.ends->Modified();
  s.empty_label->SetVisibility(!s.hasContent());
  if (log && !has_track)
    s.empty_label->SetInput(
        tr("This log has no positions (lat, lon): no track to show").toUtf8().constData());
  recolour();
}

void TrackMapView::recolour() {
  Scene& s = *scene_;
  s.range = {kNaN, kNaN};
  s.track_scale = {};
  s.track_values.reset();
  s.track_unit.clear();
  if (s.log && s.log->hasPosition()) s.track_values = s.valuesOf(s.channel, &s.track_unit);
  const std::vector<double>& values = s.trackValues();
  if (values.empty()) {
    for (vtkPolyData* line : {s.track.Get(), s.track_coarse.Get()}) {
      line->GetPointData()->SetScalars(nullptr);
      line->Modified();
    }
    s.track_mapper->ScalarVisibilityOff();
    s.track_actor->GetProperty()->SetColor(kForeground[0], kForeground[1], kForeground[2]);
    updateLegend();
    return;
  }
  std::vector<double> shared;
  if (s.partner) {
    shared = s.partner->scene_->trackValues();
    shared.insert(shared.end(), values.begin(), values.end());
  }
  s.track_scale = ColourScale::fromValues(s.partner ? shared : values, s.saturation_low_pct,
                                          s.saturation_high_pct, s.stretch, Palette::Viridis);
  if (s.track_scale.valid()) s.range = s.track_scale.range();
  auto scalars = vtkSmartPointer<vtkDoubleArray>::New();
  scalars->SetName(s.channel.toUtf8().constData());
  scalars->SetNumberOfValues(static_cast<vtkIdType>(s.drawn_samples.size()));
  for (std::size_t k = 0; k < s.drawn_samples.size(); ++k)
    scalars->SetValue(static_cast<vtkIdType>(k),
                      s.track_scale.position(values[s.drawn_samples[k]]));
  for (vtkPolyData* line : {s.track.Get(), s.track_coarse.Get()}) {
    line->GetPointData()->SetScalars(scalars);
    line->Modified();
  }
  s.track_mapper->ScalarVisibilityOn();
  updateLegend();
  if (s.partner && !s.syncing) {
    TrackMapScene& other = *s.partner->scene_;
    other.syncing = true;
    s.partner->recolour();
    other.syncing = false;
    s.partner->requestRender();
  }
}

void TrackMapView::rebuildGrid() {
  Scene& s = *scene_;
  s.grid_extent_m = {1, 0, 1, 0};
  s.grid_finite_cells = 0;
  const gridding::Grid* g = s.grid.get();
  if (g && g->cols > 0 && g->rows > 0 &&
      g->values.size() == static_cast<std::size_t>(g->cols) * static_cast<std::size_t>(g->rows)) {
    buildGridMesh(s, *g, s.grid_mesh);
    s.grid_finite_cells = static_cast<std::size_t>(std::count_if(
        g->values.begin(), g->values.end(), [](double v) { return std::isfinite(v); }));
    s.grid_image->SetDimensions(g->cols, g->rows, 1);
  } else {
    s.grid_mesh->Initialize();
    s.grid_image->SetDimensions(1, 1, 1);
  }
  s.grid_image->AllocateScalars(VTK_UNSIGNED_CHAR, 4);
  s.grid_shade.clear();
  if (s.hill_shading && g) s.grid_shade = display::hillShade(g->values, g->cols, g->rows);
  applyLayerStyles();
  updateGridRange();
}

// The colours alone: a new saturation must not re-project every cell corner.
void TrackMapView::updateGridRange() {
  Scene& s = *scene_;
  s.grid_range = {kNaN, kNaN};
  s.grid_scale = {};
  if (s.grid_finite_cells > 0)
    s.grid_scale = ColourScale::fromValues(s.grid->values, s.saturation_low_pct,
                                           s.saturation_high_pct, s.stretch, Palette::CoolWarm);
  if (s.grid_scale.valid()) s.grid_range = s.grid_scale.range();
  recolourGrid();
  updateLegend();
}

void TrackMapView::recolourGrid() {
  Scene& s = *scene_;
  const gridding::Grid* g = s.grid.get();
  if (s.grid_finite_cells == 0) return;  // the actor is hidden
  // Nothing lies under the grid but the background: its opacity is a blend with that, and
  // only NaN cells are transparent, so the image draws in the opaque pass.
  const double opacity = s.style(MapLayer::Grid).opacity;
  const bool shaded = s.grid_shade.size() == g->values.size();
  auto* texels = static_cast<unsigned char*>(s.grid_image->GetScalarPointer());
  for (int r = 0; r < g->rows; ++r) {
    // Image rows run south to north, grid rows north to south.
    unsigned char* out = texels + static_cast<std::size_t>(g->rows - 1 - r) * g->cols * 4;
    for (int c = 0; c < g->cols; ++c, out += 4) {
      const std::size_t i = static_cast<std::size_t>(r) * g->cols + c;
      const double value = g->values[i];
      if (!std::isfinite(value)) {
        std::fill(out, out + 4, 0);
        continue;
      }
      const auto rgb = s.grid_scale.colour(value);
      const double f = shaded ? s.grid_shade[i] : 1.0;
      for (int j = 0; j < 3; ++j) {
        const double lit = std::clamp(rgb[j] * f, 0.0, 1.0);
        out[j] = static_cast<unsigned char>(
            std::lround(255 * (opacity * lit + (1 - opacity) * kBackground[j])));
      }
      out[3] = 255;
    }
  }
  s.grid_image->Modified();
}

void TrackMapView::rebuildCrossovers() {
  Scene& s = *scene_;
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  auto verts = vtkSmartPointer<vtkCellArray>::New();
  auto differences = vtkSmartPointer<vtkDoubleArray>::New();
  std::vector<double> all;
  if (s.partner)
    for (const crossovers::Crossing& c : s.partner->scene_->crossings)
      all.push_back(c.difference());
  for (const crossovers::Crossing& c : s.crossings) all.push_back(c.difference());
  const auto range = percentileRange(all, s.saturation_low_pct, s.saturation_high_pct);
  // Symmetric, so that white is "no difference" and the sign reads as red or blue.
  const double half = std::max(std::abs(range[0]), std::abs(range[1]));
  s.crossover_range =
      std::isfinite(half) ? std::array<double, 2>{-half, half} : std::array<double, 2>{kNaN, kNaN};
  s.crossover_scale =
      ColourScale::linear(s.crossover_range[0], s.crossover_range[1], Palette::CoolWarm);
  std::vector<MapPoint> at;
  for (const crossovers::Crossing& c : s.crossings) {
    const auto en = s.projection.toLocal(c.lat_deg, c.lon_deg);
    const vtkIdType id = points->InsertNextPoint(en.east_m, en.north_m, 2);
    verts->InsertNextCell(1, &id);
    differences->InsertNextValue(s.crossover_scale.position(c.difference()));
    at.push_back({en.east_m, en.north_m});
  }
  s.crossover_spacing_m = medianNearestDistance_m(at);
  s.crossover_points->SetPoints(points);
  s.crossover_points->SetVerts(verts);
  s.crossover_points->GetPointData()->SetScalars(differences);
  s.crossover_points->Modified();
  applyLayerStyles();
  if (s.partner && !s.syncing) {
    TrackMapScene& other = *s.partner->scene_;
    other.syncing = true;
    s.partner->rebuildCrossovers();
    other.syncing = false;
    s.partner->requestRender();
  }
}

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
  applyLayerStyles();
}

}  // namespace auvmag::widgets
