#include <QDateTime>
#include <QFontMetricsF>
#include <algorithm>
#include <cmath>
#include <vector>

#include "plots/TimeSeriesView.hpp"
#include "plots/TimeSeriesViewParts.hpp"
#include "render/AxisTicks.hpp"

// Where TimeSeriesView's texts go: each panel's header (title, legend and read-out), its tick
// labels or its empty-panel message, and the time axis labels. Painting draws exactly these,
// and textItems() lists them, so a layout test checks what the analyst sees.

namespace auvmag::widgets {

using time_series_view::kMinTicks;
namespace {

constexpr double kSwatch_px = 14;
constexpr double kHeaderInset_px = 4;
constexpr double kEntryGap_px = 12;

// Enough decimals to read a value to about a thousandth of the panel's span.
int readoutDecimals(std::pair<double, double> range) {
  const double span = range.second - range.first;
  if (!(span > 0)) return 1;
  return std::clamp(3 - static_cast<int>(std::floor(std::log10(span))), 0, 6);
}

bool overlaps(const QRectF& a, const QRectF& b, double margin_px) {
  return a.adjusted(-margin_px, -margin_px, margin_px, margin_px).intersects(b);
}

// 1, 2, 2.5 or 5 × 10^k: labels every 0.6 or 4 units read badly.
bool isNiceStep(double step) {
  const double decade = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double mantissa = step / decade;
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (std::abs(mantissa - m) < 1e-6) return true;
  return false;
}

// The difference of two ticks near 48 000 nT carries the rounding of both: back to the exact
// 1-2-2.5-5 step, so ranges snapped to its multiples land on the ticks.
double exactStep(double difference) {
  const double decade = std::pow(10.0, std::floor(std::log10(difference) + 1e-9));
  double best = decade;
  for (const double m : {1.0, 2.0, 2.5, 5.0, 10.0})
    if (std::abs(difference - m * decade) < std::abs(difference - best)) best = m * decade;
  return best;
}

// Digits have no descenders: a value label is as tall as a digit, centred on its tick.
double digitHeight(const QFontMetricsF& fm) { return std::ceil(fm.capHeight()) + 2; }

// The labels of every `stride`-th tick from `phase`, centred on their ticks (those at the ends
// reach half a digit beyond the plot, into the left margin).
template <typename Layout, typename Labels>
void labelTicks(const Layout& layout, const std::vector<Tick>& ticks, std::size_t phase,
                std::size_t stride, const QFontMetricsF& fm, Labels& labels) {
  const double h = digitHeight(fm);
  for (std::size_t i = phase; i < ticks.size(); i += stride) {
    const double w = fm.horizontalAdvance(ticks[i].label);
    const double y = layout.y(ticks[i].value);
    labels.push_back({QRectF(layout.plot.left() - 6 - w, y - h / 2, w, h), ticks[i].label});
  }
}

// The ticks and labels of a panel: among the 1-2-5 steps giving at least kMinTicks ticks, the
// one whose labels, every k-th tick so they do not touch, are the most (then the widest apart).
// Returns the step between labels.
template <typename Layout>
double layoutValueAxis(Layout& layout, const QFontMetricsF& fm) {
  const auto [lo, hi] = layout.y_range;
  const double need_px = digitHeight(fm) + 0.5;
  std::size_t best_count = 0;
  double best_label_step_px = 0;
  double label_step = 0;
  for (int max_ticks = kMinTicks; max_ticks <= 3 * kMinTicks; ++max_ticks) {
    std::vector<Tick> ticks = valueTicks(lo, hi, max_ticks, kMinTicks);
    if (ticks.size() < 2) continue;
    const double spacing_px = std::abs(layout.y(ticks[1].value) - layout.y(ticks[0].value));
    const double step = exactStep(ticks[1].value - ticks[0].value);
    auto stride = static_cast<std::size_t>(std::max(1.0, std::ceil(need_px / spacing_px)));
    while (!isNiceStep(step * static_cast<double>(stride))) ++stride;
    // The phase labelling the most ticks, the rounder values on a tie.
    std::size_t phase = 0, count = 0;
    for (std::size_t p = 0; p < std::min(stride, ticks.size()); ++p) {
      const std::size_t n = (ticks.size() - p + stride - 1) / stride;
      const double ratio = ticks[p].value / (step * static_cast<double>(stride));
      if (n > count || (n == count && std::abs(ratio - std::round(ratio)) < 1e-6)) {
        phase = p;
        count = n;
      }
    }
    const double label_step_px = spacing_px * static_cast<double>(stride);
    const bool better = std::min<std::size_t>(count, kMinTicks) > best_count ||
                        (std::min<std::size_t>(count, kMinTicks) == best_count &&
                         label_step_px > best_label_step_px);
    if (!better) continue;
    best_count = std::min<std::size_t>(count, kMinTicks);
    best_label_step_px = label_step_px;
    label_step = step * static_cast<double>(stride);
    layout.labels.clear();
    labelTicks(layout, ticks, phase, stride, fm, layout.labels);
    layout.ticks = std::move(ticks);
  }
  return label_step;
}

}  // namespace

QString TimeSeriesView::readoutValue(int series, int decimals) const {
  const double v = valueAt(series, cursor_s_);
  if (!std::isfinite(v)) return {};
  return QString::number(v, 'f', decimals);
}

QString TimeSeriesView::legendText(int series) const {
  if (series < 0 || series >= seriesCount()) return {};
  const Series& s = series_[static_cast<std::size_t>(series)];
  const QString value = readoutValue(series, readoutDecimals(valueRange(s.panel)));
  if (value.isEmpty()) return s.name;
  const QString& unit = panels_[static_cast<std::size_t>(s.panel)].unit;
  return s.name + QLatin1Char(' ') + value + (unit.isEmpty() ? QString() : QLatin1Char(' ') + unit);
}

std::pair<double, double> TimeSeriesView::labelledRange(int panel,
                                                        std::pair<double, double> range) const {
  PanelLayout trial;
  trial.plot = panelRect(panel);
  trial.inverted = isPanelInverted(panel);
  const QFontMetricsF fm(font());
  // A short panel: widen the range to the labels beyond its ends, and by one more label where
  // that still makes fewer than four; the widened range may pick another step, so check again.
  for (int attempt = 0; attempt < 3; ++attempt) {
    trial.y_range = range;
    trial.labels.clear();
    const double label_step = layoutValueAxis(trial, fm);
    if (trial.labels.size() >= static_cast<std::size_t>(kMinTicks) || !(label_step > 0)) break;
    double lo = std::floor(range.first / label_step + 1e-9) * label_step;
    double hi = std::ceil(range.second / label_step - 1e-9) * label_step;
    if ((hi - lo) / label_step < kMinTicks - 1.5) hi += label_step;
    if ((hi - lo) / label_step < kMinTicks - 1.5) lo -= label_step;
    range = {lo, hi};
  }
  return range;
}

TimeSeriesView::PanelLayout TimeSeriesView::layoutPanel(int panel) const {
  const QFontMetricsF fm(font());
  const Panel& p = panels_[static_cast<std::size_t>(panel)];
  PanelLayout layout;
  layout.panel = panel;
  layout.plot = panelRect(panel);
  layout.header = legendRect(panel);
  layout.inverted = p.inverted;
  layout.y_range = valueRange(panel);
  layout.has_data = panelHasData(panel);
  const QRectF& r = layout.plot;
  if (layout.has_data) {
    layoutValueAxis(layout, fm);
  } else {
    const QString text = p.empty_text.isEmpty() ? tr("No values in this time range") : p.empty_text;
    const QString shown = fm.elidedText(text, Qt::ElideRight, std::max(0.0, r.width() - 8));
    const double w = fm.horizontalAdvance(shown);
    layout.message = {
        QRectF(r.center().x() - w / 2, r.center().y() - fm.height() / 2, w, fm.height()), shown};
  }
  layoutHeader(panel, layout.header, layout);
  return layout;
}

void TimeSeriesView::layoutHeader(int panel, const QRectF& header, PanelLayout& layout) const {
  const QFontMetricsF fm(font());
  const Panel& p = panels_[static_cast<std::size_t>(panel)];
  QString title = p.unit.isEmpty() ? p.title : tr("%1 (%2)").arg(p.title, p.unit);
  if (p.inverted) title += QStringLiteral(" ↓");
  const double right = header.right() - kHeaderInset_px;
  const double room = right - plotLeft();
  // The title is cut only when it alone would not leave half the header to the legend.
  title = fm.elidedText(title, Qt::ElideRight, std::max(20.0, 0.5 * room));
  const double title_w = fm.horizontalAdvance(title);
  const double text_top = header.bottom() - fm.height() - 1;
  // Over the plot, clear of the value labels that reach up from the plot's top.
  layout.title = {QRectF(plotLeft(), text_top, title_w, fm.height()), title};

  std::vector<int> shown;
  for (int i = 0; i < seriesCount(); ++i) {
    const Series& s = series_[static_cast<std::size_t>(i)];
    if (s.panel == panel && s.visible) shown.push_back(i);
  }
  double x = layout.title.rect.right() + 2 * kEntryGap_px;
  const double per_entry_extra = kSwatch_px + 4 + kEntryGap_px;
  const double per_entry =
      shown.empty() ? 0 : (right - x) / static_cast<double>(shown.size()) - per_entry_extra;
  // Too long for one line: shorten the names, then drop the unit (the title has it), then the
  // names; the values stay whole.
  std::vector<QString> texts;
  const int decimals = readoutDecimals(layout.y_range);
  for (int level = 0; level < 4; ++level) {
    texts.clear();
    double needed = 0;
    for (const int i : shown) {
      const QString& name = series_[static_cast<std::size_t>(i)].name;
      const QString value = readoutValue(i, decimals);
      QString tail;
      if (!value.isEmpty()) {
        tail = QLatin1Char(' ') + value;
        if (level < 2 && !p.unit.isEmpty()) tail += QLatin1Char(' ') + p.unit;
      }
      QString text = name + tail;
      if (level > 0) {
        const double name_budget = std::max(12.0, per_entry - fm.horizontalAdvance(tail));
        text = fm.elidedText(name, Qt::ElideRight, name_budget) + tail;
      }
      if (level == 3 && !value.isEmpty()) text = value;
      texts.push_back(text);
      needed += per_entry_extra + fm.horizontalAdvance(text);
    }
    if (x + needed <= right) break;
  }
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const Series& s = series_[static_cast<std::size_t>(shown[k])];
    const double w = fm.horizontalAdvance(texts[k]);
    // A very narrow view: the entries that still do not fit are left out, not clipped.
    if (x + kSwatch_px + 4 + w > right) break;
    const double mid_y = text_top + fm.height() / 2;
    layout.entries.push_back({QRectF(x, mid_y - 1, kSwatch_px, 2),
                              {QRectF(x + kSwatch_px + 4, text_top, w, fm.height()), texts[k]},
                              s.colour});
    x += per_entry_extra + w;
  }
}

