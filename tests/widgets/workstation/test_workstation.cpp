// The workstation under a real X server (xvfb-run): loading through the MainWindow's job, the
// track drawn where the projection puts it, cancel keeping the GUI responsive, and a bad file
// reported with its location.

#define CATCH_CONFIG_RUNNER
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCommand.h>
#include <vtkCoordinate.h>
#include <vtkNew.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>

#include <GeographicLib/LocalCartesian.hpp>
#include <QApplication>
#include <QComboBox>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QFileInfo>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTest>
#include <QTimer>
#include <QUrl>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "MainWindow.hpp"
#include "display/map_geometry.hpp"
#include "jobs/Job.hpp"
#include "map/TrackMapView.hpp"
#include "summary/LogSummaryWidget.hpp"
#include "test_output.hpp"
#include "workstation_testing.hpp"

using auvmag::widgets::Job;
using auvmag::widgets::TrackMapView;
using auvmag::workstation::MainWindow;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-workstation-test");
  return Catch::Session().run(argc, argv);
}

namespace {

// The test cases run in one process: each folder is emptied once, at its first use.
QString outputPath(const QString& name) {
  static const std::filesystem::path dir = auvmag::testing::freshOutputDir("workstation");
  return QString::fromStdString(dir.string()) + QLatin1Char('/') + name;
}

QString screenshotPath(const QString& name) {
  static const std::filesystem::path dir =
      auvmag::testing::freshOutputDir("screenshots/workstation");
  return QString::fromStdString(dir.string()) + QLatin1Char('/') + name;
}

// The L-shaped test dive: 400 m east along the first leg, then 300 m north, 10 Hz, depth
// 10 → 60 m linearly. Positions from GeographicLib's exact local-Cartesian inverse.
constexpr double kLat0_deg = 43.05, kLon0_deg = 5.95;
constexpr int kEastSamples = 200, kNorthSamples = 150;
constexpr int kSamples = kEastSamples + kNorthSamples + 1;
constexpr double kStartTime_s = 1714554000.0;  // 2024-05-01T09:00:00Z

struct TrackPoint {
  double east_m, north_m, lat_deg, lon_deg, depth_m;
};

std::vector<TrackPoint> lTrack() {
  const GeographicLib::LocalCartesian frame(kLat0_deg, kLon0_deg, 0);
  std::vector<TrackPoint> track;
  for (int i = 0; i < kSamples; ++i) {
    const double east_m = i <= kEastSamples ? 2.0 * i : 400.0;
    const double north_m = i <= kEastSamples ? 0.0 : 2.0 * (i - kEastSamples);
    double lat, lon, h;
    frame.Reverse(east_m, north_m, 0, lat, lon, h);
    track.push_back({east_m, north_m, lat, lon, 10.0 + 50.0 * i / (kSamples - 1)});
  }
  return track;
}

QString writeLTrackCsv() {
  const QString path = outputPath(QStringLiteral("l_track.csv"));
  std::ofstream out(path.toStdString());
  out << "# L-shaped test dive written by tests/widgets/workstation/test_workstation.cpp\n";
  out << "time,lat,lon,depth,mag_x,mag_y,mag_z\n";
  char row[256];
  const std::vector<TrackPoint> track = lTrack();
  for (int i = 0; i < kSamples; ++i) {
    const TrackPoint& p = track[i];
    std::snprintf(row, sizeof row, "%.1f,%.9f,%.9f,%.3f,%.1f,%.1f,%.1f\n", kStartTime_s + 0.1 * i,
                  p.lat_deg, p.lon_deg, p.depth_m, 21000.0 + i, 1500.0, 41000.0);
    out << row;
  }
  return path;
}

QString writeLargeCsv(int rows) {
  const QString path = outputPath(QStringLiteral("large_%1.csv").arg(rows));
  std::string text = "time,lat,lon,depth,heading,mag_x,mag_y,mag_z\n";
  text.reserve(static_cast<std::size_t>(rows) * 80);
  char row[256];
  for (int i = 0; i < rows; ++i) {
    const int n =
        std::snprintf(row, sizeof row, "%.2f,%.8f,%.8f,%.2f,%.1f,%.1f,%.1f,%.1f\n",
                      kStartTime_s + 0.05 * i, kLat0_deg + 1e-6 * i, kLon0_deg + 1e-6 * i,
                      20.0 + (i % 100) * 0.1, (i % 3600) * 0.1, 21000.0 + (i % 7), 1500.0, 41000.0);
    text.append(row, static_cast<std::size_t>(n));
  }
  std::ofstream(path.toStdString(), std::ios::binary) << text;
  return path;
}

double colourDistance(QRgb a, const std::array<double, 3>& b) {
  return std::abs(qRed(a) - 255 * b[0]) + std::abs(qGreen(a) - 255 * b[1]) +
         std::abs(qBlue(a) - 255 * b[2]);
}

// World (east, north) → pixel of the grabbed framebuffer (origin top left, device pixels).
QPoint toImage(TrackMapView& view, double east_m, double north_m, const QImage& image) {
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(east_m, north_m, 0);
  const double* display = c->GetComputedDoubleDisplayValue(view.renderer());
  return {static_cast<int>(std::lround(display[0])),
          image.height() - 1 - static_cast<int>(std::lround(display[1]))};
}

// Whether some pixel within `radius` of `p` is not background.
bool drawnNear(const QImage& image, QPoint p, int radius) {
  const auto bg = TrackMapView::backgroundColour();
  for (int dy = -radius; dy <= radius; ++dy)
    for (int dx = -radius; dx <= radius; ++dx) {
      const QPoint q = p + QPoint(dx, dy);
      if (image.rect().contains(q) && colourDistance(image.pixel(q), bg) > 60) return true;
    }
  return false;
}

// The whole window as a user sees it: widgets from grab(), the GL view from its framebuffer,
// once the layout requests the window has posted (status bar, docks) are done.
QImage grabWindow(MainWindow& window) {
  QApplication::processEvents();
  QImage shot = window.grab().toImage().convertToFormat(QImage::Format_RGB32);
  TrackMapView* view = window.trackView();
  QPainter painter(&shot);
  painter.drawImage(QRect(view->mapTo(&window, QPoint(0, 0)), view->size()),
                    view->grabFramebuffer());
  return shot;
}

// The L track as a DiveLog built in memory, without the loader.
std::shared_ptr<auvmag::io::DiveLog> lTrackLog() {
  auto log = std::make_shared<auvmag::io::DiveLog>();
  for (const TrackPoint& p : lTrack()) {
    log->time_s.push_back(kStartTime_s + 0.1 * static_cast<double>(log->time_s.size()));
    log->lat_deg.push_back(p.lat_deg);
    log->lon_deg.push_back(p.lon_deg);
    log->depth_m.push_back(p.depth_m);
    log->mag_x_nT.push_back(21000);
    log->mag_y_nT.push_back(1500);
    log->mag_z_nT.push_back(41000);
  }
  return log;
}

bool loadAndWait(MainWindow& window, const QStringList& paths) {
  window.openFiles(paths);
  REQUIRE(window.currentJob() != nullptr);
  QSignalSpy succeeded(window.currentJob(), &Job::succeeded);
  QSignalSpy failed(window.currentJob(), &Job::failed);
  const bool ok = succeeded.wait(60000);
  if (!ok && !failed.isEmpty()) FAIL_CHECK(failed.at(0).at(0).toString().toStdString());
  return ok;
}

}  // namespace

