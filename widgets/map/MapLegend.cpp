#include "map/MapLegend.hpp"

#include <QPainter>
#include <QRegularExpression>
#include <algorithm>
#include <cmath>

#include "render/AxisTicks.hpp"

namespace auvmag::widgets {
namespace {

constexpr int kMargin = 8, kBarWidth = 14, kGap = 5, kMaxWidth = 260;
const QColor kPanel(26, 29, 35);
const QColor kText(235, 237, 242);

QColor toQColor(const std::array<double, 3>& rgb) {
  return QColor::fromRgbF(static_cast<float>(rgb[0]), static_cast<float>(rgb[1]),
                          static_cast<float>(rgb[2]));
}

// At least four round ticks; a short bar labels those it has room for a label apart.
std::vector<widgets::Tick> legendTicks(double lo, double hi, int bar_px, int label_px) {
  const int fit = std::max(2, bar_px / std::max(1, label_px) + 1);
  return valueTicks(lo, hi, std::clamp(fit, 4, 6), 4);
}

QFont titleFont(const QFont& base) {
  QFont f = base;
  f.setBold(true);
  return f;
}

}  // namespace

MapLegend::MapLegend(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);
  setMouseTracking(false);
}

void MapLegend::setEntries(std::vector<LegendEntry> entries) {
  entries_ = std::move(entries);
  update();
}

int MapLegend::neededWidth(bool one_line_titles) const {
  const QFontMetrics title(titleFont(font())), label(font());
  int width = one_line_titles ? label.averageCharWidth() * 16 : 0;
  for (const LegendEntry& e : entries_) {
    if (one_line_titles)
      width = std::max(width,
                       std::min(title.horizontalAdvance(e.title), label.averageCharWidth() * 24));
    for (const auto& swatch : e.swatches)
      width = std::max(width, kBarWidth + kGap + label.horizontalAdvance(swatch.first));
    for (const QString& word : e.title.split(QRegularExpression(QStringLiteral("\\s+"))))
      width = std::max(width, title.horizontalAdvance(word));
    if (!e.scale.valid()) continue;
    const auto range = e.scale.range();
    for (const widgets::Tick& t : valueTicks(range[0], range[1], 10))
      width = std::max(width, kBarWidth + kGap + label.horizontalAdvance(t.label));
  }
  return width + 2 * kMargin + 2;
}

int MapLegend::preferredWidth() const { return std::min(kMaxWidth, neededWidth(true)); }

double MapLegend::placeInParent(bool allowed) {
  const QWidget* host = parentWidget();
  const bool shown = allowed && !entries_.empty() && host;
  const int host_width = host ? host->width() : 0;
  // A third of a narrow view at most, but never narrower than a word or a tick label.
  const int w =
      shown ? std::max(neededWidth(false), std::min(preferredWidth(), host_width / 3)) : 0;
  if (host) setGeometry(host_width - w, 0, w, host->height());
  setVisible(shown);
  return host_width > 0 ? std::max(0.1, static_cast<double>(host_width - w) / host_width) : 1.0;
}

void MapLegend::paintOver(QImage& parent_image) {
  if (isHidden()) return;
  // The painter works in the image's device-independent pixels, as the widget does.
  QPainter painter(&parent_image);
  render(&painter, pos(), QRegion(), QWidget::DrawChildren);
}

std::vector<MapLegend::Block> MapLegend::layout() const {
  std::vector<Block> blocks;
  if (entries_.empty()) return blocks;
  const QFontMetrics title_metrics(titleFont(font())), label(font());
  const int n = static_cast<int>(entries_.size());
  const int slot = (height() - 2 * kMargin) / n;
  const int inner_width = width() - 2 * kMargin;
  for (int k = 0; k < n; ++k) {
    const LegendEntry& e = entries_[k];
    Block b;
    const int top = kMargin + k * slot;
    b.title_rect = title_metrics.boundingRect(QRect(kMargin, top, inner_width, slot),
                                              Qt::TextWordWrap | Qt::AlignLeft, e.title);
    // Half a label's height above and below the bar, so the end ticks' labels fit too.
    const int bar_top = b.title_rect.bottom() + kGap + label.height() / 2;
    const int bar_bottom = top + slot - kGap - label.height() / 2 - (k + 1 < n ? kMargin : 0);
    if (!e.swatches.empty()) {
      layOutSwatches(e, top + slot - (k + 1 < n ? kMargin : 0), b);
      blocks.push_back(b);
      continue;
    }
    b.bar = QRect(kMargin, bar_top, kBarWidth, std::max(0, bar_bottom - bar_top));
    const auto range = e.scale.range();
    if (b.bar.height() < label.height() || !e.scale.valid()) {
      blocks.push_back(b);
      continue;
    }
    int last_y = b.bar.bottom() + 2 * label.height();
    const int spacing = label.tightBoundingRect(QStringLiteral("−0123456789")).height() + 4;
    for (const widgets::Tick& t : legendTicks(range[0], range[1], b.bar.height(), spacing)) {
      const double p = e.scale.position(t.value);
      const int y = b.bar.bottom() - static_cast<int>(std::lround(p * b.bar.height()));
      b.ticks.push_back({t.value, y});
      // A short bar or an equalised scale's uneven ticks: label those that do not overprint.
      if (last_y - y < spacing) continue;
      last_y = y;
      const int x = b.bar.right() + kGap;
      b.labels.push_back({t.label, QRect(x, y - label.height() / 2,
                                         label.horizontalAdvance(t.label), label.height())});
    }
    blocks.push_back(b);
  }
  return blocks;
}

