#include <QAction>
#include <QContextMenuEvent>
#include <QFontMetricsF>
#include <QMenu>
#include <QToolButton>
#include <algorithm>

#include "plots/TimeSeriesView.hpp"
#include "plots/TimeSeriesViewParts.hpp"
#include "render/SeriesPalette.hpp"

// TimeSeriesView's channel menu (the Channels button and the context menu): panels shown or
// hidden, and a panel added for any channel offered.

namespace auvmag::widgets {

void TimeSeriesView::setChannelChoices(std::vector<ChannelChoice> choices,
                                       std::shared_ptr<const std::vector<double>> time_s,
                                       ChannelValues values) {
  channel_choices_ = std::move(choices);
  channel_time_s_ = std::move(time_s);
  channel_values_ = std::move(values);
}

const std::vector<TimeSeriesView::ChannelChoice>& TimeSeriesView::channelChoices() const {
  return channel_choices_;
}

QMenu* TimeSeriesView::channelMenu() const { return channel_menu_; }

int TimeSeriesView::channelPanel(const QString& key) const {
  for (int p = 0; p < panelCount(); ++p)
    if (!key.isEmpty() && panels_[static_cast<std::size_t>(p)].channel == key) return p;
  return -1;
}

int TimeSeriesView::showChannel(const QString& key) {
  if (const int existing = channelPanel(key); existing >= 0) {
    setPanelVisible(existing, true);
    return existing;
  }
  const auto choice = std::find_if(channel_choices_.begin(), channel_choices_.end(),
                                   [&](const ChannelChoice& c) { return c.key == key; });
  if (choice == channel_choices_.end() || !channel_values_ || !channel_time_s_) return -1;
  const auto values = channel_values_(key);
  if (!values || values->size() != channel_time_s_->size()) return -1;
  const int added = static_cast<int>(std::count_if(
      panels_.begin(), panels_.end(), [](const Panel& p) { return !p.channel.isEmpty(); }));
  const int panel = addPanel(choice->key, choice->unit);
  panels_.back().channel = key;
  addSeries(panel, choice->key, channel_time_s_, values, okabeIto(added));
  return panel;
}

void TimeSeriesView::fillChannelMenu(QMenu& menu, int panel_under_pointer) {
  menu.clear();
  // clear() leaves the submenus; the add-channel one is made anew.
  for (QMenu* sub : menu.findChildren<QMenu*>(QString(), Qt::FindDirectChildrenOnly)) delete sub;
  if (panel_under_pointer >= 0) {
    const QString title = panels_[static_cast<std::size_t>(panel_under_pointer)].title;
    menu.addAction(tr("Hide “%1”").arg(title), this,
                   [this, panel_under_pointer] { setPanelVisible(panel_under_pointer, false); });
    menu.addSeparator();
  }
  menu.addSection(tr("Panels"));
  for (int p = 0; p < panelCount(); ++p) {
    QAction* a = menu.addAction(panels_[static_cast<std::size_t>(p)].title);
    a->setCheckable(true);
    a->setChecked(isPanelVisible(p));
    connect(a, &QAction::toggled, this, [this, p](bool on) { setPanelVisible(p, on); });
  }
  QMenu* add = menu.addMenu(tr("Add a channel of the log"));
  add->setObjectName(QStringLiteral("timeSeriesAddChannelMenu"));
  for (const ChannelChoice& c : channel_choices_) {
    if (channelPanel(c.key) >= 0) continue;
    QAction* a = add->addAction(c.unit.isEmpty() ? c.key : tr("%1 (%2)").arg(c.key, c.unit));
    a->setData(c.key);
    connect(a, &QAction::triggered, this, [this, key = c.key] { showChannel(key); });
  }
  add->setEnabled(!add->isEmpty());
}

void TimeSeriesView::contextMenuEvent(QContextMenuEvent* event) {
  QMenu menu(this);
  fillChannelMenu(menu, panelAt(event->pos()));
  menu.addSeparator();
  menu.addAction(tr("Reset view"), this, &TimeSeriesView::resetView);
  menu.exec(event->globalPos());
}

void TimeSeriesView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  placeChannelButton();
  updatePanelScroll();
}

void TimeSeriesView::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  placeChannelButton();
  updatePanelScroll();
}

void TimeSeriesView::placeChannelButton() {
  // Bottom left, beside the time axis and below the lowest value label (which may reach half a
  // line under its panel).
  const QRectF axis = timeAxisRect();
  const int top = static_cast<int>(std::ceil(axis.top() + QFontMetricsF(font()).height() / 2 + 2));
  const int w = static_cast<int>(plotLeft()) - 6;
  const int h =
      std::min(static_cast<int>(axis.bottom()) - top - 1, channel_button_->sizeHint().height());
  channel_button_->setGeometry(2, top, w, h);
}

}  // namespace auvmag::widgets