TEST_CASE("An opened dive log's L-shaped track is drawn at its projected positions") {
  const QString csv = writeLTrackCsv();
  MainWindow window;
  window.resize(1280, 800);
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  QSignalSpy loaded(&window, &MainWindow::logLoaded);
  REQUIRE(loadAndWait(window, {csv}));
  CHECK(loaded.count() == 1);
  REQUIRE(window.log());
  CHECK(window.log()->size() == static_cast<std::size_t>(kSamples));

  TrackMapView& view = *window.trackView();
  // Depth colours the track by default, over the 2nd to 98th percentiles of its 10 … 60 m.
  CHECK(view.colourChannel() == QStringLiteral("depth"));
  const auto depth_range = auvmag::display::percentileRange(window.log()->depth_m, 2, 98);
  CHECK(depth_range[0] > 10.0);
  CHECK(view.colourRange()[0] == Approx(depth_range[0]).margin(1e-9));
  CHECK(view.colourRange()[1] == Approx(depth_range[1]).margin(1e-9));
  CHECK(window.colourCombo()->currentData().toString() == QStringLiteral("depth"));
  CHECK(window.summaryWidget()->fieldText(QStringLiteral("samples")) == QString::number(kSamples));

  // The local projection reproduces GeographicLib's east/north metres (centre offset aside):
  // legs of 400 m and 300 m to within 5 cm.
  const std::vector<TrackPoint> track = lTrack();
  const auto a = view.projection().toLocal(track.front().lat_deg, track.front().lon_deg);
  const auto corner =
      view.projection().toLocal(track[kEastSamples].lat_deg, track[kEastSamples].lon_deg);
  const auto b = view.projection().toLocal(track.back().lat_deg, track.back().lon_deg);
  CHECK(corner.east_m - a.east_m == Approx(400.0).margin(0.05));
  CHECK(corner.north_m - a.north_m == Approx(0.0).margin(0.05));
  CHECK(b.north_m - corner.north_m == Approx(300.0).margin(0.05));
  CHECK(b.east_m - corner.east_m == Approx(0.0).margin(0.05));

  const QImage image = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  REQUIRE(image.save(screenshotPath(QStringLiteral("track_view.png"))));
  REQUIRE(image.width() >= 400);

  // Every 10th sample's pixel (±2 px for the 3 px line) is drawn.
  int checked = 0, drawn = 0;
  for (int i = 0; i < kSamples; i += 10) {
    const auto en = view.projection().toLocal(track[i].lat_deg, track[i].lon_deg);
    const QPoint p = toImage(view, en.east_m, en.north_m, image);
    INFO("sample " << i << " at pixel " << p.x() << "," << p.y());
    CHECK(image.rect().contains(p));
    ++checked;
    if (drawnNear(image, p, 2)) ++drawn;
  }
  CHECK(drawn == checked);
  CHECK(checked == 36);

  // The track fills the view: the 400 m leg spans more than a third of the width.
  const QPoint start_px = toImage(view, a.east_m, a.north_m, image);
  const QPoint corner_px = toImage(view, corner.east_m, corner.north_m, image);
  CHECK(corner_px.x() - start_px.x() > image.width() / 3);
  CHECK(std::abs(corner_px.y() - start_px.y()) <= 1);

  // Inside the L, far from both legs, is background: a 5 × 5 grid over the north-west part.
  const auto bg = TrackMapView::backgroundColour();
  int background = 0, probes = 0;
  for (int gy = 0; gy < 5; ++gy)
    for (int gx = 0; gx < 5; ++gx) {
      const double east_m = a.east_m + 40 + 60.0 * gx;    // 40 … 280 m east of the start
      const double north_m = a.north_m + 60 + 50.0 * gy;  // 60 … 260 m north
      const QPoint p = toImage(view, east_m, north_m, image);
      ++probes;
      if (colourDistance(image.pixel(p), bg) < 6) ++background;
    }
  CHECK(background == probes);

  // Colour follows depth along viridis: the shallow start is blue-purple, the deep end
  // green-yellow.
  const auto early = view.projection().toLocal(track[15].lat_deg, track[15].lon_deg);
  const auto late =
      view.projection().toLocal(track[kSamples - 15].lat_deg, track[kSamples - 15].lon_deg);
  const QRgb early_rgb = image.pixel(toImage(view, early.east_m, early.north_m, image));
  const QRgb late_rgb = image.pixel(toImage(view, late.east_m, late.north_m, image));
  INFO("early " << qRed(early_rgb) << "," << qGreen(early_rgb) << "," << qBlue(early_rgb)
                << " late " << qRed(late_rgb) << "," << qGreen(late_rgb) << "," << qBlue(late_rgb));
  CHECK(qBlue(early_rgb) > qGreen(early_rgb));
  CHECK(qGreen(late_rgb) > 170);
  CHECK(qGreen(late_rgb) > qBlue(late_rgb) + 60);

  // Colour by time: the range is 2 % … 98 % of the log's 0 … 35 s.
  const int time_index = window.colourCombo()->findData(QStringLiteral("time"));
  REQUIRE(time_index >= 0);
  window.colourCombo()->setCurrentIndex(time_index);
  CHECK(view.colourChannel() == QStringLiteral("time"));
  CHECK(view.colourRange()[0] == Approx(0.02 * 0.1 * (kSamples - 1)).margin(1e-6));
  CHECK(view.colourRange()[1] == Approx(0.98 * 0.1 * (kSamples - 1)).margin(1e-6));
  window.colourCombo()->setCurrentIndex(window.colourCombo()->findData(QStringLiteral("depth")));

  REQUIRE(grabWindow(window).save(screenshotPath(QStringLiteral("workstation_l_track.png"))));
}

