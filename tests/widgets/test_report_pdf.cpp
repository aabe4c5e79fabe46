// widgets/render: the figure primitives' numbers, and renderReportPdf on a hand-made report
// (one page per manoeuvre plus seven) written atomically.

#define CATCH_CONFIG_RUNNER
#include <QFile>
#include <QGuiApplication>
#include <QRegularExpression>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>

#include "common/error.hpp"
#include "render/ReportFigures.hpp"
#include "render/ReportPdf.hpp"
#include "test_output.hpp"

namespace figures = auvmag::widgets::figures;
namespace fs = std::filesystem;

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QGuiApplication app(argc, argv);
  return Catch::Session().run(argc, argv);
}

TEST_CASE("report figures: axes mapping, scale-bar lengths, histogram, colour ramp") {
  const figures::Axes a{QRectF(10, 20, 100, 50), 0, 10, -5, 5};
  REQUIRE(a.map(0, -5) == QPointF(10, 70));   // bottom left
  REQUIRE(a.map(10, 5) == QPointF(110, 20));  // top right
  REQUIRE(a.map(5, 0) == QPointF(60, 45));

  REQUIRE(figures::niceLength(37) == 20);
  REQUIRE(figures::niceLength(100) == 100);
  REQUIRE(figures::niceLength(9.9) == 5);
  REQUIRE(figures::niceLength(0.3) == Approx(0.2));
  REQUIRE(figures::niceLength(0) == 0);

  const auto counts = figures::histogram({-1.0, -0.5, 0.0, 0.49, 0.5, 1.0, 2.0, NAN}, -1, 1, 4);
  REQUIRE(counts == std::vector<int>{1, 1, 2, 2});  // 2.0 and NaN left out, 1.0 in the last bin

  double lo, hi;
  figures::dataRange({3.0, NAN, 1.0}, 0.5, lo, hi);
  REQUIRE(lo == 0.0);
  REQUIRE(hi == 4.0);
  figures::dataRange({2.0}, 0.1, lo, hi);
  REQUIRE(lo == 1.0);
  REQUIRE(hi == 3.0);

  // RdYlBu reversed: blue at and below lo, pale yellow in the middle, dark red at and above hi.
  REQUIRE(figures::rampColour(-10, 0, 1) == QColor(49, 54, 149));
  REQUIRE(figures::rampColour(0, 0, 1) == QColor(49, 54, 149));
  REQUIRE(figures::rampColour(0.5, 0, 1) == QColor(255, 255, 191));
  REQUIRE(figures::rampColour(1, 0, 1) == QColor(165, 0, 38));
  REQUIRE(figures::rampColour(7, 0, 1) == QColor(165, 0, 38));

  auvmag::gridding::Grid g;
  g.cols = 2;
  g.rows = 1;
  g.values = {0.5, auvmag::gridding::Grid::kNoData};
  const QImage image = figures::gridImage(g, 0, 1);
  REQUIRE(image.size() == QSize(2, 1));
  REQUIRE(QColor(image.pixel(0, 0)) == QColor(255, 255, 191));
  REQUIRE(qAlpha(image.pixel(1, 0)) == 0);
}

namespace {

auvmag::report::ReportData handMadeReport(int foms) {
  auvmag::report::ReportData d;
  d.software_version = "9.9.9";
  d.survey_name = "hand-made";
  d.project_path = "/nowhere/project.json";
  d.start_s = 1714554000;
  d.end_s = d.start_s + 3600;
  d.settings = {{"grid.cell_m", "1.5"}};
  d.params.reference = "IGRF-14";
  d.calibration.cross_std_nT = Eigen::MatrixXd::Constant(foms, foms, 1.25);
  for (int i = 0; i < foms; ++i) {
    auvmag::report::FomSeries f;
    f.interval = {d.start_s + 100.0 * i, d.start_s + 100.0 * i + 60};
    for (int k = 0; k <= 60; ++k) {
      f.time_s.push_back(f.interval.start_s + k);
      f.east_m.push_back(10 * std::cos(k / 10.0));
      f.north_m.push_back(10 * std::sin(k / 10.0));
      f.heading_deg.push_back(std::fmod(6.0 * k, 360.0));
      f.pitch_deg.push_back(std::sin(k / 5.0));
      f.roll_deg.push_back(std::cos(k / 5.0));
      f.residual_time_s.push_back(f.time_s.back());
      f.residual_raw_nT.push_back(40 * std::sin(k / 9.0));
      f.residual_cal_nT.push_back(std::sin(k * 1.7));
    }
    f.record.samples = 61;
    d.foms.push_back(f);
    d.calibration.per_fom.emplace_back();
  }
  auvmag::report::CrossoverField crossings;
  crossings.field = "anomaly";
  crossings.summary.field = "anomaly";
  crossings.summary.count = 3;
  crossings.summary.std_nT = 1.0;
  crossings.summary.max_abs_nT = 1.5;
  crossings.summary.mean_nT = 0.1;
  crossings.differences_nT = {-1.5, 0.2, 1.0};
  d.crossovers.push_back(crossings);
  auto& grid = d.calibrated_map.grid;
  grid.utm_zone = 31;
  grid.west_m = 740500;
  grid.north_m = 4771000;
  grid.cell_m = 2;
  grid.cols = 50;
  grid.rows = 40;
  for (int k = 0; k < grid.cols * grid.rows; ++k) grid.values.push_back(k % 50 - 25.0);
  d.raw_map.grid = grid;
  d.colour_lo_nT = -20;
  d.colour_hi_nT = 20;
  d.targets.push_back({{"wreck", 43.05, 5.95}, 740550, 4770960});
  d.warnings.push_back({auvmag::report::WarningSource::Calibration, 0, "S3 is not determined"});
  return d;
}

int pdfPages(const QString& path) {
  QFile f(path);
  REQUIRE(f.open(QIODevice::ReadOnly));
  const QByteArray bytes = f.readAll();
  REQUIRE(bytes.startsWith("%PDF-"));
  return static_cast<int>(
      QString::fromLatin1(bytes).count(QRegularExpression(QStringLiteral("/Type\\s*/Page[^s]"))));
}

}  // namespace

