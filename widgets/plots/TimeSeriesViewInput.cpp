#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "plots/TimeSeriesView.hpp"
#include "plots/TimeSeriesViewParts.hpp"

// TimeSeriesView's mouse and keyboard handling: pan, zoom, selection, interval clicks, reset.

namespace auvmag::widgets {

using time_series_view::kMinSpan_s;
using time_series_view::kNaN;
namespace {

constexpr double kMinSelection_px = 3;
constexpr double kWheelZoomPerNotch = 0.8;

}  // namespace

// ---- interaction -----------------------------------------------------------------------------

void TimeSeriesView::mousePressEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) {
    QWidget::mousePressEvent(event);
    return;
  }
  press_position_ = event->position();
  drag_x_ = press_position_.x();
  press_range_ = {t0_s_, t1_s_};
  moved_ = false;
  const bool on_axis = timeAxisRect().contains(press_position_);
  const bool in_panel = panelAt(press_position_) >= 0;
  drag_ = on_axis || (event->modifiers() & Qt::ShiftModifier) || (drag_selects_ && in_panel)
              ? Drag::Select
              : Drag::Pan;
  event->accept();
}

void TimeSeriesView::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pos = event->position();
  if (drag_ == Drag::None) {
    if (pos.x() >= plotLeft() && pos.x() <= plotLeft() + plotWidth()) {
      // The headers read the values out at this time.
      setCursorTime(timeAtX(pos.x()));
      emit cursorMoved(cursor_s_);
    }
    return;
  }
  if (std::abs(pos.x() - press_position_.x()) >= kMinSelection_px ||
      std::abs(pos.y() - press_position_.y()) >= kMinSelection_px)
    moved_ = true;
  drag_x_ = std::clamp(pos.x(), plotLeft(), plotLeft() + plotWidth());
  if (drag_ == Drag::Pan) {
    const double dt_s =
        (pos.x() - press_position_.x()) / plotWidth() * (press_range_.second - press_range_.first);
    setTimeRange(press_range_.first - dt_s, press_range_.second - dt_s);
  } else {
    update();
  }
}

void TimeSeriesView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || drag_ == Drag::None) {
    QWidget::mouseReleaseEvent(event);
    return;
  }
  const Drag drag = drag_;
  drag_ = Drag::None;
  const double x_release = std::clamp(event->position().x(), plotLeft(), plotLeft() + plotWidth());
  if (drag == Drag::Select && std::abs(x_release - press_position_.x()) >= kMinSelection_px) {
    const double a = timeAtX(press_position_.x());
    const double b = timeAtX(x_release);
    emit rangeSelected(std::min(a, b), std::max(a, b));
  } else if (!moved_) {
    click(press_position_, event->modifiers());
  }
  update();
  event->accept();
}

void TimeSeriesView::click(const QPointF& position, Qt::KeyboardModifiers modifiers) {
  if (const int marker = markerAt(position); marker >= 0) {
    emit markerClicked(marker);
    return;
  }
  if ((modifiers & Qt::ControlModifier) && marker_panel_ >= 0 &&
      panelAt(position) == marker_panel_) {
    emit markRequested(timeAtX(position.x()));
    return;
  }
  const double t = timeAtX(position.x());
  // The last interval is drawn on top, so it wins where bands overlap.
  for (int i = static_cast<int>(intervals_.size()) - 1; i >= 0; --i) {
    const Interval& iv = intervals_[static_cast<std::size_t>(i)];
    if (t >= std::min(iv.start_s, iv.end_s) && t <= std::max(iv.start_s, iv.end_s)) {
      emit intervalClicked(i);
      return;
    }
  }
}

int TimeSeriesView::markerAt(const QPointF& position) const {
  constexpr double kReach_px = 6;
  int best = -1;
  double best_d2 = kReach_px * kReach_px;
  for (std::size_t i = 0; i < markers_.size(); ++i) {
    const QPointF p = markerPosition(static_cast<int>(i));
    if (p.isNull()) continue;
    const QPointF d = p - position;
    const double d2 = d.x() * d.x() + d.y() * d.y();
    if (d2 <= best_d2) {
      best_d2 = d2;
      best = static_cast<int>(i);
    }
  }
  return best;
}

void TimeSeriesView::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  if (timeAxisRect().contains(event->position())) {
    resetView();
    return;
  }
  const int panel = panelAt(event->position());
  if (panel >= 0) setValueRange(panel, kNaN, kNaN);
}

void TimeSeriesView::zoomTimeAbout(double anchor_s, double factor) {
  const double span_s = t1_s_ - t0_s_;
  const auto [d0, d1] = dataTimeRange();
  const double max_span_s = std::isfinite(d0) ? std::max(4 * (d1 - d0), 60.0) : 86400.0;
  factor = std::clamp(factor, kMinSpan_s / span_s, std::max(1.0, max_span_s / span_s));
  setTimeRange(anchor_s - (anchor_s - t0_s_) * factor, anchor_s + (t1_s_ - anchor_s) * factor);
}

void TimeSeriesView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0) return;
  const double factor = std::pow(kWheelZoomPerNotch, notches);
  const QPointF pos = event->position();
  if (event->modifiers() & Qt::ControlModifier) {
    const int panel = panelAt(pos);
    if (panel < 0) return;
    const auto [lo, hi] = valueRange(panel);
    const double anchor = valueAtY(panel, pos.y());
    setValueRange(panel, anchor - (anchor - lo) * factor, anchor + (hi - anchor) * factor);
  } else {
    zoomTimeAbout(timeAtX(pos.x()), factor);
  }
  event->accept();
}

void TimeSeriesView::keyPressEvent(QKeyEvent* event) {
  const double span_s = t1_s_ - t0_s_;
  switch (event->key()) {
    case Qt::Key_R:
      resetView();
      break;
    case Qt::Key_Left:
      setTimeRange(t0_s_ - 0.1 * span_s, t1_s_ - 0.1 * span_s);
      break;
    case Qt::Key_Right:
      setTimeRange(t0_s_ + 0.1 * span_s, t1_s_ + 0.1 * span_s);
      break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      zoomTimeAbout(0.5 * (t0_s_ + t1_s_), kWheelZoomPerNotch);
      break;
    case Qt::Key_Minus:
      zoomTimeAbout(0.5 * (t0_s_ + t1_s_), 1 / kWheelZoomPerNotch);
      break;
    case Qt::Key_Escape:
      if (drag_ == Drag::Select) {
        drag_ = Drag::None;
        update();
      }
      break;
    default:
      QWidget::keyPressEvent(event);
  }
}

}  // namespace auvmag::widgets