TEST_CASE("Cancelling a large load gives cancelled() and the window stays responsive") {
  const QString big = writeLargeCsv(300000);
  MainWindow window;
  window.resize(1100, 700);
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));

  window.openFiles({big});
  Job* job = window.currentJob();
  REQUIRE(job != nullptr);
  QSignalSpy cancelled(job, &Job::cancelled);
  QSignalSpy succeeded(job, &Job::succeeded);
  QSignalSpy progressed(job, &Job::progress);

  // The GUI thread is free while the worker parses: a 20 ms timer fires well within 100 ms.
  QTimer tick;
  tick.setSingleShot(true);
  QSignalSpy ticked(&tick, &QTimer::timeout);
  QElapsedTimer clock;
  clock.start();
  tick.start(20);
  REQUIRE(ticked.wait(100));
  CHECK(clock.elapsed() < 100);
  REQUIRE(job->isRunning());

  auto* cancel = window.findChild<QPushButton*>(QStringLiteral("cancelJobButton"));
  REQUIRE(cancel != nullptr);
  REQUIRE(cancel->isVisible());
  QTest::mouseClick(cancel, Qt::LeftButton);
  REQUIRE(cancelled.wait(10000));
  CHECK(succeeded.count() == 0);
  CHECK_FALSE(window.log());

  // Still usable: the next load succeeds.
  REQUIRE(loadAndWait(window, {writeLTrackCsv()}));
  CHECK(window.log()->size() == static_cast<std::size_t>(kSamples));
}

