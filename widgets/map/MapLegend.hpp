#pragma once
// The legends of a map view, in a column of their own beside the data: for each coloured
// layer its full title (layer, field, units), a colour bar and round 1-2-5 ticks, or for a
// layer of categories a swatch and a name each. Drawn with
// QPainter and laid out with the widget's font metrics, so every text fits inside the widget
// in any language.

#include <QColor>
#include <QImage>
#include <QRect>
#include <QString>
#include <QWidget>
#include <utility>
#include <vector>

#include "map/ColourScale.hpp"

namespace auvmag::widgets {

struct LegendEntry {
  QString title;  ///< e.g. "Track: anomaly (nT)"
  ColourScale scale;
  /// A layer of categories (a campaign's dives) instead of a scale: a swatch and a name each.
  std::vector<std::pair<QString, QColor>> swatches;
};

class MapLegend : public QWidget {
  Q_OBJECT

 public:
  explicit MapLegend(QWidget* parent = nullptr);

  void setEntries(std::vector<LegendEntry> entries);
  const std::vector<LegendEntry>& entries() const { return entries_; }
  /// The width the entries like: short titles on one line, long ones wrapped at words.
  int preferredWidth() const;
  /// Shows the legend (if `allowed` and it has entries) as a full-height column at the right
  /// of its parent, at most a third of its width unless a word or tick label needs more;
  /// returns the share of the parent's width left to the data beside it.
  double placeInParent(bool allowed);

  struct Text {
    QString text;
    QRect rect;  ///< where it is drawn, widget coordinates
  };
  /// Paints the legend, if shown, over an image of its parent (e.g. the parent's grabbed GL
  /// framebuffer, which child widgets are not part of).
  void paintOver(QImage& parent_image);

  /// Every text as drawn at the widget's current size: titles and tick labels.
  std::vector<Text> texts() const;
  /// The tick values of one entry as drawn, ascending.
  std::vector<double> tickValues(std::size_t entry) const;

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  struct Tick {
    double value;
    int y;
  };
  struct Block {
    QRect title_rect, bar;
    std::vector<Tick> ticks;
    std::vector<Text> labels;
    std::vector<QRect> swatches;  ///< parallel to the entry's swatches that fit
  };
  std::vector<Block> layout() const;
  void layOutSwatches(const LegendEntry& entry, int bottom, Block& block) const;
  /// The widest word of the titles and tick label, and with one_line_titles the short titles.
  int neededWidth(bool one_line_titles) const;

  std::vector<LegendEntry> entries_;
};

}  // namespace auvmag::widgets