// A row per category while they fit above `bottom`; the rest are left out, the last row
// saying how many.
void MapLegend::layOutSwatches(const LegendEntry& entry, int bottom, Block& b) const {
  const QFontMetrics label(font());
  const int row = label.height() + 2;
  const int rows = std::max(0, (bottom - b.title_rect.bottom() - kGap) / row);
  const int count = static_cast<int>(entry.swatches.size());
  const int shown = count <= rows ? count : std::max(0, rows - 1);
  int y = b.title_rect.bottom() + kGap;
  for (int i = 0; i < shown; ++i, y += row) {
    const int side = label.height() - 4;
    b.swatches.push_back(QRect(kMargin, y + 2, side, side));
    const QString& name = entry.swatches[i].first;
    b.labels.push_back({name, QRect(kMargin + kBarWidth + kGap, y, label.horizontalAdvance(name),
                                    label.height())});
  }
  if (shown < count && rows > 0) {
    const QString more = tr("… %n more", nullptr, count - shown);
    b.labels.push_back({more, QRect(kMargin + kBarWidth + kGap, y, label.horizontalAdvance(more),
                                    label.height())});
  }
}

std::vector<MapLegend::Text> MapLegend::texts() const {
  std::vector<Text> all;
  const std::vector<Block> blocks = layout();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    all.push_back({entries_[k].title, blocks[k].title_rect});
    all.insert(all.end(), blocks[k].labels.begin(), blocks[k].labels.end());
  }
  return all;
}

std::vector<double> MapLegend::tickValues(std::size_t entry) const {
  const std::vector<Block> blocks = layout();
  std::vector<double> values;
  if (entry < blocks.size())
    for (const Tick& t : blocks[entry].ticks) values.push_back(t.value);
  return values;
}

void MapLegend::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), kPanel);
  const std::vector<Block> blocks = layout();
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    const Block& b = blocks[k];
    const LegendEntry& e = entries_[k];
    p.setPen(kText);
    p.setFont(titleFont(font()));
    p.drawText(b.title_rect, Qt::TextWordWrap | Qt::AlignLeft, e.title);
    p.setFont(font());
    for (std::size_t i = 0; i < b.swatches.size(); ++i) {
      p.fillRect(b.swatches[i], e.swatches[i].second);
      p.setPen(kText);
      p.drawText(b.labels[i].rect, Qt::AlignLeft | Qt::AlignVCenter, b.labels[i].text);
    }
    if (!e.swatches.empty()) {
      for (std::size_t i = b.swatches.size(); i < b.labels.size(); ++i)
        p.drawText(b.labels[i].rect, Qt::AlignLeft | Qt::AlignVCenter, b.labels[i].text);
      continue;
    }
    if (b.bar.height() <= 0) continue;
    // The bar reads the palette linearly from bottom (0) to top (1); an equalised scale moves
    // the ticks, not the colours.
    for (int y = b.bar.top(); y <= b.bar.bottom(); ++y) {
      const double t = static_cast<double>(b.bar.bottom() - y) / std::max(1, b.bar.height());
      p.setPen(toQColor(ColourScale::paletteColour(e.scale.palette(), t)));
      p.drawLine(b.bar.left(), y, b.bar.right(), y);
    }
    p.setPen(kText);
    p.drawRect(b.bar.adjusted(0, 0, -1, 0));
    p.setFont(font());
    for (const Tick& t : b.ticks) p.drawLine(b.bar.right() - 3, t.y, b.bar.right() + 2, t.y);
    for (const Text& label : b.labels)
      p.drawText(label.rect, Qt::AlignLeft | Qt::AlignVCenter, label.text);
  }
}

}  // namespace auvmag::widgets
