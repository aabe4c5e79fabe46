#pragma once
// TrackMapView's state and VTK pipeline (its private Scene), shared by the files that make up
// the view: TrackMapView.cpp (the interface, the camera), TrackMapScene.cpp (track, grid,
// crossovers, targets), TrackMapLayers.cpp (layer styles, legends, shared scales, read-out),
// TrackMapOverlays.cpp (north arrow, scale bar, symbols) and TrackMapInteraction.cpp
// (navigation, lasso, the map point under the cursor). Only widgets/map includes it.

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkImageData.h>
#include <vtkLookupTable.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTexture.h>

#include <QPointF>
#include <QString>
#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "display/map_geometry.hpp"
#include "io/log_channels.hpp"
#include "map/ColourScale.hpp"
#include "map/MapColourBars.hpp"
#include "map/MapLegend.hpp"
#include "map/TrackMapView.hpp"

namespace auvmag::widgets {

using display::MapPoint;
using display::percentileRange;
using display::pointsInside;
using geodesy::LocalProjection;
using io::ChannelInfo;
using io::channelValues;
using io::numericChannels;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::array<double, 3> kBackground{0.13, 0.15, 0.18};
const std::array<double, 3> kForeground{0.92, 0.93, 0.95};
const std::array<double, 3> kTargetColour{0.96, 0.30, 0.92};
const std::array<double, 3> kMarkerColour{1.00, 0.60, 0.05};
const std::array<double, 3> kOutline{0.05, 0.05, 0.07};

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
  /// Polygons as filled cells and as closed outlines over the same points.
  void setGeometry(vtkPoints* points, vtkCellArray* polygons, vtkCellArray* outlines) {
    for (vtkPolyData* data : {fill.Get(), outline.Get()}) data->SetPoints(points);
    fill->SetPolys(polygons);
    outline->SetLines(outlines);
    fill->Modified();
    outline->Modified();
  }
};

/// The coarse track's largest gap on screen between two drawn points (logical px).
constexpr double kCoarseMaxGap_px = 4;

struct TrackMapScene {
  std::shared_ptr<const io::DiveLog> log;
  LocalProjection projection;
  std::vector<ChannelInfo> channels;
  QString channel;
  std::array<double, 2> range{kNaN, kNaN};
  bool fit_on_resize = true;  ///< until the user navigates, a resize refits the track
  /// east min, east max, north min, north max of the positioned samples (min > max: none)
  std::array<double, 4> extent_m{1, 0, 1, 0};

  vtkNew<vtkPolyData> track;
  /// The same points and colours as a coarser line, for views where the fine one's points lie
  /// closer together than kCoarseMaxGap_px: as readable, for a fraction of the segments.
  vtkNew<vtkPolyData> track_coarse;
  double coarse_spacing_m = 0;
  vtkNew<vtkPolyDataMapper> track_mapper;
  vtkNew<vtkActor> track_actor;
  /// A wider neutral line under the track, so both ends of the colour map stand out from
  /// the background (the dark viridis end would otherwise merge with it).
  vtkNew<vtkPolyDataMapper> halo_mapper;
  vtkNew<vtkActor> halo_actor;
  /// The mappers see each value's position on its palette (0 … 1): the scales do the
  /// stretching, the tables only hold the palettes.
  vtkSmartPointer<vtkLookupTable> lut = makeViridis();
  ColourScale track_scale;
  /// The colour channel, one value per sample: shared with whoever gave it, as extra channels
  /// of a day-long dive are 6 MB each and the document holds them already.
  std::shared_ptr<const std::vector<double>> track_values;
  const std::vector<double>& trackValues() const {
    static const std::vector<double> none;
    return track_values ? *track_values : none;
  }
  QString track_unit;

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
  std::array<LayerStyle, kMapLayerCount> styles{
      TrackMapView::defaultLayerStyle(MapLayer::Track),
      TrackMapView::defaultLayerStyle(MapLayer::Grid),
      TrackMapView::defaultLayerStyle(MapLayer::Crossovers),
      TrackMapView::defaultLayerStyle(MapLayer::Targets)};
  const LayerStyle& style(MapLayer layer) const { return styles[static_cast<int>(layer)]; }

  struct ExtraChannel {
    QString name, unit;
    std::shared_ptr<const std::vector<double>> values;
  };
  std::vector<ExtraChannel> extras;
  double saturation_low_pct = 2, saturation_high_pct = 98;
  ColourStretch stretch = ColourStretch::Linear;
  MapLegend* legend = nullptr;  ///< a child widget, owned by the view
  bool legend_visible = true;
  TrackMapView* partner = nullptr;  ///< shares the track and crossover scales
  bool syncing = false;             ///< recolouring on behalf of the partner

  std::shared_ptr<const gridding::Grid> grid;
  QString grid_field, grid_unit;
  std::array<double, 2> grid_range{kNaN, kNaN};
  std::array<double, 4> grid_extent_m{1, 0, 1, 0};
  /// The grid as one RGBA image, a texel per cell (NaN cells transparent), on a mesh of a few
  /// hundred exactly projected nodes: a frame draws a texture, not a quad per cell.
  vtkNew<vtkPolyData> grid_mesh;
  vtkNew<vtkImageData> grid_image;
  vtkNew<vtkTexture> grid_texture;
  vtkNew<vtkPolyDataMapper> grid_mapper;
  vtkNew<vtkActor> grid_actor;
  ColourScale grid_scale;
  bool hill_shading = false;
  std::size_t grid_finite_cells = 0;
  std::vector<double> grid_shade;  ///< per grid value, its hill-shade factor

