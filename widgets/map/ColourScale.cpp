#include "map/ColourScale.hpp"

#include <QCoreApplication>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "display/map_geometry.hpp"
#include "map/MapColourBars.hpp"

namespace auvmag::widgets {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// 256 bins: as many as the palettes' table entries, so equalisation loses no colour.
constexpr std::size_t kQuantiles = 256;

vtkLookupTable* paletteTable(Palette palette) {
  // Built once: the palettes never change, and every layer of every view samples them.
  static const vtkSmartPointer<vtkLookupTable> viridis = makeViridis();
  static const vtkSmartPointer<vtkLookupTable> cool_warm = makeCoolWarm();
  return palette == Palette::Viridis ? viridis.Get() : cool_warm.Get();
}

}  // namespace

ColourScale ColourScale::fromValues(const std::vector<double>& values, double low_pct,
                                    double high_pct, ColourStretch stretch, Palette palette) {
  ColourScale s;
  s.palette_ = palette;
  s.stretch_ = stretch;
  const auto range = display::percentileRange(values, low_pct, high_pct);
  if (!(range[0] <= range[1])) return s;
  s.range_ = range;
  if (stretch != ColourStretch::HistogramEqualised || range[0] == range[1]) return s;
  std::vector<double> inside;
  inside.reserve(values.size());
  for (double v : values)
    if (std::isfinite(v)) inside.push_back(std::clamp(v, range[0], range[1]));
  std::sort(inside.begin(), inside.end());
  s.quantiles_.resize(kQuantiles + 1);
  for (std::size_t k = 0; k <= kQuantiles; ++k) {
    const double rank = static_cast<double>(k) / kQuantiles * (inside.size() - 1);
    const auto i = static_cast<std::size_t>(rank);
    const std::size_t j = std::min(i + 1, inside.size() - 1);
    s.quantiles_[k] = inside[i] + (rank - i) * (inside[j] - inside[i]);
  }
  return s;
}

ColourScale ColourScale::linear(double lo, double hi, Palette palette) {
  ColourScale s;
  s.palette_ = palette;
  if (lo <= hi) s.range_ = {lo, hi};
  return s;
}

double ColourScale::position(double value) const {
  if (!valid() || std::isnan(value)) return kNaN;
  const double lo = range_[0], hi = range_[1];
  if (hi == lo) return 0.5;
  if (value <= lo) return 0;
  if (value >= hi) return 1;
  const double v = value;
  if (quantiles_.empty()) return (v - lo) / (hi - lo);
  // The empirical distribution function, linear between quantiles; a run of equal quantiles
  // (many equal values) maps to the middle of its run.
  const auto upper = std::upper_bound(quantiles_.begin(), quantiles_.end(), v);
  const auto lower = std::lower_bound(quantiles_.begin(), quantiles_.end(), v);
  const double n = static_cast<double>(quantiles_.size() - 1);
  if (lower != upper) {
    const double first = lower - quantiles_.begin(), last = (upper - quantiles_.begin()) - 1;
    return 0.5 * (first + last) / n;
  }
  const std::size_t k =
      std::clamp<std::size_t>(upper - quantiles_.begin(), 1, quantiles_.size() - 1);
  const double a = quantiles_[k - 1], b = quantiles_[k];
  return (k - 1 + (b > a ? (v - a) / (b - a) : 0.0)) / n;
}

std::array<double, 3> ColourScale::colour(double value) const {
  return paletteColour(palette_, position(value));
}

std::array<double, 3> ColourScale::paletteColour(Palette palette, double t) {
  return colourOf(paletteTable(palette), t);
}

QString channelDisplayName(const QString& channel) {
  static const char* const kContext = "auvmag::widgets::ColourScale";
  static const std::map<QString, const char*> names = {
      {QStringLiteral("lat"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "latitude")},
      {QStringLiteral("lon"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "longitude")},
      {QStringLiteral("depth"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "depth")},
      {QStringLiteral("altitude"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "altitude")},
      {QStringLiteral("heading"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "heading")},
      {QStringLiteral("pitch"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "pitch")},
      {QStringLiteral("roll"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "roll")},
      {QStringLiteral("temp"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "temperature")},
      {QStringLiteral("time"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "time")},
      {QStringLiteral("f_ref"),
       QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "reference field")},
      {QStringLiteral("mag_total"),
       QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "total field (raw)")},
      {QStringLiteral("tmi_cal"),
       QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "calibrated TMI")},
      {QStringLiteral("tmi_filt"),
       QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "filtered TMI")},
      {QStringLiteral("anomaly"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "anomaly")},
      {QStringLiteral("anomaly_raw"),
       QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "anomaly before calibration")},
      {QStringLiteral("residual_raw"),
       QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "raw − reference")},
      {QStringLiteral("residual_cal"),
       QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "calibrated − reference")},
      {QStringLiteral("tmi_raw"), QT_TRANSLATE_NOOP("auvmag::widgets::ColourScale", "raw TMI")},
  };
  const auto it = names.find(channel);
  return it == names.end() ? channel : QCoreApplication::translate(kContext, it->second);
}

}  // namespace auvmag::widgets
