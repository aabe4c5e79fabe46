// widgets/plots: what the analyst reads on TimeSeriesView — at least four ticks on every axis at
// any zoom, every text inside the widget and whole (English and French, at the workstation's
// sizes), headers outside the traces, depth drawn downwards, a colour-blind-safe palette, the
// read-out at the cursor, empty panels that say so, and the Channels menu adding a log column.

#define CATCH_CONFIG_RUNNER
#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QScrollBar>
#include <QTranslator>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <set>
#include <vector>

#include "io/dive_log.hpp"
#include "plots/LogChannels.hpp"
#include "plots/TimeSeriesView.hpp"
#include "render/SeriesPalette.hpp"
#include "test_output.hpp"
#include "test_series.hpp"

using auvmag::testing::sine;
using auvmag::testing::times;
using auvmag::widgets::okabeIto;
using auvmag::widgets::seriesColour;
using auvmag::widgets::SeriesRole;
using auvmag::widgets::TimeSeriesView;
using Kind = TimeSeriesView::TextItem::Kind;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kT0 = auvmag::testing::kSeriesT0_s;

std::vector<TimeSeriesView::TextItem> itemsOf(const TimeSeriesView& view, Kind kind, int panel) {
  std::vector<TimeSeriesView::TextItem> out;
  for (const auto& item : view.textItems())
    if (item.kind == kind && item.panel == panel) out.push_back(item);
  return out;
}

// Time tick labels, without the date line below them.
int timeTickCount(const TimeSeriesView& view) {
  int n = 0;
  for (const auto& item : itemsOf(view, Kind::TimeTick, -1))
    if (!item.text.startsWith(QStringLiteral("UTC"))) ++n;
  return n;
}

QString mainWindowText(const char* source) {
  return QCoreApplication::translate("auvmag::workstation::MainWindow", source);
}

// The panels the workstation shows after processing, titled as it titles them.
struct DiveView {
  TimeSeriesView view;
  std::shared_ptr<std::vector<double>> t = times(36000, 10.0);
  std::vector<QString> titles;

  DiveView() {
    const QString nT = mainWindowText("nT");
    const QString deg = mainWindowText("°");
    const auto add = [&](const char* title, const QString& unit) {
      titles.push_back(mainWindowText(title) + QStringLiteral(" (") + unit + QStringLiteral(")"));
      return view.addPanel(mainWindowText(title), unit);
    };
    int p = add("TMI", nT);
    view.addSeries(p, mainWindowText("raw TMI"), t, sine(*t, 600, 40, 48250),
                   seriesColour(SeriesRole::Raw));
    view.addSeries(p, QStringLiteral("IGRF-14"), t, sine(*t, 9000, 2, 48120),
                   seriesColour(SeriesRole::Reference));
    view.addSeries(p, mainWindowText("calibrated TMI"), t, sine(*t, 600, 10, 48130),
                   seriesColour(SeriesRole::Calibrated));
    p = add("F − ref.", nT);
    view.addSeries(p, mainWindowText("raw − %1").arg(QStringLiteral("IGRF-14")), t,
                   sine(*t, 600, 40, 130), seriesColour(SeriesRole::Raw));
    view.addSeries(p, mainWindowText("calibrated"), t, sine(*t, 600, 10, 10),
                   seriesColour(SeriesRole::Calibrated));
    view.addSeries(p, mainWindowText("filtered preview"), t, sine(*t, 600, 9, 10),
                   seriesColour(SeriesRole::FilteredPreview));
    p = add("Heading", deg);
    view.addSeries(p, mainWindowText("heading"), t, sine(*t, 1200, 170, 180),
                   seriesColour(SeriesRole::Heading));
    p = add("Attitude", deg);
    view.addSeries(p, mainWindowText("pitch"), t, sine(*t, 17, 2), seriesColour(SeriesRole::Pitch));
    view.addSeries(p, mainWindowText("roll"), t, sine(*t, 11, 1.5), seriesColour(SeriesRole::Roll));
    p = add("Depth", mainWindowText("m"));
    titles.back() += QStringLiteral(" ↓");
    view.setPanelInverted(p, true);
    view.addSeries(p, mainWindowText("depth"), t, sine(*t, 3000, 5, 40),
                   seriesColour(SeriesRole::Depth));
    view.addSeries(p, mainWindowText("seabed (depth + altitude)"), t, sine(*t, 3000, 8, 75),
                   seriesColour(SeriesRole::Seabed));
    p = add("Anomaly", nT);
    view.addSeries(p, mainWindowText("anomaly"), t, sine(*t, 600, 30),
                   seriesColour(SeriesRole::Calibrated));
  }
};