TEST_CASE("A malformed file gives failed() naming the file and line, shown in a message box") {
  const QString path = outputPath(QStringLiteral("broken_mag.csv"));
  {
    std::ofstream out(path.toStdString());
    out << "time,lat,lon,depth,mag_x,mag_y,mag_z\n"
        << "1714554000.0,43.05,5.95,10.0,x1,1500,41000\n"
        << "1714554000.1,43.05,5.95,10.0,x2,1500,41000\n";
  }
  MainWindow window;
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  window.openFiles({path});
  QSignalSpy failed(window.currentJob(), &Job::failed);
  REQUIRE(failed.wait(20000));
  const QString message = failed.at(0).at(0).toString();
  INFO(message.toStdString());
  CHECK(message.contains(QStringLiteral("broken_mag.csv:2:5")));
  CHECK_FALSE(window.log());

  QMessageBox* box = nullptr;
  for (QMessageBox* b : window.findChildren<QMessageBox*>())
    if (b->objectName() == QStringLiteral("errorBox")) box = b;
  REQUIRE(box != nullptr);
  CHECK(box->isVisible());
  CHECK(box->informativeText() == message);
  box->accept();
}

TEST_CASE("Map navigation: left drag pans, the wheel zooms about the cursor, 'r' refits") {
  TrackMapView view;
  view.resize(800, 600);
  view.setLog(lTrackLog());
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  view.grabFramebuffer();  // one frame, so the camera knows the view's size
  vtkCamera* camera = view.renderer()->GetActiveCamera();
  double f0[3];
  camera->GetFocalPoint(f0);
  const double scale0 = camera->GetParallelScale();
  const double metres_per_px = 2 * scale0 / (view.height() * view.devicePixelRatioF());

  // Dragging 100 px right and 50 px up carries the map with the pointer: the camera moves
  // 100 px west and 50 px south.
  QTest::mousePress(&view, Qt::LeftButton, Qt::NoModifier, QPoint(400, 300));
  QTest::mouseMove(&view, QPoint(450, 275));
  QTest::mouseMove(&view, QPoint(500, 250));
  QTest::mouseRelease(&view, Qt::LeftButton, Qt::NoModifier, QPoint(500, 250));
  double f1[3];
  camera->GetFocalPoint(f1);
  CHECK(f1[0] - f0[0] == Approx(-100 * metres_per_px).epsilon(0.02));
  CHECK(f1[1] - f0[1] == Approx(-50 * metres_per_px).epsilon(0.02));
  CHECK(camera->GetParallelScale() == Approx(scale0));

  // One wheel notch forward zooms in by 1.2, keeping the map point under the cursor.
  const QPointF cursor(200, 150);
  const auto before = view.mapPointAt(cursor);
  QWheelEvent wheel(cursor, view.mapToGlobal(cursor), QPoint(), QPoint(0, 120), Qt::NoButton,
                    Qt::NoModifier, Qt::NoScrollPhase, false);
  QApplication::sendEvent(&view, &wheel);
  CHECK(camera->GetParallelScale() == Approx(scale0 / 1.2));
  const auto after = view.mapPointAt(cursor);
  CHECK(after.east_m == Approx(before.east_m).margin(metres_per_px));
  CHECK(after.north_m == Approx(before.north_m).margin(metres_per_px));

  // The pointer over the track's corner reports the corner's latitude and longitude.
  const std::vector<TrackPoint> track = lTrack();
  const auto corner =
      view.projection().toLocal(track[kEastSamples].lat_deg, track[kEastSamples].lon_deg);
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(corner.east_m, corner.north_m, 0);
  const double* display = c->GetComputedDoubleDisplayValue(view.renderer());
  const double dpr = view.devicePixelRatioF();
  const QPoint corner_px(
      static_cast<int>(std::lround(display[0] / dpr)),
      static_cast<int>(std::lround((view.height() * dpr - 1 - display[1]) / dpr)));
  QSignalSpy moved(&view, &TrackMapView::cursorMoved);
  // Sent directly: without a button QTest moves the real (X server) cursor, asynchronously.
  QMouseEvent hover(QEvent::MouseMove, QPointF(corner_px), view.mapToGlobal(QPointF(corner_px)),
                    Qt::NoButton, Qt::NoButton, Qt::NoModifier);
  QApplication::sendEvent(&view, &hover);
  REQUIRE(moved.count() == 1);
  const double zoomed_m_per_px = metres_per_px / 1.2;
  CHECK(moved.at(0).at(0).toDouble() == Approx(corner.east_m).margin(zoomed_m_per_px));
  CHECK(moved.at(0).at(1).toDouble() == Approx(corner.north_m).margin(zoomed_m_per_px));
  // 1e-5° of latitude is 1.11 km / 100 = 11 m; the pointer is within a pixel (< 1 m).
  CHECK(moved.at(0).at(2).toDouble() == Approx(track[kEastSamples].lat_deg).margin(1e-5));
  CHECK(moved.at(0).at(3).toDouble() == Approx(track[kEastSamples].lon_deg).margin(1.5e-5));

  // 'r' (through the key translation and the map style) restores the fitted view.
  QTest::keyClick(&view, Qt::Key_R);
  double f2[3];
  camera->GetFocalPoint(f2);
  CHECK(f2[0] == Approx(f0[0]).margin(1e-6));
  CHECK(f2[1] == Approx(f0[1]).margin(1e-6));
  CHECK(camera->GetParallelScale() == Approx(scale0));
}

