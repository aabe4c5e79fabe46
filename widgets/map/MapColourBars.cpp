#include "map/MapColourBars.hpp"

#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "map/TrackMapScene.hpp"

namespace auvmag::widgets {

// Viridis (matplotlib), eight evenly spaced stops: perceptually uniform and readable by
// colour-blind users, unlike a rainbow.
vtkSmartPointer<vtkLookupTable> makeViridis(bool reversed) {
  static const double stops[8][3] = {{0x44, 0x01, 0x54}, {0x46, 0x32, 0x7e}, {0x36, 0x5c, 0x8d},
                                     {0x27, 0x7f, 0x8e}, {0x1f, 0xa1, 0x87}, {0x4a, 0xc1, 0x6d},
                                     {0xa0, 0xda, 0x39}, {0xfd, 0xe7, 0x25}};
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  const int n = 256;
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const double t = 7.0 * (reversed ? n - 1 - i : i) / (n - 1);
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

void TrackMapView::addColourBars() {
  Scene& s = *scene_;
  vtkRenderer* ren = renderer();
  styleColourBar(s.colour_bar, s.lut);
  ren->AddActor2D(s.colour_bar);

  styleColourBar(s.grid_bar, s.grid_lut);
  ren->AddActor2D(s.grid_bar);

  styleColourBar(s.crossover_bar, s.crossover_lut);
  ren->AddActor2D(s.crossover_bar);
}

void TrackMapView::layoutColourBars() {
  Scene& s = *scene_;
  const bool track_bar = s.track_visible && s.range[0] <= s.range[1];
  const bool grid_bar = s.grid && s.grid_range[0] <= s.grid_range[1];
  const bool crossover_bar = !s.crossings.empty() && s.crossover_range[0] <= s.crossover_range[1];
  std::vector<vtkScalarBarActor*> shown;
  for (auto [bar, visible] :
       {std::pair{s.colour_bar.Get(), track_bar}, std::pair{s.grid_bar.Get(), grid_bar},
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

void styleEmptyNotice(vtkTextActor* label, const char* text) {
  label->SetInput(text);
  label->GetTextProperty()->SetColor(0.62, 0.65, 0.70);
  label->GetTextProperty()->SetFontSize(16);
  label->GetTextProperty()->SetFontFamilyToArial();
  label->GetTextProperty()->SetJustificationToCentered();
  label->GetTextProperty()->SetVerticalJustificationToCentered();
  label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
  label->GetPositionCoordinate()->SetValue(0.5, 0.5);
}

}  // namespace auvmag::widgets