void checkLayout(const TimeSeriesView& view, const std::vector<QString>& titles) {
  const QRectF widget(0, 0, view.width(), view.height());
  const auto items = view.textItems();
  for (const auto& item : items) {
    INFO("'" << item.text.toStdString() << "' at " << item.rect.x() << ", " << item.rect.y() << " "
             << item.rect.width() << "×" << item.rect.height());
    CHECK(widget.contains(item.rect));
    CHECK(item.rect.width() > 0);
  }
  for (std::size_t a = 0; a < items.size(); ++a)
    for (std::size_t b = a + 1; b < items.size(); ++b) {
      INFO("'" << items[a].text.toStdString() << "' and '" << items[b].text.toStdString() << "'");
      CHECK_FALSE(items[a].rect.intersects(items[b].rect));
    }
  const QRectF panels_area(0, 0, view.width(), view.timeAxisRect().top());
  int whole_panels = 0;
  for (int p = 0; p < view.panelCount(); ++p) {
    // A panel scrolled partly out of view is checked once scrolled in.
    if (!panels_area.contains(view.legendRect(p).united(view.panelRect(p)))) continue;
    ++whole_panels;
    const auto title = itemsOf(view, Kind::Title, p);
    REQUIRE(title.size() == 1);
    CHECK(title.front().text == titles[static_cast<std::size_t>(p)]);  // whole, never elided
    CHECK(itemsOf(view, Kind::ValueTick, p).size() >= 4);
    for (int q = 0; q < view.panelCount(); ++q) {
      CHECK_FALSE(view.legendRect(p).intersects(view.panelRect(q)));
      for (const auto& legend : itemsOf(view, Kind::Legend, p))
        CHECK_FALSE(legend.rect.intersects(view.panelRect(q)));
    }
  }
  CHECK(whole_panels >= 3);
  CHECK(timeTickCount(view) >= 4);
}

