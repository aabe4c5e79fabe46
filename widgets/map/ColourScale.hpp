#pragma once
// How a map layer turns values into colours: a palette, the saturation range and a stretch
// (linear, or histogram-equalised so that each colour covers as many samples). Shared by the
// 2D map, its legends and the 3D view, so the same value has the same colour everywhere.

#include <QString>
#include <array>
#include <vector>

namespace auvmag::widgets {

enum class Palette { Viridis, CoolWarm };
enum class ColourStretch { Linear, HistogramEqualised };

class ColourScale {
 public:
  /// Invalid (no range): every value gets the palette's NaN colour.
  ColourScale() = default;
  /// The low_pct … high_pct percentiles of the finite values; histogram equalisation spreads
  /// the values inside that range evenly over the palette.
  static ColourScale fromValues(const std::vector<double>& values, double low_pct, double high_pct,
                                ColourStretch stretch, Palette palette);
  /// A linear scale over [lo, hi].
  static ColourScale linear(double lo, double hi, Palette palette);

  bool valid() const { return range_[0] <= range_[1]; }
  std::array<double, 2> range() const { return range_; }
  Palette palette() const { return palette_; }
  ColourStretch stretch() const { return stretch_; }
  /// Where `value` falls on the palette, 0 … 1 (clamped); NaN for NaN or an invalid scale.
  double position(double value) const;
  /// RGB 0 … 1 of `value`.
  std::array<double, 3> colour(double value) const;
  /// RGB 0 … 1 of the palette at t (0 … 1; NaN gives the NaN grey).
  static std::array<double, 3> paletteColour(Palette palette, double t);

 private:
  std::array<double, 2> range_{1, 0};
  Palette palette_ = Palette::Viridis;
  ColourStretch stretch_ = ColourStretch::Linear;
  /// Equalisation: kQuantiles + 1 quantiles of the values inside the range, ascending.
  std::vector<double> quantiles_;
};

/// The name a hydrographer reads for a log or product channel ("anomaly" → tr("anomaly")).
QString channelDisplayName(const QString& channel);

}  // namespace auvmag::widgets