  std::vector<crossovers::Crossing> crossings;
  QString crossover_field;
  std::array<double, 2> crossover_range{kNaN, kNaN};
  /// The median distance from a crossing to its nearest neighbour (m; infinite below two).
  double crossover_spacing_m = std::numeric_limits<double>::infinity();
  vtkNew<vtkPolyData> crossover_points;
  vtkNew<vtkPolyDataMapper> crossover_mapper;
  vtkNew<vtkActor> crossover_actor;
  vtkNew<vtkPolyDataMapper> crossover_outline_mapper;
  vtkNew<vtkActor> crossover_outline_actor;
  vtkSmartPointer<vtkLookupTable> crossover_lut = makeCoolWarm();
  ColourScale crossover_scale;

  /// A campaign's dives (TrackMapDives.cpp): all in one line set coloured per point, and the
  /// selected one again over them, wider, on a light halo.
  std::vector<DiveTrack> dive_tracks;
  int selected_dive = -1;
  std::array<double, 4> dives_extent_m{1, 0, 1, 0};
  std::vector<std::array<double, 4>> dive_extent_m;  ///< per dive
  vtkNew<vtkPolyData> dives, selected_dive_line;
  vtkNew<vtkPolyDataMapper> dives_mapper, selected_dive_mapper, selected_halo_mapper;
  vtkNew<vtkActor> dives_actor, selected_dive_actor, selected_halo_actor;

  std::vector<io::Target> targets;
  ScreenShape target_symbols;
  std::vector<vtkSmartPointer<vtkTextActor>> target_labels;

  /// Detected targets (TrackMapPicks.cpp): traces, the selection's ring, the discs and their
  /// outlines as 2D overlays with a colour per cell, and the numbers.
  std::vector<MapPick> picks;
  int selected_pick = 0;
  double pick_radius_px = 0;  ///< the discs' radius at the last render (device pixels)
  vtkNew<vtkPolyData> pick_traces, pick_discs, pick_outlines;
  vtkNew<vtkPolyDataMapper2D> pick_traces_mapper, pick_discs_mapper, pick_outlines_mapper;
  vtkNew<vtkActor2D> pick_traces_actor, pick_discs_actor, pick_outlines_actor;
  std::vector<vtkSmartPointer<vtkTextActor>> pick_labels;
  /// Display positions (VTK pixels, origin bottom left) of each pick's centre and trace at the
  /// last render, for pickAt().
  std::vector<std::array<double, 2>> pick_display;
  std::vector<std::vector<std::array<double, 2>>> pick_trace_display;
  QPointF press_position{-1e9, -1e9};

  double marker_lat_deg = kNaN, marker_lon_deg = kNaN;
  ScreenShape marker;
  ScreenShape north_arrow;
  vtkNew<vtkTextActor> north_label;

  bool lasso_mode = false, lasso_active = false;
  std::vector<MapPoint> lasso;
  vtkNew<vtkPolyData> lasso_line;
  vtkNew<vtkPolyDataMapper> lasso_mapper;
  vtkNew<vtkActor> lasso_actor;

  /// The cleaning overlay (TrackMapCleaning.cpp), kept geographic so that a new projection
  /// places it again.
  std::vector<std::vector<std::pair<double, double>>> mask_polygons_deg;
  std::vector<std::uint32_t> masked_samples, spike_samples;
  vtkNew<vtkPolyData> mask_lines, masked_track, spike_points;
  vtkNew<vtkPolyDataMapper> mask_lines_mapper, masked_track_mapper, spike_points_mapper;
  vtkNew<vtkActor> mask_lines_actor, masked_track_actor, spike_points_actor;
  std::size_t masked_track_points = 0;

  vtkSmartPointer<vtkCamera> observed_camera;
  unsigned long camera_observer = 0;
  bool painting = false;

  /// Values of the named channel, extra channels first (empty if none has it).
  std::shared_ptr<const std::vector<double>> valuesOf(const QString& name, QString* unit) const {
    for (const ExtraChannel& e : extras)
      if (e.name == name) {
        if (unit) *unit = e.unit;
        return e.values;
      }
    if (!log) return nullptr;
    for (const ChannelInfo& c : channels)
      if (QString::fromStdString(c.name) == name) {
        if (unit) *unit = QString::fromStdString(c.unit);
        return std::make_shared<const std::vector<double>>(channelValues(*log, c.name));
      }
    return nullptr;
  }
  bool hasContent() const {
    return (log && log->hasPosition()) || grid || !crossings.empty() || !targets.empty() ||
           !picks.empty() || !dive_tracks.empty();
  }
};

/// A geographic point in the renderer's display pixels (origin bottom left).
inline std::array<double, 2> toDisplay(vtkRenderer* ren, const LocalProjection& projection,
                                       double lat_deg, double lon_deg) {
  const auto en = projection.toLocal(lat_deg, lon_deg);
  ren->SetWorldPoint(en.east_m, en.north_m, 0, 1);
  ren->WorldToDisplay();
  double d[3];
  ren->GetDisplayPoint(d);
  return {d[0], d[1]};
}

/// The track line at the renderer's current zoom: the coarse one while its gaps stay within
/// kCoarseMaxGap_px, the fine one beyond. Called before each render.
void updateTrackDetail(TrackMapScene& s, vtkRenderer* ren, double device_pixel_ratio);
/// The detected targets at the renderer's current view (TrackMapPicks.cpp), before each render.
void drawPicks(TrackMapScene& s, vtkRenderer* ren, double device_pixel_ratio);

}  // namespace auvmag::widgets
