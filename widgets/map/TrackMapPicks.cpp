// TrackMapView's detected targets: numbered discs and linear features' traces, coloured by the
// analyst's verdict, the selected one ringed in white; and which one a click lands on.

#include <vtkCellData.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "map/TrackMapScene.hpp"

namespace auvmag::widgets {
namespace {

constexpr int kDiscSides = 20;
constexpr double kClickSlack_px = 4;

void setUp2D(vtkPolyData* data, vtkPolyDataMapper2D* mapper, vtkActor2D* actor, bool cell_colours,
             vtkRenderer* ren) {
  mapper->SetInputData(data);
  if (cell_colours) {
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
  } else {
    mapper->ScalarVisibilityOff();
  }
  actor->SetMapper(mapper);
  ren->AddActor2D(actor);
}

void addColour(vtkUnsignedCharArray* colours, const std::array<double, 3>& rgb) {
  const unsigned char c[3] = {static_cast<unsigned char>(std::lround(255 * rgb[0])),
                              static_cast<unsigned char>(std::lround(255 * rgb[1])),
                              static_cast<unsigned char>(std::lround(255 * rgb[2]))};
  colours->InsertNextTypedTuple(c);
}

void disc(vtkPoints* points, vtkCellArray* discs, vtkCellArray* outlines,
          const std::array<double, 2>& centre, double r) {
  std::vector<vtkIdType> ids;
  for (int k = 0; k < kDiscSides; ++k) {
    const double a = 2 * M_PI * k / kDiscSides;
    ids.push_back(
        points->InsertNextPoint(centre[0] + r * std::cos(a), centre[1] + r * std::sin(a), 0));
  }
  discs->InsertNextCell(kDiscSides, ids.data());
  ids.push_back(ids.front());
  outlines->InsertNextCell(kDiscSides + 1, ids.data());
}

double segmentDistance(const std::array<double, 2>& p, const std::array<double, 2>& a,
                       const std::array<double, 2>& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len2 = dx * dx + dy * dy;
  const double t =
      len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy);
}

// The layer's size, but smaller while the discs would overlap at this zoom (the median disc
// keeps clear of its nearest neighbour), as the crossovers' markers do; never below 3 px.
double discRadius(const std::vector<std::array<double, 2>>& centres, double size_px, double dpr) {
  std::vector<double> nearest;
  for (std::size_t i = 0; i < centres.size(); ++i) {
    double d = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < centres.size(); ++j)
      if (j != i)
        d = std::min(d, std::hypot(centres[i][0] - centres[j][0], centres[i][1] - centres[j][1]));
    nearest.push_back(d);
  }
  if (nearest.empty()) return size_px;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return std::clamp(0.45 * nearest[nearest.size() / 2], 3 * dpr, size_px);
}

// At overview zoom the discs crowd and their numbers would cover each other: a number is shown
// where its disc has room (no other within kLabelRoom_px) and on the selected target.
constexpr double kLabelRoom_px = 24;

void showClearLabels(TrackMapScene& s, bool visible, double room_px) {
  const auto& at = s.pick_display;
  for (std::size_t i = 0; i < at.size(); ++i) {
    bool room = true;
    for (std::size_t j = 0; j < at.size() && room; ++j)
      room = j == i || std::hypot(at[i][0] - at[j][0], at[i][1] - at[j][1]) >= room_px;
    s.pick_labels[i]->SetVisibility(visible && (room || s.picks[i].id == s.selected_pick));
  }
}

}  // namespace

