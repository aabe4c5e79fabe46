// The time series as the real MainWindow shows the bundled sample dive, in English and French at
// 1600×1000 and 1280×800: every text of the plots inside the view, whole, not over another and
// not over the traces, four labelled ticks per panel, depth drawn down, and the Channels menu
// adding the log's mag_x. MainWindow builds VTK views, hence xvfb-run.

#define CATCH_CONFIG_RUNNER
#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QSignalSpy>
#include <QTest>
#include <QTranslator>
#include <catch2/catch.hpp>

#include "Language.hpp"
#include "MainWindow.hpp"
#include "plots/TimeSeriesView.hpp"
#include "test_output.hpp"
#include "workstation_testing.hpp"

using auvmag::widgets::TimeSeriesView;
using auvmag::workstation::MainWindow;
using Kind = TimeSeriesView::TextItem::Kind;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-workstation-plots-test");
  return Catch::Session().run(argc, argv);
}

namespace {

void openSample(MainWindow& window) {
  const QString dir = QStringLiteral(AUVMAG_SAMPLE_DIR);
  QSignalSpy loaded(&window, &MainWindow::logLoaded);
  window.openFiles({dir + QStringLiteral("/mag.csv"), dir + QStringLiteral("/nav.csv")});
  REQUIRE(loaded.wait(60000));
  QApplication::processEvents();
}

void checkPlotTexts(const TimeSeriesView& view) {
  const QRectF widget(0, 0, view.width(), view.height());
  const auto items = view.textItems();
  REQUIRE(!items.empty());
  int time_ticks = 0;
  for (const auto& item : items) {
    INFO("'" << item.text.toStdString() << "' at " << item.rect.x() << ", " << item.rect.y());
    CHECK(widget.contains(item.rect));
    if (item.kind == Kind::Title) CHECK_FALSE(item.text.contains(QChar(0x2026)));  // no "…"
    if (item.kind == Kind::TimeTick) ++time_ticks;
    for (int p = 0; p < view.panelCount(); ++p)
      if (item.kind == Kind::Legend || item.kind == Kind::Title)
        CHECK_FALSE(item.rect.intersects(view.panelRect(p)));
  }
  for (std::size_t a = 0; a < items.size(); ++a)
    for (std::size_t b = a + 1; b < items.size(); ++b) {
      INFO("'" << items[a].text.toStdString() << "' and '" << items[b].text.toStdString() << "'");
      CHECK_FALSE(items[a].rect.intersects(items[b].rect));
    }
  CHECK(time_ticks >= 5);  // four ticks and the date
  // Panels scrolled out of the view, wholly or in part, are not labelled; every one on screen
  // has four labels.
  const QRectF panels_area(0, 0, view.width(), view.timeAxisRect().top());
  int on_screen = 0;
  for (int p = 0; p < view.panelCount(); ++p) {
    if (!panels_area.contains(view.panelRect(p))) continue;
    ++on_screen;
    int labels = 0;
    for (const auto& item : items) labels += item.kind == Kind::ValueTick && item.panel == p;
    INFO("panel " << p);
    CHECK(labels >= 4);
  }
  CHECK(on_screen >= 3);
}

}  // namespace

TEST_CASE("The workstation's time series are readable in English and French at two sizes") {
  const QString language = GENERATE(QStringLiteral("en"), QStringLiteral("fr"));
  REQUIRE(auvmag::workstation::installTranslators(*qApp, language) == language);
  {
    MainWindow window;
    window.setInteractive(false);
    window.show();
    REQUIRE(QTest::qWaitForWindowExposed(&window));
    openSample(window);
    TimeSeriesView* view = window.timeSeries();
    REQUIRE(view->panelCount() >= 5);
    CHECK_FALSE(view->panelsScroll());
    for (const QSize size : {QSize(1600, 1000), QSize(1280, 800)}) {
      window.resize(size);
      QApplication::processEvents();
      view->setCursorTime(0.5 * (view->timeRange().first + view->timeRange().second));
      INFO(language.toStdString() << " " << size.width() << "×" << size.height() << ", view "
                                  << view->width() << "×" << view->height());
      checkPlotTexts(*view);
      static const auto shots = auvmag::testing::freshOutputDir("screenshots/workstation_plots");
      const QString name = QStringLiteral("workstation_%1_%2x%3.png")
                               .arg(language)
                               .arg(size.width())
                               .arg(size.height());
      REQUIRE(window.grab().save(QString::fromStdString((shots / name.toStdString()).string())));
    }

    // Depth: the panel titled with "↓", larger depths lower.
    int depth = -1;
    for (int p = 0; p < view->panelCount(); ++p)
      if (view->isPanelInverted(p)) depth = p;
    REQUIRE(depth >= 0);
    CHECK(view->yForValue(depth, 30.0) > view->yForValue(depth, 10.0));

    // The Channels menu adds a panel with the log's own mag_x.
    QMenu* menu = view->channelMenu();
    emit menu->aboutToShow();
    auto* add = menu->findChild<QMenu*>(QStringLiteral("timeSeriesAddChannelMenu"));
    REQUIRE(add != nullptr);
    QAction* mag_x = nullptr;
    for (QAction* a : add->actions())
      if (a->data().toString() == QStringLiteral("mag_x")) mag_x = a;
    REQUIRE(mag_x != nullptr);
    const int series = view->seriesCount();
    mag_x->trigger();
    REQUIRE(view->channelPanel(QStringLiteral("mag_x")) >= 0);
    REQUIRE(view->seriesCount() == series + 1);
    CHECK(*view->seriesValues(series) == window.log()->mag_x_nT);
  }
  for (QTranslator* t : qApp->findChildren<QTranslator*>()) {
    QCoreApplication::removeTranslator(t);
    delete t;
  }
}