// CIE 1976 L*a*b* of an sRGB colour (D65).
std::array<double, 3> lab(const std::array<double, 3>& linear_rgb) {
  const auto [r, g, b] = linear_rgb;
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  const auto f = [](double v) { return v > 0.008856 ? std::cbrt(v) : 7.787 * v + 16.0 / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

std::array<double, 3> linear(const QColor& c) {
  const auto lin = [](double v) {
    return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
  };
  return {lin(c.redF()), lin(c.greenF()), lin(c.blueF())};
}

// Machado, Oliveira & Fernandes (2009), severity 1: what a dichromat sees, in linear RGB.
std::array<double, 3> simulate(const std::array<double, 3>& rgb, const double (&m)[3][3]) {
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i)
    out[static_cast<std::size_t>(i)] =
        std::clamp(m[i][0] * rgb[0] + m[i][1] * rgb[1] + m[i][2] * rgb[2], 0.0, 1.0);
  return out;
}

constexpr double kIdentity[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
constexpr double kDeuteranopia[3][3] = {{0.367322, 0.860646, -0.227968},
                                        {0.280085, 0.672501, 0.047413},
                                        {-0.011820, 0.042940, 0.968881}};
constexpr double kProtanopia[3][3] = {{0.152286, 1.052583, -0.204868},
                                      {0.114503, 0.786281, 0.099216},
                                      {-0.003882, -0.048116, 1.051998}};

double deltaE(const QColor& a, const QColor& b, const double (&vision)[3][3]) {
  const auto la = lab(simulate(linear(a), vision));
  const auto lb = lab(simulate(linear(b), vision));
  return std::hypot(la[0] - lb[0], la[1] - lb[1], la[2] - lb[2]);
}

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  return Catch::Session().run(argc, argv);
}

TEST_CASE("TimeSeriesView shows at least four ticks on every axis at any zoom") {
  TimeSeriesView view;
  view.resize(900, 500);
  const auto t = times(36000, 10.0);
  view.addPanel(QStringLiteral("TMI"), QStringLiteral("nT"));
  view.addSeries(0, QStringLiteral("F"), t, sine(*t, 600, 40, 48000),
                 seriesColour(SeriesRole::Raw));
  view.addPanel(QStringLiteral("Heading"), QStringLiteral("°"));
  view.addSeries(1, QStringLiteral("heading"), t, sine(*t, 1200, 170, 180),
                 seriesColour(SeriesRole::Heading));
  struct Zoom {
    double start_s, end_s;
  };
  for (const Zoom z :
       {Zoom{kT0, kT0 + 3600}, Zoom{kT0 + 100, kT0 + 120}, Zoom{kT0 + 50, kT0 + 50.6}}) {
    view.setTimeRange(z.start_s, z.end_s);
    INFO("span " << z.end_s - z.start_s << " s");
    CHECK(timeTickCount(view) >= 4);
    std::set<QString> labels;
    for (const auto& item : itemsOf(view, Kind::TimeTick, -1)) labels.insert(item.text);
    CHECK(labels.size() == itemsOf(view, Kind::TimeTick, -1).size());  // no repeated label
    for (int p = 0; p < 2; ++p) CHECK(itemsOf(view, Kind::ValueTick, p).size() >= 4);
  }
  // Ctrl+wheel down to a few tenths of a nT.
  view.setValueRange(0, 48000.1, 48000.4);
  const auto ticks = itemsOf(view, Kind::ValueTick, 0);
  REQUIRE(ticks.size() >= 4);
  std::set<QString> distinct;
  for (const auto& item : ticks) {
    distinct.insert(item.text);
    CHECK(item.text.toDouble() >= 48000.1 - 1e-9);
    CHECK(item.text.toDouble() <= 48000.4 + 1e-9);
  }
  CHECK(distinct.size() == ticks.size());
}

TEST_CASE("Short TimeSeriesView panels still label four ticks, autoscaled or zoomed") {
  TimeSeriesView view;
  const auto t = times(200, 10.0);
  for (int p = 0; p < 8; ++p) {
    view.addPanel(QStringLiteral("P"), QStringLiteral("nT"));
    view.addSeries(p, QStringLiteral("s"), t, sine(*t, 30.0), seriesColour(SeriesRole::Raw));
  }
  view.resize(600, 560);  // eight panels at their minimum height: the view scrolls
  view.show();
  REQUIRE(view.panelsScroll());
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0, 1);
  for (int k = 0; k < 300; ++k) {
    const double lo = 48000 + 100 * unit(rng);
    const double span = std::pow(10.0, 3 * unit(rng) - 1);  // 0.1 … 100 nT
    const bool zoomed = k % 2 == 0;
    if (zoomed)
      view.setValueRange(0, lo, lo + span);
    else
      view.setSeriesValues(0, sine(*t, 5 + 20 * unit(rng), span / 2, lo));
    QString labels;
    for (const auto& item : itemsOf(view, Kind::ValueTick, 0))
      labels += item.text + QLatin1Char(' ');
    INFO((zoomed ? "zoomed to " : "autoscaled over ")
         << lo << " + " << span << " nT, shown " << view.valueRange(0).first << " … "
         << view.valueRange(0).second << ": " << labels.toStdString());
    CHECK(itemsOf(view, Kind::ValueTick, 0).size() >= 4);
    view.setValueRange(0, kNaN, kNaN);
  }
}

