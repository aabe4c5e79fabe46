#pragma once
// The map's colour maps as lookup tables over 0 … 1 (ColourScale places values on them):
// viridis for the track's channels, cool-warm for the signed grid and crossover fields.

#include <vtkLookupTable.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <array>

namespace auvmag::widgets {

/// Viridis, dark to bright, over 0 … 1.
vtkSmartPointer<vtkLookupTable> makeViridis();
/// Blue – white – red over 0 … 1.
vtkSmartPointer<vtkLookupTable> makeCoolWarm();
std::array<double, 3> colourOf(vtkLookupTable* lut, double value);
/// The notice a view shows, centred, while it has nothing to draw (`text` in UTF-8).
void styleEmptyNotice(vtkTextActor* label, const char* text);

}  // namespace auvmag::widgets