TEST_CASE("Missing positions break the track; NaN values stay out of the colour range") {
  auto log = lTrackLog();
  // No position for samples 90…110 (180…220 m along the first leg); no depth for the first 20.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int i = 90; i <= 110; ++i) log->lat_deg[i] = log->lon_deg[i] = nan;
  for (int i = 0; i < 20; ++i) log->depth_m[i] = nan;
  TrackMapView view;
  view.resize(900, 600);
  view.setLog(log);
  view.setSaturationPercentiles(0, 100);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  CHECK(view.colourRange()[0] == Approx(log->depth_m[20]));
  CHECK(view.colourRange()[1] == Approx(60.0));
  CHECK_FALSE(view.setColourChannel(QStringLiteral("heading")));  // not in this log
  CHECK(view.colourChannel() == QStringLiteral("depth"));
  CHECK(view.availableChannels() ==
        QStringList({"time", "lat", "lon", "depth", "mag_x", "mag_y", "mag_z", "mag_total"}));

  const QImage image = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  const std::vector<TrackPoint> track = lTrack();
  auto pixelOf = [&](int i) {
    const auto en = view.projection().toLocal(track[i].lat_deg, track[i].lon_deg);
    return toImage(view, en.east_m, en.north_m, image);
  };
  CHECK(drawnNear(image, pixelOf(80), 2));
  CHECK(drawnNear(image, pixelOf(120), 2));
  CHECK_FALSE(drawnNear(image, pixelOf(100), 2));  // the gap is not bridged
  // Samples without depth are drawn in the NaN colour (grey), not left out.
  const QRgb grey = image.pixel(pixelOf(10));
  CHECK(std::abs(qRed(grey) - qBlue(grey)) < 20);
  CHECK(qRed(grey) > 100);
}