TEST_CASE("TimeSeriesView texts are whole and inside the widget, in English and French") {
  QTranslator french;
  const bool fr = GENERATE(false, true);
  if (fr) {
    REQUIRE(french.load(QStringLiteral("auvmag_fr"), QStringLiteral(AUVMAG_QM_DIR)));
    QCoreApplication::installTranslator(&french);
  }
  {
    DiveView dive;
    dive.view.show();  // resizes then reach the panels' scroll bar at once
    if (fr) CHECK(dive.titles.front() == QStringLiteral("Champ total (nT)"));
    // The whole window, and the part of it the time series get in the workstation.
    for (const QSize size :
         {QSize(1600, 1000), QSize(1280, 800), QSize(660, 535), QSize(520, 430)}) {
      dive.view.resize(size);
      for (const double cursor_s : {kNaN, kT0 + 1234.5}) {
        dive.view.setCursorTime(cursor_s);
        INFO((fr ? "French " : "English ") << size.width() << "×" << size.height()
                                           << (std::isnan(cursor_s) ? "" : " with a read-out"));
        checkLayout(dive.view, dive.titles);
        if (!std::isnan(cursor_s)) {
          static const auto shots =
              auvmag::testing::freshOutputDir("screenshots/time_series_layout");
          const QString name = QStringLiteral("time_series_%1_%2x%3.png")
                                   .arg(fr ? QStringLiteral("fr") : QStringLiteral("en"))
                                   .arg(size.width())
                                   .arg(size.height());
          REQUIRE(
              dive.view.grab().save(QString::fromStdString((shots / name.toStdString()).string())));
        }
        if (dive.view.panelsScroll()) {
          auto* scroll = dive.view.findChild<QScrollBar*>(QStringLiteral("timeSeriesPanelScroll"));
          REQUIRE(scroll != nullptr);
          scroll->setValue(scroll->maximum());
          checkLayout(dive.view, dive.titles);
          CHECK(dive.view.panelRect(5).bottom() <= dive.view.timeAxisRect().top());
          scroll->setValue(0);
        }
      }
      // The whole window's height holds all six panels without scrolling.
      if (size.height() >= 800) CHECK_FALSE(dive.view.panelsScroll());
    }
  }
  QCoreApplication::removeTranslator(&french);
}

TEST_CASE("TimeSeriesView draws depth positive down") {
  DiveView dive;
  dive.view.resize(900, 800);
  const int depth = 4;
  REQUIRE(dive.view.isPanelInverted(depth));
  CHECK(dive.view.yForValue(depth, 45.0) > dive.view.yForValue(depth, 35.0));
  CHECK(dive.view.yForValue(0, 48260.0) < dive.view.yForValue(0, 48240.0));  // others up
  // The deepest tick label is the lowest one.
  const auto labels = itemsOf(dive.view, Kind::ValueTick, depth);
  REQUIRE(labels.size() >= 4);
  for (std::size_t i = 1; i < labels.size(); ++i)
    CHECK(labels[i].text.toDouble() > labels[i - 1].text.toDouble());
  for (std::size_t i = 1; i < labels.size(); ++i)
    CHECK(labels[i].rect.center().y() > labels[i - 1].rect.center().y());
  CHECK(itemsOf(dive.view, Kind::Title, depth).front().text.endsWith(QStringLiteral("↓")));
}