void drawPicks(TrackMapScene& s, vtkRenderer* ren, double dpr) {
  const LayerStyle& style = s.style(MapLayer::Targets);
  std::vector<std::array<double, 2>> centres;
  for (const MapPick& pick : s.picks)
    centres.push_back(toDisplay(ren, s.projection, pick.lat_deg, pick.lon_deg));
  const double r = discRadius(centres, style.size_px * dpr, dpr);
  s.pick_radius_px = r;
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto discs = vtkSmartPointer<vtkCellArray>::New();
  auto outlines = vtkSmartPointer<vtkCellArray>::New();
  auto disc_colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  disc_colours->SetNumberOfComponents(3);
  auto trace_points = vtkSmartPointer<vtkPoints>::New();
  auto traces = vtkSmartPointer<vtkCellArray>::New();
  auto trace_colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  trace_colours->SetNumberOfComponents(3);
  s.pick_display.assign(s.picks.size(), {});
  s.pick_trace_display.assign(s.picks.size(), {});
  for (std::size_t i = 0; i < s.picks.size(); ++i) {
    const MapPick& pick = s.picks[i];
    const auto& centre = centres[i];
    s.pick_display[i] = centre;
    std::vector<vtkIdType> ids;
    for (const auto& [lat, lon] : pick.trace_deg) {
      const auto p = toDisplay(ren, s.projection, lat, lon);
      s.pick_trace_display[i].push_back(p);
      ids.push_back(trace_points->InsertNextPoint(p[0], p[1], 0));
    }
    if (ids.size() >= 2) {
      traces->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
      addColour(trace_colours, pick.id == s.selected_pick ? kForeground : pick.colour);
    }
    if (pick.id == s.selected_pick) {
      disc(points, discs, outlines, centre, r + 4 * dpr);
      addColour(disc_colours, {1, 1, 1});
    }
    disc(points, discs, outlines, centre, r);
    addColour(disc_colours, pick.colour);
    vtkTextActor* label = s.pick_labels[i];
    label->GetTextProperty()->SetFontSize(static_cast<int>(13 * dpr));
    // Below left, clear of the selection's ring and of a known target's name (to the right).
    label->SetDisplayPosition(static_cast<int>(centre[0] - r - 2 * dpr),
                              static_cast<int>(centre[1] - r - 6 * dpr));
    label->GetTextProperty()->SetOpacity(style.opacity);
  }
  showClearLabels(s, style.visible, kLabelRoom_px * dpr);
  s.pick_discs->SetPoints(points);
  s.pick_discs->SetPolys(discs);
  s.pick_discs->GetCellData()->SetScalars(disc_colours);
  s.pick_outlines->SetPoints(points);
  s.pick_outlines->SetLines(outlines);
  s.pick_traces->SetPoints(trace_points);
  s.pick_traces->SetLines(traces);
  s.pick_traces->GetCellData()->SetScalars(trace_colours);
  for (vtkPolyData* d : {s.pick_discs.Get(), s.pick_outlines.Get(), s.pick_traces.Get()})
    d->Modified();
  const bool shown = style.visible && !s.picks.empty();
  for (vtkActor2D* a :
       {s.pick_discs_actor.Get(), s.pick_outlines_actor.Get(), s.pick_traces_actor.Get()}) {
    a->SetVisibility(shown);
    a->GetProperty()->SetOpacity(style.opacity);
  }
}

void TrackMapView::addPickActors() {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  setUp2D(s.pick_traces, s.pick_traces_mapper, s.pick_traces_actor, true, ren);
  s.pick_traces_actor->GetProperty()->SetLineWidth(3.5f);
  setUp2D(s.pick_discs, s.pick_discs_mapper, s.pick_discs_actor, true, ren);
  setUp2D(s.pick_outlines, s.pick_outlines_mapper, s.pick_outlines_actor, false, ren);
  s.pick_outlines_actor->GetProperty()->SetColor(kOutline[0], kOutline[1], kOutline[2]);
  s.pick_outlines_actor->GetProperty()->SetLineWidth(1.5f);
}

void TrackMapView::rebuildPicks() {
  Scene& s = *scene_;
  for (vtkTextActor* label : s.pick_labels) renderer()->RemoveActor2D(label);
  s.pick_labels.clear();
  for (const MapPick& pick : s.picks) {
    auto label = vtkSmartPointer<vtkTextActor>::New();
    label->SetInput(QString::number(pick.id).toUtf8().constData());
    vtkTextProperty* text = label->GetTextProperty();
    text->SetColor(kForeground[0], kForeground[1], kForeground[2]);
    text->SetFontFamilyToArial();
    text->BoldOn();
    text->ShadowOn();
    text->SetJustificationToRight();
    text->SetVerticalJustificationToCentered();
    renderer()->AddActor2D(label);
    s.pick_labels.push_back(label);
  }
  s.empty_label->SetVisibility(!s.hasContent());
  requestRender();
}

void TrackMapView::setPicks(std::vector<MapPick> picks) {
  scene_->picks = std::move(picks);
  rebuildPicks();
}

const std::vector<MapPick>& TrackMapView::picks() const { return scene_->picks; }

void TrackMapView::setSelectedPick(int id) {
  scene_->selected_pick = id;
  requestRender();
}

int TrackMapView::selectedPick() const { return scene_->selected_pick; }

int TrackMapView::pickAt(const QPointF& position) const {
  const Scene& s = *scene_;
  const double dpr = devicePixelRatioF();
  const int* size_px = renderer()->GetSize();
  const std::array<double, 2> p{position.x() * dpr, size_px[1] - 1 - position.y() * dpr};
  const double reach = s.pick_radius_px + kClickSlack_px * dpr;
  int best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < s.pick_display.size() && i < s.picks.size(); ++i) {
    double d = std::hypot(p[0] - s.pick_display[i][0], p[1] - s.pick_display[i][1]);
    const auto& trace = s.pick_trace_display[i];
    for (std::size_t k = 1; k < trace.size(); ++k)
      d = std::min(d, segmentDistance(p, trace[k - 1], trace[k]));
    if (d <= reach && d < best_d) {
      best_d = d;
      best = s.picks[i].id;
    }
  }
  return best;
}

QPointF TrackMapView::pickPosition(int id) const {
  const Scene& s = *scene_;
  const double dpr = devicePixelRatioF();
  const int* size_px = renderer()->GetSize();
  for (std::size_t i = 0; i < s.pick_display.size() && i < s.picks.size(); ++i)
    if (s.picks[i].id == id)
      return {s.pick_display[i][0] / dpr, (size_px[1] - 1 - s.pick_display[i][1]) / dpr};
  return {kNaN, kNaN};
}

}  // namespace auvmag::widgets
