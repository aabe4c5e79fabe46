#pragma once
// The map's colour maps and colour bars: viridis for the track's channels, cool-warm for the
// signed grid and crossover fields. MapColourBars.cpp also holds TrackMapView's own bars and
// their stacking in the view's right-hand column.

#include <vtkLookupTable.h>
#include <vtkScalarBarActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <array>

namespace auvmag::widgets {

/// Viridis, dark to bright; `reversed`: bright to dark.
vtkSmartPointer<vtkLookupTable> makeViridis(bool reversed = false);
vtkSmartPointer<vtkLookupTable> makeCoolWarm();
/// A lookup-table range for [lo, hi]: a constant still needs a non-empty one.
void setTableRange(vtkLookupTable* lut, double lo, double hi);
std::array<double, 3> colourOf(vtkLookupTable* lut, double value);
/// A vertical bar in the map's style, hidden until layoutColourBars shows it.
void styleColourBar(vtkScalarBarActor* bar, vtkLookupTable* lut);
/// The notice a view shows, centred, while it has nothing to draw (`text` in UTF-8).
void styleEmptyNotice(vtkTextActor* label, const char* text);

}  // namespace auvmag::widgets