TEST_CASE("The series palette is distinct, for colour-blind eyes too") {
  for (int a = 0; a < 7; ++a)
    for (int b = a + 1; b < 7; ++b) {
      INFO("okabeIto(" << a << ") and okabeIto(" << b << ")");
      CHECK(deltaE(okabeIto(a), okabeIto(b), kIdentity) > 25);
    }
  // Series that share a panel in the workstation.
  const std::vector<std::vector<SeriesRole>> panels = {
      {SeriesRole::Raw, SeriesRole::Reference, SeriesRole::Calibrated},
      {SeriesRole::Raw, SeriesRole::Calibrated, SeriesRole::FilteredPreview},
      {SeriesRole::Pitch, SeriesRole::Roll},
      {SeriesRole::Depth, SeriesRole::Seabed}};
  for (const auto& roles : panels)
    for (std::size_t a = 0; a < roles.size(); ++a)
      for (std::size_t b = a + 1; b < roles.size(); ++b) {
        const QColor ca = seriesColour(roles[a]), cb = seriesColour(roles[b]);
        INFO(ca.name().toStdString() << " and " << cb.name().toStdString());
        CHECK(deltaE(ca, cb, kIdentity) > 40);
        CHECK(deltaE(ca, cb, kDeuteranopia) > 40);
        CHECK(deltaE(ca, cb, kProtanopia) > 40);
      }
}

TEST_CASE("TimeSeriesView reads every series out at the cursor") {
  TimeSeriesView view;
  view.resize(900, 500);
  const auto t = times(6000, 10.0);
  auto v = sine(*t, 100.0, 50.0, 48000.0);
  for (std::size_t i = 3000; i < 3100; ++i) (*v)[i] = kNaN;
  view.addPanel(QStringLiteral("TMI"), QStringLiteral("nT"));
  const int s = view.addSeries(0, QStringLiteral("raw"), t, v, seriesColour(SeriesRole::Raw));
  view.addPanel(QStringLiteral("Heading"), QStringLiteral("°"));
  const int h = view.addSeries(1, QStringLiteral("heading"), t, sine(*t, 300, 90, 180),
                               seriesColour(SeriesRole::Heading));
  const double at = (*t)[1234];
  CHECK(view.valueAt(s, at) == (*v)[1234]);
  CHECK(view.valueAt(s, at + 0.03) == (*v)[1234]);  // the nearest sample, 0.1 s apart
  CHECK(view.valueAt(s, at + 0.07) == (*v)[1235]);
  CHECK(std::isnan(view.valueAt(s, (*t)[3050])));      // no value there
  CHECK(std::isnan(view.valueAt(s, t->back() + 60)));  // beyond the data
  view.setCursorTime(at);
  // "raw 48012.345 nT": the span of ~100 nT shows three decimals... of a thousandth of it.
  const QString expected = QStringLiteral("raw %1 nT").arg((*v)[1234], 0, 'f', 1);
  CHECK(view.legendText(s) == expected);
  CHECK(view.legendText(h).startsWith(QStringLiteral("heading ")));
  CHECK(view.legendText(h).endsWith(QStringLiteral(" °")));
  bool shown = false;
  for (const auto& item : itemsOf(view, Kind::Legend, 0)) shown = shown || item.text == expected;
  CHECK(shown);
  view.setCursorTime((*t)[3050]);
  CHECK(view.legendText(s) == QStringLiteral("raw"));
}

TEST_CASE("A TimeSeriesView panel without values says so instead of drawing an empty axis") {
  TimeSeriesView view;
  view.resize(900, 500);
  const auto t = times(6000, 10.0);
  auto anomaly = sine(*t, 100.0, 30.0);
  for (std::size_t i = 2000; i < 4000; ++i) (*anomaly)[i] = kNaN;  // a FoM, not processed
  view.addPanel(QStringLiteral("TMI"), QStringLiteral("nT"));
  view.addSeries(0, QStringLiteral("raw"), t, sine(*t, 100.0, 5, 48000),
                 seriesColour(SeriesRole::Raw));
  const int p = view.addPanel(QStringLiteral("Anomaly"), QStringLiteral("nT"));
  view.setPanelEmptyText(p, QStringLiteral("No anomaly here"));
  view.addSeries(p, QStringLiteral("anomaly"), t, anomaly, seriesColour(SeriesRole::Calibrated));
  CHECK(view.panelHasData(p));
  CHECK(itemsOf(view, Kind::Message, p).empty());
  view.setTimeRange((*t)[2500], (*t)[3500]);
  CHECK_FALSE(view.panelHasData(p));
  CHECK(itemsOf(view, Kind::ValueTick, p).empty());
  const auto message = itemsOf(view, Kind::Message, p);
  REQUIRE(message.size() == 1);
  CHECK(message.front().text == QStringLiteral("No anomaly here"));
  CHECK(view.panelRect(p).contains(message.front().rect));
  CHECK(itemsOf(view, Kind::ValueTick, 0).size() >= 4);
}

