#include "render/SeriesPalette.hpp"

#include <algorithm>
#include <iterator>

namespace auvmag::widgets {
namespace {

const QColor kBlue(0, 114, 178);
const QColor kOrange(230, 159, 0);
const QColor kBluishGreen(0, 158, 115);
const QColor kVermillion(213, 94, 0);
const QColor kReddishPurple(204, 121, 167);
const QColor kSkyBlue(86, 180, 233);
const QColor kBlack(0, 0, 0);

}  // namespace

QColor okabeIto(int index) {
  static const QColor colours[] = {kBlue,          kOrange,  kBluishGreen, kVermillion,
                                   kReddishPurple, kSkyBlue, kBlack};
  const int n = static_cast<int>(std::size(colours));
  return colours[((index % n) + n) % n];
}

QColor diveColour(int index) {
  const int i = std::max(0, index);
  const QColor base = okabeIto(i % 6);
  switch ((i / 6) % 3) {
    case 1:
      return base.lighter(150);
    case 2:
      return base.darker(130);
    default:
      return base;
  }
}

QColor seriesColour(SeriesRole role) {
  switch (role) {
    case SeriesRole::Raw:
      return kOrange;
    case SeriesRole::Calibrated:
      return kBlue;
    case SeriesRole::Reference:
      return kBlack;
    case SeriesRole::FilteredPreview:
      return kBluishGreen;
    case SeriesRole::Heading:
      return kReddishPurple;
    case SeriesRole::Pitch:
      return kBlue;
    case SeriesRole::Roll:
      return kVermillion;
    case SeriesRole::Depth:
      return kBlue;
    case SeriesRole::Seabed:
      return kOrange;
  }
  return kBlack;
}

}  // namespace auvmag::widgets