TEST_CASE("renderReportPdf: one page per manoeuvre plus seven, replacing the file whole") {
  const fs::path dir = auvmag::testing::freshOutputDir("widgets_report");
  const QString path = QString::fromStdString((dir / "report.pdf").string());
  auvmag::widgets::renderReportPdf(handMadeReport(1), path);
  REQUIRE(pdfPages(path) == 8);
  auvmag::widgets::renderReportPdf(handMadeReport(3), path);
  REQUIRE(pdfPages(path) == 10);
  // Nothing but the report is left in the folder (no temporary file).
  REQUIRE(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 1);
}

namespace {

// Twelve targets on the hand-made map: fitted dipoles, a linear feature and an unresolved
// pick, each with its panel; one known target matched, one not.
auvmag::report::TargetChapter handMadeTargets(const auvmag::gridding::Grid& map) {
  using auvmag::targets::TargetStatus;
  auvmag::report::TargetChapter c;
  c.field = "anomaly";
  c.noise_nT_per_m = 0.05;
  c.threshold_nT_per_m = 0.3;
  for (int id = 1; id <= 12; ++id) {
    auvmag::targets::Target t;
    t.id = id;
    t.easting_m = 740520 + 6 * id;
    t.northing_m = 4770950 - 3 * id;
    t.status = id == 2   ? TargetStatus::Linear
               : id == 3 ? TargetStatus::Unresolved
                         : TargetStatus::Fitted;
    t.n_samples = 40;
    if (t.status == TargetStatus::Fitted) {
      t.depth_m = 61.2;
      t.moment_Am2 = 2.4;
      t.amplitude_nT = 12.5;
      t.fit_rms_nT = 0.41;
      t.explained = 0.987;
      t.sigma_h_m = 0.12;
      t.sigma_depth_m = 0.2;
    }
    if (t.status == TargetStatus::Linear) {
      t.trace_m = {{740510, 4770930}, {740560, 4770915}, {740600, 4770890}};
      t.length_m = 105;
      t.azimuth_deg = 115;
      t.picks = 7;
    }
    if (id == 1) {
      t.review = auvmag::targets::Review::Accepted;
      t.comment = "wreck";
      t.known_target = "wreck";
    }
    auvmag::report::TargetPanel panel;
    panel.crop = map;
    for (int k = 0; k < 40; ++k) {
      const double along_m = k < 20 ? 0.5 * k : 0.5 * k + 2;
      if (k == 20) {
        for (auto* v : {&panel.east_m, &panel.north_m, &panel.along_m, &panel.observed_nT,
                        &panel.modelled_nT})
          v->push_back(NAN);
      }
      panel.east_m.push_back(t.easting_m - 5 + 0.5 * (k % 20));
      panel.north_m.push_back(t.northing_m + (k < 20 ? -2 : 2));
      panel.along_m.push_back(along_m);
      const double model = 12 * std::exp(-std::pow((k % 20 - 10) / 3.0, 2));
      panel.observed_nT.push_back(model + 0.4 * std::sin(k));
      panel.modelled_nT.push_back(t.status == TargetStatus::Fitted ? model : NAN);
    }
    c.targets.push_back(t);
    c.panels.push_back(panel);
  }
  auvmag::targets::KnownMatch wreck;
  wreck.known = {"wreck", 43.05, 5.95};
  wreck.easting_m = 740526.2;
  wreck.northing_m = 4770946.8;
  wreck.target_id = 1;
  wreck.distance_m = 0.31;
  auvmag::targets::KnownMatch buoy;
  buoy.known = {"buoy", 43.06, 5.95};
  buoy.distance_m = 1040;
  c.known = {wreck, buoy};
  return c;
}

}  // namespace

TEST_CASE("renderReportPdf: the target chapter's list and known targets, map, three panel pages") {
  const fs::path dir = auvmag::testing::freshOutputDir("widgets_report_targets");
  const QString path = QString::fromStdString((dir / "report.pdf").string());
  auvmag::report::ReportData d = handMadeReport(1);
  d.target_chapter = handMadeTargets(d.calibrated_map.grid);
  auvmag::widgets::renderReportPdf(d, path);
  // 8 without targets; the list with the known targets, their map, 12 panels at four a page
  // (the first page's below the heading).
  REQUIRE(pdfPages(path) == 8 + 1 + 1 + 3);
}

TEST_CASE("renderReportPdf names the path it cannot write") {
  REQUIRE_THROWS_WITH(auvmag::widgets::renderReportPdf(handMadeReport(1),
                                                       QStringLiteral("/nonexistent-folder/r.pdf")),
                      Catch::Contains("/nonexistent-folder/r.pdf"));
}