TEST_CASE("The Channels menu adds a panel for a log column, and hides and shows panels") {
  auto log = std::make_shared<auvmag::io::DiveLog>();
  const auto t = times(2000, 10.0);
  log->time_s = *t;
  log->mag_x_nT = *sine(*t, 50.0, 20000.0, 1000.0);
  log->mag_y_nT = *sine(*t, 70.0, 15000.0);
  log->mag_z_nT = *sine(*t, 90.0, 40000.0);
  log->temp_degC = *sine(*t, 500.0, 0.5, 11.0);
  TimeSeriesView view;
  view.resize(900, 600);
  view.addPanel(QStringLiteral("TMI"), QStringLiteral("nT"));
  view.addSeries(0, QStringLiteral("raw"), t, sine(*t, 100.0), seriesColour(SeriesRole::Raw));
  auvmag::widgets::offerLogChannels(view, log);
  std::set<QString> keys;
  for (const auto& c : view.channelChoices()) keys.insert(c.key);
  CHECK(keys == std::set<QString>{QStringLiteral("mag_x"), QStringLiteral("mag_y"),
                                  QStringLiteral("mag_z"), QStringLiteral("temp"),
                                  QStringLiteral("mag_total")});

  QMenu* menu = view.channelMenu();
  REQUIRE(menu != nullptr);
  emit menu->aboutToShow();
  auto* add = menu->findChild<QMenu*>(QStringLiteral("timeSeriesAddChannelMenu"));
  REQUIRE(add != nullptr);
  QAction* mag_x = nullptr;
  for (QAction* a : add->actions())
    if (a->data().toString() == QStringLiteral("mag_x")) mag_x = a;
  REQUIRE(mag_x != nullptr);
  CHECK(mag_x->text() == QStringLiteral("mag_x (nT)"));
  mag_x->trigger();
  const int panel = view.channelPanel(QStringLiteral("mag_x"));
  REQUIRE(panel == 1);
  REQUIRE(view.seriesCount() == 2);
  const auto values = view.seriesValues(1);
  REQUIRE(values);
  CHECK(*values == log->mag_x_nT);
  CHECK(itemsOf(view, Kind::Title, panel).front().text == QStringLiteral("mag_x (nT)"));
  CHECK(view.valueAt(1, (*t)[321]) == log->mag_x_nT[321]);

  // Offered once: the menu now lists it among the panels, where unchecking hides it.
  emit menu->aboutToShow();
  add = menu->findChild<QMenu*>(QStringLiteral("timeSeriesAddChannelMenu"));
  for (QAction* a : add->actions()) CHECK(a->data().toString() != QStringLiteral("mag_x"));
  QAction* toggle = nullptr;
  for (QAction* a : menu->actions())
    if (a->isCheckable() && a->text() == QStringLiteral("mag_x")) toggle = a;
  REQUIRE(toggle != nullptr);
  CHECK(toggle->isChecked());
  toggle->setChecked(false);
  CHECK_FALSE(view.isPanelVisible(panel));
  CHECK(view.panelRect(panel).isEmpty());
  CHECK(view.panelRect(0).bottom() > 0.8 * view.timeAxisRect().top());  // TMI takes the room
  CHECK(view.showChannel(QStringLiteral("mag_x")) == panel);
  CHECK(view.isPanelVisible(panel));
  CHECK(view.showChannel(QStringLiteral("no_such_column")) == -1);
}