TimeSeriesView::TimeAxisLayout TimeSeriesView::layoutTimeAxis() const {
  const QFontMetricsF fm(font());
  TimeAxisLayout axis;
  axis.rect = timeAxisRect();
  const double w = axis.rect.width();
  const double usual_w = fm.horizontalAdvance(QStringLiteral("00:00:00")) + 24;
  axis.ticks = timeTicks(t0_s_, t1_s_, std::max(2, static_cast<int>(w / usual_w)), kMinTicks);
  double widest = 0;
  for (const Tick& t : axis.ticks) widest = std::max(widest, fm.horizontalAdvance(t.label));
  if ((widest + 12) * static_cast<double>(axis.ticks.size()) > w)
    axis.ticks =
        timeTicks(t0_s_, t1_s_, std::max(2, static_cast<int>(w / (widest + 12))), kMinTicks);
  const double label_top = axis.rect.top() + 6;
  for (const Tick& t : axis.ticks) {
    const double lw = fm.horizontalAdvance(t.label);
    // Right of the Channels button, inside the widget.
    const double min_left = plotLeft() - 2;
    const double left =
        std::clamp(xForTime(t.value) - lw / 2, min_left, std::max(min_left, width() - lw));
    const QRectF rect(left, label_top, lw, fm.height());
    if (!axis.labels.empty() && overlaps(axis.labels.back().rect, rect, 2)) continue;
    axis.labels.push_back({rect, t.label});
  }
  const QDateTime start =
      QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(std::floor(t0_s_ * 1000.0)), Qt::UTC);
  const QString date = tr("UTC %1").arg(start.toString(QStringLiteral("yyyy-MM-dd")));
  axis.date = {
      QRectF(axis.rect.left(), label_top + fm.height(), fm.horizontalAdvance(date), fm.height()),
      date};
  return axis;
}

