#include "map/MapColourBars.hpp"

#include <vtkColorTransferFunction.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <algorithm>

namespace auvmag::widgets {

// Viridis (matplotlib), eight evenly spaced stops: perceptually uniform and readable by
// colour-blind users, unlike a rainbow.
vtkSmartPointer<vtkLookupTable> makeViridis() {
  static const double stops[8][3] = {{0x44, 0x01, 0x54}, {0x46, 0x32, 0x7e}, {0x36, 0x5c, 0x8d},
                                     {0x27, 0x7f, 0x8e}, {0x1f, 0xa1, 0x87}, {0x4a, 0xc1, 0x6d},
                                     {0xa0, 0xda, 0x39}, {0xfd, 0xe7, 0x25}};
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
  lut->SetTableRange(0, 1);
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
  lut->SetTableRange(0, 1);
  lut->Build();
  return lut;
}

std::array<double, 3> colourOf(vtkLookupTable* lut, double value) {
  double rgb[3];
  lut->GetColor(value, rgb);
  return {rgb[0], rgb[1], rgb[2]};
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