TEST_CASE("The bundled two-stream sample dive opens and is drawn (README screenshot)") {
  const QString dir = QStringLiteral(AUVMAG_SAMPLE_DIR);
  MainWindow window;
  window.resize(1360, 860);
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  REQUIRE(
      loadAndWait(window, {dir + QStringLiteral("/mag.csv"), dir + QStringLiteral("/nav.csv")}));
  // 12675 magnetometer samples at 10 Hz (as `auvmag info` reports for this sample).
  CHECK(window.log()->size() == 12675u);
  CHECK(window.trackView()->availableChannels().contains(QStringLiteral("altitude")));
  CHECK(window.trackView()->availableChannels().contains(QStringLiteral("temp")));

  const int index = window.colourCombo()->findData(QStringLiteral("mag_total"));
  REQUIRE(index >= 0);
  window.colourCombo()->setCurrentIndex(index);
  CHECK(window.trackView()->colourChannel() == QStringLiteral("mag_total"));

  const QImage image = window.trackView()->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  // A survey of several lines covers a fair share of the view: count non-background pixels.
  const auto bg = TrackMapView::backgroundColour();
  long drawn = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width() * 85 / 100; ++x)  // left of the colour bar
      if (colourDistance(image.pixel(x, y), bg) > 60) ++drawn;
  INFO("drawn pixels: " << drawn);
  CHECK(drawn > 3000);
  REQUIRE(grabWindow(window).save(screenshotPath(QStringLiteral("workstation.png"))));
}