std::vector<TimeSeriesView::TextItem> TimeSeriesView::textItems() const {
  std::vector<TextItem> items;
  using Kind = TextItem::Kind;
  const QRectF area = panelsArea();
  for (int p = 0; p < panelCount(); ++p) {
    if (!isPanelVisible(p)) continue;
    const PanelLayout layout = layoutPanel(p);
    // A panel scrolled partly out of view: the analyst scrolls to read it.
    if (layout.header.top() < area.top() - 0.5 || layout.plot.bottom() > area.bottom() + 0.5)
      continue;
    items.push_back({Kind::Title, p, layout.title.rect, layout.title.text});
    for (const auto& e : layout.entries)
      items.push_back({Kind::Legend, p, e.label.rect, e.label.text});
    for (const auto& l : layout.labels) items.push_back({Kind::ValueTick, p, l.rect, l.text});
    if (!layout.has_data)
      items.push_back({Kind::Message, p, layout.message.rect, layout.message.text});
  }
  const TimeAxisLayout axis = layoutTimeAxis();
  for (const auto& l : axis.labels) items.push_back({Kind::TimeTick, -1, l.rect, l.text});
  items.push_back({Kind::TimeTick, -1, axis.date.rect, axis.date.text});
  return items;
}

}  // namespace auvmag::widgets
