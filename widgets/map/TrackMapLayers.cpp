// TrackMapView's layers as a hydrographer tunes them: visibility, opacity and size of each,
// the colour stretch, hill-shading, the legend column beside the data, the scales shared with
// a partner view and the values read under the cursor.

#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkTextProperty.h>

#include <QLocale>
#include <algorithm>
#include <cmath>
#include <limits>

#include "display/hill_shade.hpp"
#include "gridding/utm.hpp"
#include "map/TrackMapScene.hpp"

namespace auvmag::widgets {
namespace {

QString valueText(double value, const QString& unit) {
  const int decimals = std::abs(value) >= 100 ? 1 : (std::abs(value) >= 1 ? 2 : 4);
  const QString number = QLocale().toString(value, 'f', decimals);
  return unit.isEmpty() ? number : TrackMapView::tr("%1 %2").arg(number, unit);
}

QString withUnit(const QString& layer, const QString& field, const QString& unit) {
  return unit.isEmpty() ? TrackMapView::tr("%1: %2").arg(layer, field)
                        : TrackMapView::tr("%1: %2 (%3)").arg(layer, field, unit);
}

}  // namespace

LayerStyle TrackMapView::defaultLayerStyle(MapLayer layer) {
  switch (layer) {
    case MapLayer::Track:
      return {true, 1.0, 2.0};
    case MapLayer::Grid:
      return {true, 1.0, 1.0};
    case MapLayer::Crossovers:
      // Small enough that the hundreds of crossings of a day-long dive (lines 25 m, a few
      // pixels, apart at full extent) stay apart.
      return {true, 1.0, 5.0};
    case MapLayer::Targets:
      return {true, 1.0, 8.0};
  }
  return {};
}

void TrackMapView::addLegend() {
  scene_->legend = new MapLegend(this);
  scene_->legend->setObjectName(QStringLiteral("mapLegend"));
  scene_->legend->hide();
}

const MapLegend& TrackMapView::legend() const { return *scene_->legend; }
const ColourScale& TrackMapView::trackScale() const { return scene_->track_scale; }
const ColourScale& TrackMapView::gridScale() const { return scene_->grid_scale; }
const ColourScale& TrackMapView::crossoverScale() const { return scene_->crossover_scale; }
const std::vector<double>& TrackMapView::colourValues() const { return scene_->trackValues(); }
std::size_t TrackMapView::drawnTrackPoints() const {
  vtkCellArray* lines = scene_->track_mapper->GetInput()->GetLines();
  return lines ? static_cast<std::size_t>(lines->GetNumberOfConnectivityIds()) : 0;
}
ColourStretch TrackMapView::colourStretch() const { return scene_->stretch; }
bool TrackMapView::hillShading() const { return scene_->hill_shading; }

QString TrackMapView::trackLegendTitle() const {
  return withUnit(tr("Track"), channelDisplayName(scene_->channel), scene_->track_unit);
}

void TrackMapView::setLegendVisible(bool visible) {
  scene_->legend_visible = visible;
  updateLegend();
  requestRender();
}

void TrackMapView::updateLegend() {
  Scene& s = *scene_;
  std::vector<LegendEntry> entries;
  if (s.style(MapLayer::Track).visible && s.track_scale.valid())
    entries.push_back({trackLegendTitle(), s.track_scale, {}});
  if (s.style(MapLayer::Track).visible && !s.dive_tracks.empty()) {
    LegendEntry dives{tr("Dives"), {}, {}};
    for (const DiveTrack& d : s.dive_tracks)
      dives.swatches.push_back({d.name, QColor::fromRgbF(static_cast<float>(d.colour[0]),
                                                         static_cast<float>(d.colour[1]),
                                                         static_cast<float>(d.colour[2]))});
    entries.push_back(std::move(dives));
  }
  if (s.style(MapLayer::Grid).visible && s.grid_scale.valid())
    entries.push_back(
        {withUnit(tr("Grid"), channelDisplayName(s.grid_field), s.grid_unit), s.grid_scale, {}});
  if (s.style(MapLayer::Crossovers).visible && !s.crossings.empty() && s.crossover_scale.valid())
    entries.push_back(
        {withUnit(tr("Crossovers"), tr("difference"), tr("nT")), s.crossover_scale, {}});
  s.legend->setEntries(std::move(entries));
  renderer()->SetViewport(0, 0, s.legend->placeInParent(s.legend_visible), 1);
}

void TrackMapView::setColourStretch(ColourStretch stretch) {
  scene_->stretch = stretch;
  recolour();
  updateGridRange();
  requestRender();
}

void TrackMapView::setHillShading(bool on) {
  Scene& s = *scene_;
  s.hill_shading = on;
  s.grid_shade.clear();
  if (on && s.grid) s.grid_shade = display::hillShade(s.grid->values, s.grid->cols, s.grid->rows);
  recolourGrid();
  requestRender();
}

void TrackMapView::setLayerStyle(MapLayer layer, const LayerStyle& style) {
  scene_->styles[static_cast<int>(layer)] = {style.visible, std::clamp(style.opacity, 0.0, 1.0),
                                             std::max(1.0, style.size_px)};
  if (layer == MapLayer::Grid) recolourGrid();
  applyLayerStyles();
  requestRender();
}

LayerStyle TrackMapView::layerStyle(MapLayer layer) const { return scene_->style(layer); }

void TrackMapView::applyLayerStyles() {
  Scene& s = *scene_;
  const double dpr = devicePixelRatioF();
  const LayerStyle& track = s.style(MapLayer::Track);
  const LayerStyle& grid = s.style(MapLayer::Grid);
  const bool grid_shown = grid.visible && s.grid_finite_cells > 0;
  for (vtkActor* a : {s.track_actor.Get(), s.halo_actor.Get(), s.ends_actor.Get()}) {
    a->SetVisibility(track.visible);
    a->GetProperty()->SetOpacity(track.opacity);
  }
  // The halo sets the track off the dark background; over a grid it would hide the cells
  // between the lines.
  s.halo_actor->SetVisibility(track.visible && !grid_shown);
  s.track_actor->GetProperty()->SetLineWidth(static_cast<float>(track.size_px * dpr));
  s.halo_actor->GetProperty()->SetLineWidth(static_cast<float>((track.size_px + 3) * dpr));

  s.grid_actor->SetVisibility(grid_shown);

  // Points are rasterised at a size in pixels: the markers keep their size at any zoom.
  const LayerStyle& xo = s.style(MapLayer::Crossovers);
  const bool crossings = xo.visible && !s.crossings.empty();
  s.crossover_actor->SetVisibility(crossings);
  s.crossover_outline_actor->SetVisibility(crossings);
  s.crossover_actor->GetProperty()->SetOpacity(xo.opacity);
  s.crossover_outline_actor->GetProperty()->SetOpacity(xo.opacity);
  updateCrossoverSize();
  styleDiveTracks();

  const LayerStyle& targets = s.style(MapLayer::Targets);
  for (vtkActor2D* a : {s.target_symbols.fill_actor.Get(), s.target_symbols.outline_actor.Get()})
    a->GetProperty()->SetOpacity(targets.opacity);
  for (vtkTextActor* label : s.target_labels) {
    label->SetVisibility(targets.visible);
    label->GetTextProperty()->SetOpacity(targets.opacity);
  }
  updateLegend();
}

// A size in pixels, whatever the zoom, but no larger than keeps the median crossing clear of
// its nearest neighbour: the hundreds of crossings along a day's tie lines would otherwise
// merge into bands at full extent.
void TrackMapView::updateCrossoverSize() {
  Scene& s = *scene_;
  const double dpr = devicePixelRatioF();
  const int* size_px = renderer()->GetSize();
  double size = s.style(MapLayer::Crossovers).size_px;
  if (size_px[1] > 0 && std::isfinite(s.crossover_spacing_m)) {
    const double metres_per_px =
        2 * renderer()->GetActiveCamera()->GetParallelScale() / size_px[1] * dpr;
    size = std::clamp(s.crossover_spacing_m / metres_per_px - 5, 3.0, size);
  }
  s.crossover_actor->GetProperty()->SetPointSize(static_cast<float>(size * dpr));
  // A ring of 2 px, 1 px round small markers, which would otherwise be mostly outline.
  const double ring = size >= 6 ? 4 : 2;
  s.crossover_outline_actor->GetProperty()->SetPointSize(static_cast<float>((size + ring) * dpr));
}

void TrackMapView::shareColourScales(TrackMapView* other) {
  Scene& s = *scene_;
  if (s.partner) s.partner->scene_->partner = nullptr;
  s.partner = other == this ? nullptr : other;
  if (s.partner) {
    if (TrackMapView* old = s.partner->scene_->partner) old->scene_->partner = nullptr;
    s.partner->scene_->partner = this;
  }
  recolour();
  rebuildCrossovers();
  requestRender();
}

double TrackMapView::gridValueAt(double lat_deg, double lon_deg) const {
  const gridding::Grid* g = scene_->grid.get();
  if (!g || g->cols <= 0 || g->rows <= 0 || !std::isfinite(lat_deg) || !std::isfinite(lon_deg))
    return kNaN;
  double east_m, north_m;
  gridding::toUtm({g->utm_zone, g->northern}, lat_deg, lon_deg, east_m, north_m);
  const double c = std::floor((east_m - g->west_m) / g->cell_m);
  const double r = std::floor((g->north_m - north_m) / g->cell_m);
  if (!(c >= 0 && c < g->cols && r >= 0 && r < g->rows)) return kNaN;
  return g->at(static_cast<int>(c), static_cast<int>(r));
}

QString TrackMapView::valueReadout(double east_m, double north_m) const {
  const Scene& s = *scene_;
  QStringList parts;
  if (s.grid && s.style(MapLayer::Grid).visible) {
    const LocalProjection::LatLon ll = s.projection.toGeographic(east_m, north_m);
    const double v = gridValueAt(ll.lat_deg, ll.lon_deg);
    if (std::isfinite(v)) parts << tr("grid %1").arg(valueText(v, s.grid_unit));
  }
  const int* size_px = renderer()->GetSize();
  if (!s.trackValues().empty() && s.style(MapLayer::Track).visible && size_px[1] > 0) {
    const double metres_per_px =
        2 * renderer()->GetActiveCamera()->GetParallelScale() / size_px[1] * devicePixelRatioF();
    double best = std::pow(10 * metres_per_px, 2);
    std::size_t nearest = s.trackValues().size();
    for (std::uint32_t i : s.drawn_samples) {
      const double d =
          std::pow(s.sample_east_m[i] - east_m, 2) + std::pow(s.sample_north_m[i] - north_m, 2);
      if (d < best) {
        best = d;
        nearest = i;
      }
    }
    if (nearest < s.trackValues().size() && std::isfinite(s.trackValues()[nearest]))
      parts << tr("track %1 %2")
                   .arg(channelDisplayName(s.channel),
                        valueText(s.trackValues()[nearest], s.track_unit));
  }
  return parts.join(QStringLiteral("  ·  "));
}

}  // namespace auvmag::widgets