TEST_CASE("Files dropped on the window are loaded; recent files and layout go to QSettings") {
  const QString csv = writeLTrackCsv();
  QSettings().clear();
  MainWindow window;
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));

  QMimeData mime;
  mime.setUrls({QUrl::fromLocalFile(csv)});
  const QPoint inside(window.width() / 2, window.height() / 2);
  QDragEnterEvent enter(inside, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &enter);
  CHECK(enter.isAccepted());
  QDropEvent drop(QPointF(inside), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
  QApplication::sendEvent(&window, &drop);
  REQUIRE(window.currentJob() != nullptr);
  QSignalSpy succeeded(window.currentJob(), &Job::succeeded);
  REQUIRE(succeeded.wait(20000));
  CHECK(window.log()->size() == static_cast<std::size_t>(kSamples));

  // Web links are not files: refused.
  QMimeData web;
  web.setUrls({QUrl(QStringLiteral("https://example.org/dive.csv"))});
  QDragEnterEvent refused(inside, Qt::CopyAction, &web, Qt::LeftButton, Qt::NoModifier);
  refused.setAccepted(false);
  QApplication::sendEvent(&window, &refused);
  CHECK_FALSE(refused.isAccepted());

  const QVariantList recent = QSettings().value(QStringLiteral("recentLogs")).toList();
  REQUIRE(recent.size() == 1);
  CHECK(recent.front().toStringList() == QStringList{QFileInfo(csv).absoluteFilePath()});
  window.close();
  CHECK_FALSE(QSettings().value(QStringLiteral("mainWindow/geometry")).toByteArray().isEmpty());
  CHECK_FALSE(QSettings().value(QStringLiteral("mainWindow/state")).toByteArray().isEmpty());
}

TEST_CASE("VTK timers run on Qt timers: repeating until destroyed, one-shot once") {
  auvmag::widgets::VtkOpenGLWidget widget;
  widget.resize(300, 200);
  widget.show();
  REQUIRE(QTest::qWaitForWindowExposed(&widget));
  vtkRenderWindowInteractor* interactor = widget.interactor();

  struct Counts {
    int repeating_id = -1, one_shot_id = -1, repeating = 0, one_shot = 0;
    QEventLoop loop;
  } counts;
  auto observer = vtkSmartPointer<vtkCallbackCommand>::New();
  observer->SetClientData(&counts);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call_data) {
    auto* c = static_cast<Counts*>(client);
    const int id = *static_cast<int*>(call_data);
    if (id == c->one_shot_id) ++c->one_shot;
    if (id == c->repeating_id && ++c->repeating == 5) c->loop.quit();
  });
  interactor->AddObserver(vtkCommand::TimerEvent, observer);
  counts.one_shot_id = interactor->CreateOneShotTimer(5);
  counts.repeating_id = interactor->CreateRepeatingTimer(10);
  QTimer::singleShot(5000, &counts.loop, &QEventLoop::quit);  // guard only; 5 ticks take ~50 ms
  counts.loop.exec();
  CHECK(counts.repeating == 5);
  CHECK(counts.one_shot == 1);
  REQUIRE(interactor->DestroyTimer(counts.repeating_id) == 1);
  QTest::qWait(100);
  CHECK(counts.repeating == 5);
  CHECK(counts.one_shot == 1);
  interactor->RemoveObserver(observer);
}

TEST_CASE("A log without positions shows no track and no colour bar, and clearing works") {
  auto log = std::make_shared<auvmag::io::DiveLog>();
  for (int i = 0; i < 50; ++i) {
    log->time_s.push_back(kStartTime_s + 0.1 * i);
    log->mag_x_nT.push_back(21000);
    log->mag_y_nT.push_back(1500);
    log->mag_z_nT.push_back(41000 + i);
    log->f_ref_nT.push_back(46000);
  }
  TrackMapView view;
  view.resize(600, 400);
  view.setLog(log);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  // No depth in this log: the colour channel falls back to the first one, time.
  CHECK(view.colourChannel() == QStringLiteral("time"));
  CHECK(view.availableChannels() ==
        QStringList({"time", "mag_x", "mag_y", "mag_z", "f_ref", "mag_total"}));
  CHECK(std::isnan(view.colourRange()[0]));
  const QImage image = view.grabFramebuffer().convertToFormat(QImage::Format_RGB32);
  // Only the centred notice is drawn: the outer quarter of the view is background.
  const auto bg = TrackMapView::backgroundColour();
  for (int y = 0; y < image.height(); y += 7)
    for (int x : {5, image.width() / 8, image.width() * 7 / 8, image.width() - 5})
      REQUIRE(colourDistance(image.pixel(x, y), bg) < 6);

  view.setLog(nullptr);
  CHECK(view.availableChannels().isEmpty());
  CHECK(view.colourChannel().isEmpty());
}
