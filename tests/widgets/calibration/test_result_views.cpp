// widgets/calibration: the result views show exactly what the core computed. Calibration
// inputs are real: the nemosens preset flown with three figure-8s, each a FoM, fitted with
// calibrateFoms; the tables are compared with params.json's text.

#include <QApplication>
#include <QHeaderView>
#include <QImage>
#include <QLabel>
#include <QListWidget>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTableWidget>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "calibration/CalibrationResultWidget.hpp"
#include "calibration/FomListWidget.hpp"
#include "calibration/FomQualityWidget.hpp"
#include "calibration/HeadingRoseWidget.hpp"
#include "calibration/ParameterStabilityChart.hpp"
#include "calibration/fom.hpp"
#include "calibration/fom_quality.hpp"
#include "calibration/multi_fom.hpp"
#include "calibration/params_json.hpp"
#include "common/units.hpp"
#include "simulation/presets.hpp"
#include "simulation/simulator.hpp"
#include "test_output.hpp"

using namespace auvmag;
using namespace auvmag::widgets;

namespace {

// Each test case runs as a ctest test of its own, so each has its own screenshot folder.
QString screenshotPath(const std::filesystem::path& dir, const char* name) {
  return QString::fromStdString((dir / name).string());
}

struct Calibrated {
  simulation::SimulatedDive dive;
  std::vector<calibration::TimeInterval> intervals;
  calibration::MultiFomResult result;
};

// Three figure-8s flown back to back, one FoM each (the manoeuvre split in equal thirds).
const Calibrated& calibrated() {
  static const Calibrated c = [] {
    simulation::SimulationConfig config = simulation::preset("nemosens");
    config.fom.repeats = 3;
    Calibrated out{simulation::simulate(config, 7), {}, {}};
    const auto& fom = out.dive.truth.foms.at(0);
    const double third_s = (fom.end_s - fom.start_s) / 3.0;
    std::vector<calibration::FitSamples> samples;
    for (int i = 0; i < 3; ++i) {
      out.intervals.push_back({fom.start_s + i * third_s, fom.start_s + (i + 1) * third_s});
      samples.push_back(calibration::extractSamples(out.dive.log, out.intervals.back(),
                                                    calibration::Reference::Igrf));
    }
    out.result = calibrateFoms(samples, {}, calibration::Strategy::Joint);
    return out;
  }();
  return c;
}

// Column 0 of the parameters table is the final fit; column 1 + i is FoM i.
void checkParameterColumn(const QTableWidget* table, int column, const nlohmann::json& params) {
  const char* groups[] = {"S", "u_deg", "O_nT"};
  const int decimals[] = {6, 4, 2};
  for (int k = 0; k < 9; ++k) {
    const nlohmann::json& value = params[groups[k / 3]][k % 3];
    const nlohmann::json& sigma = params["sigma"][groups[k / 3]][k % 3];
    INFO("column " << column << " parameter " << calibration::Olsen9::kNames[k]);
    const QTableWidgetItem* item = table->item(k, column);
    REQUIRE(item != nullptr);
    REQUIRE(item->data(Qt::UserRole).toDouble() == value.get<double>());
    REQUIRE(item->data(Qt::UserRole + 1).toDouble() == sigma.get<double>());
    const QString expected =
        QStringLiteral("%1 ± %2").arg(QString::number(value.get<double>(), 'f', decimals[k / 3]),
                                      QString::number(sigma.get<double>(), 'f', decimals[k / 3]));
    REQUIRE(item->text().startsWith(expected));
    REQUIRE(item->text().endsWith(CalibrationResultWidget::heldMarker()) ==
            (item->text() != expected));
  }
}

// Pixels of the rose's bar colour left and right of the widget's vertical centre line.
std::pair<int, int> barPixelsLeftRight(const std::array<std::size_t, 36>& bins) {
  HeadingRoseWidget rose;
  rose.resize(300, 320);
  rose.setHistogram(bins);
  QImage image(rose.size(), QImage::Format_ARGB32);
  image.fill(Qt::white);
  rose.render(&image);
  const QColor bar = HeadingRoseWidget::barColor();
  int left = 0, right = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - bar.red()) + std::abs(c.green() - bar.green()) +
              std::abs(c.blue() - bar.blue()) >
          12)
        continue;
      (x < image.width() / 2 ? left : right) += 1;
    }
  }
  return {left, right};
}

}  // namespace

TEST_CASE("parameters table holds exactly the params.json values, rounded as specified") {
  const Calibrated& c = calibrated();
  const calibration::MultiFomResult& r = c.result;
  REQUIRE(r.per_fom.size() == 3);
  const nlohmann::json j = nlohmann::json::parse(
      calibration::paramsJsonText(r, c.intervals, calibration::Reference::Igrf, {"sim.csv"}));

  CalibrationResultWidget widget;
  widget.resize(900, 600);
  widget.setResult(r, c.intervals, calibration::Reference::Igrf);
  QTableWidget* table = widget.parametersTable();
  REQUIRE(table->objectName() == QStringLiteral("parametersTable"));
  REQUIRE(table->rowCount() == 9);
  REQUIRE(table->columnCount() == 4);
  REQUIRE(table->horizontalHeaderItem(0)->text() ==
          QStringLiteral("Final (%1)").arg(QString::fromStdString(calibration::solutionName(r))));
  REQUIRE(table->horizontalHeaderItem(3)->text() == QStringLiteral("FoM 3"));
  REQUIRE(table->verticalHeaderItem(3)->text() == QStringLiteral("u1 (°)"));
  REQUIRE(table->verticalHeaderItem(8)->text() == QStringLiteral("O3 (nT)"));

  checkParameterColumn(table, 0, j);
  for (int i = 0; i < 3; ++i) checkParameterColumn(table, 1 + i, j["per_fom"][i]);

  // Also against the core's doubles directly (u: rad × 180/π).
  const double u2_deg = auvmag::radToDeg(r.final_fit.params.u_rad[1]);
  REQUIRE(table->item(4, 0)->data(Qt::UserRole).toDouble() == u2_deg);
  REQUIRE(table->item(6, 2)->data(Qt::UserRole).toDouble() == r.per_fom[1].fit.params.O_nT[0]);
  REQUIRE(table->item(0, 3)->data(Qt::UserRole + 1).toDouble() == r.per_fom[2].fit.sigma.S[0]);
  // Held parameters carry the marker, the others do not.
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 9; ++k)
      REQUIRE(table->item(k, 1 + i)->text().endsWith(CalibrationResultWidget::heldMarker()) ==
              r.per_fom[i].fit.observability.held[k]);

  // Statistics per FoM under the final solution.
  QTableWidget* stats = widget.statisticsTable();
  REQUIRE(stats->rowCount() == 3);
  for (int i = 0; i < 3; ++i) {
    const auto& st = r.final_stats[i];
    REQUIRE(stats->item(i, 2)->text() ==
            QStringLiteral("%1 → %2").arg(QString::number(st.std_raw_nT, 'f', 2),
                                          QString::number(st.std_cal_nT, 'f', 2)));
    REQUIRE(stats->item(i, 3)->text() ==
            QStringLiteral("%1 → %2").arg(QString::number(st.p2p_raw_nT, 'f', 2),
                                          QString::number(st.p2p_cal_nT, 'f', 2)));
  }
  // The nemosens raw scatter is about 40 nT (Oehler et al. 2024 Table 1); calibrated near noise.
  REQUIRE(r.final_stats[0].std_raw_nT > 25.0);
  REQUIRE(r.final_stats[0].std_cal_nT < 3.0);
  REQUIRE(r.final_fit.quality.verdict == calibration::Verdict::Good);
  REQUIRE(widget.verdictLabel()->text() == QStringLiteral("Quality: good."));
  REQUIRE(stats->item(0, 6)->text() == QStringLiteral("converged after %1 iteration(s); %2")
                                           .arg(r.per_fom[0].fit.iterations)
                                           .arg(QString::fromStdString(calibration::verdictName(
                                               r.per_fom[0].fit.quality.verdict))));

  // Warnings: result's, the joint fit's, every FoM fit's.
  QStringList expected_warnings;
  for (const auto& w : r.warnings) expected_warnings << QString::fromStdString(w);
  for (const auto& w : r.final_fit.warnings)
    expected_warnings << QStringLiteral("Final fit: %1").arg(QString::fromStdString(w));
  for (std::size_t i = 0; i < r.per_fom.size(); ++i)
    for (const auto& w : r.per_fom[i].fit.warnings)
      expected_warnings << QStringLiteral("FoM %1: %2").arg(i + 1).arg(QString::fromStdString(w));
  REQUIRE(widget.warnings() == expected_warnings);

  const auto shots = auvmag::testing::freshOutputDir("screenshots/calibration_parameters");
  widget.tabs()->setCurrentIndex(0);
  REQUIRE(widget.grab().save(screenshotPath(shots, "calibration_parameters.png")));
  widget.tabs()->setCurrentIndex(1);
  REQUIRE(widget.grab().save(screenshotPath(shots, "calibration_stability.png")));
  widget.tabs()->setCurrentIndex(2);
  REQUIRE(widget.grab().save(screenshotPath(shots, "calibration_crossvalidation.png")));

  widget.clear();
  REQUIRE(widget.parametersTable()->rowCount() == 0);
  REQUIRE(widget.warnings().isEmpty());
}

TEST_CASE("cross-validation table equals cross_std_nT") {
  const calibration::MultiFomResult& r = calibrated().result;
  CalibrationResultWidget widget;
  widget.setResult(r, calibrated().intervals, calibration::Reference::Igrf);
  QTableWidget* cross = widget.crossValidationTable();
  REQUIRE(cross->rowCount() == r.cross_std_nT.rows());
  REQUIRE(cross->columnCount() == r.cross_std_nT.cols());
  for (int i = 0; i < cross->rowCount(); ++i) {
    for (int j = 0; j < cross->columnCount(); ++j) {
      REQUIRE(cross->item(i, j)->data(Qt::UserRole).toDouble() == r.cross_std_nT(i, j));
      REQUIRE(cross->item(i, j)->text() == QString::number(r.cross_std_nT(i, j), 'f', 2));
      REQUIRE(cross->item(i, j)->font().bold() == (i == j));
      // Consistent FoMs (all within a few per cent of each other) are coloured as good.
      INFO("cell " << i << "," << j << ": " << r.cross_std_nT(i, j) << " nT");
      REQUIRE(cross->item(i, j)->background().color().red() < 230);
    }
  }
  const auto* selection = widget.findChild<QLabel*>(QStringLiteral("selectionLabel"));
  REQUIRE(selection != nullptr);
  REQUIRE(selection->text().contains(QStringLiteral("Selected FoM: %1").arg(r.selected + 1)));
}

TEST_CASE("a flagged FoM and its reason are shown, in the warnings and the cross-validation tab") {
  // Hand-made result: calibrateFoms' consistency rule is tested in core; here the view.
  calibration::MultiFomResult r = calibrated().result;
  r.per_fom[2].flagged = true;
  r.per_fom[2].flag_reason = "O1 and O2 deviate";
  r.warnings.push_back("FoM 3 is inconsistent with the others: O1 and O2 deviate");
  CalibrationResultWidget widget;
  widget.setResult(r, calibrated().intervals, calibration::Reference::Igrf);
  REQUIRE(widget.warnings().contains(
      QStringLiteral("FoM 3 is inconsistent with the others: O1 and O2 deviate")));
  const auto* flagged = widget.findChild<QListWidget*>(QStringLiteral("flaggedList"));
  REQUIRE(flagged != nullptr);
  REQUIRE(flagged->count() == 1);
  REQUIRE(flagged->item(0)->text() == QStringLiteral("FoM 3: O1 and O2 deviate"));

  // The stability chart draws the flagged FoM in its own colour.
  ParameterStabilityChart* chart = widget.stabilityChart();
  chart->resize(900, 600);
  QImage image(chart->size(), QImage::Format_ARGB32);
  image.fill(Qt::white);
  chart->render(&image);
  const QRectF plot = chart->plotRect(6);
  int flagged_pixels = 0;
  for (int y = static_cast<int>(plot.top()); y < static_cast<int>(plot.bottom()); ++y)
    for (int x = static_cast<int>(plot.left()); x < static_cast<int>(plot.right()); ++x)
      if (image.pixelColor(x, y) == ParameterStabilityChart::flaggedColor()) ++flagged_pixels;
  REQUIRE(flagged_pixels > 10);
  // Its y range holds every FoM's O1 ± sigma and the final O1.
  const auto [lo, hi] = chart->yRange(6);
  for (const auto& f : r.per_fom) {
    REQUIRE(lo <= f.fit.params.O_nT[0] - f.fit.sigma.O_nT[0]);
    REQUIRE(hi >= f.fit.params.O_nT[0] + f.fit.sigma.O_nT[0]);
  }
  REQUIRE(lo <= r.final_fit.params.O_nT[0]);
  REQUIRE(hi >= r.final_fit.params.O_nT[0]);
}

TEST_CASE("heading rose: coverage text and bars in the heading's direction") {
  std::array<std::size_t, 36> bins{};
  for (int b = 0; b < 30; ++b) bins[b] = 10 + b;
  HeadingRoseWidget rose;
  rose.setHistogram(bins);
  REQUIRE(rose.coverageText() == QStringLiteral("300° of 360°"));
  REQUIRE(rose.coverageDeg() == 300.0);
  rose.setHistogram({});
  REQUIRE(rose.coverageText() == QStringLiteral("no heading data"));

  // Bin 9 = [90°, 100°): east, clockwise from north, so right of the centre.
  std::array<std::size_t, 36> east{};
  east[9] = 50;
  const auto [east_left, east_right] = barPixelsLeftRight(east);
  REQUIRE(east_right > 100);
  REQUIRE(east_left == 0);
  // Bin 27 = [270°, 280°): west.
  std::array<std::size_t, 36> west{};
  west[27] = 50;
  const auto [west_left, west_right] = barPixelsLeftRight(west);
  REQUIRE(west_left > 100);
  REQUIRE(west_right == 0);
  // Bars proportional to counts: a bin with half the count covers about a quarter the area.
  std::array<std::size_t, 36> both{};
  both[9] = 100;
  both[27] = 50;
  const auto [half_left, full_right] = barPixelsLeftRight(both);
  REQUIRE(static_cast<double>(half_left) / full_right == Approx(0.25).margin(0.06));
}

TEST_CASE("FoM quality widget shows the numbers of a FomQuality") {
  calibration::FomQuality q;
  q.interval = {1714554000.0, 1714554612.34};
  q.duration_s = 612.34;
  q.samples = 6124;
  q.has_position = true;
  q.extent_east_m = 51.2;
  q.extent_north_m = 103.4;
  q.footprint_m = 115.38;
  q.depth_min_m = 12.0;
  q.depth_max_m = 14.5;
  q.heading_source = "heading";
  for (int b = 0; b < 33; ++b) q.heading_histogram[b] = 20;
  q.heading_coverage_deg = 330;
  q.pitch_min_deg = -3.2;
  q.pitch_max_deg = 4.1;
  q.roll_min_deg = -25.3;
  q.roll_max_deg = 25.1;
  q.igrf_range_nT = 0.83;
  q.igrf_gradient_nT_per_m = 0.0042;
  q.sphere_coverage = 0.125;
  q.max_angle_from_mean_deg = 62.5;

  FomQualityWidget widget;
  widget.resize(900, 600);
  widget.setQuality(q);
  REQUIRE(widget.valueText(QStringLiteral("start")) == QStringLiteral("2024-05-01T09:00:00.000Z"));
  REQUIRE(widget.valueText(QStringLiteral("end")) == QStringLiteral("2024-05-01T09:10:12.340Z"));
  REQUIRE(widget.valueText(QStringLiteral("duration")) == QStringLiteral("612.3 s (0:10:12)"));
  REQUIRE(widget.valueText(QStringLiteral("samples")) == QStringLiteral("6124"));
  REQUIRE(widget.valueText(QStringLiteral("footprint")) == QStringLiteral("115.4 m (diagonal)"));
  REQUIRE(widget.valueText(QStringLiteral("extents")) ==
          QStringLiteral("51.2 m east × 103.4 m north"));
  REQUIRE(widget.valueText(QStringLiteral("depth")) == QStringLiteral("12.0 … 14.5 m"));
  REQUIRE(widget.valueText(QStringLiteral("pitch")) == QStringLiteral("-3.2 … 4.1 °"));
  REQUIRE(widget.valueText(QStringLiteral("roll")) == QStringLiteral("-25.3 … 25.1 °"));
  REQUIRE(widget.valueText(QStringLiteral("igrf_range")) == QStringLiteral("0.83 nT"));
  REQUIRE(widget.valueText(QStringLiteral("igrf_gradient")) == QStringLiteral("0.0042 nT/m"));
  REQUIRE(widget.valueText(QStringLiteral("heading_coverage")) == QStringLiteral("330° of 360°"));
  REQUIRE(widget.valueText(QStringLiteral("sphere_coverage")) ==
          QStringLiteral("12.5 % of the cells"));
  REQUIRE(widget.valueText(QStringLiteral("max_angle")) == QStringLiteral("62.5°"));
  REQUIRE(widget.headingRose()->coverageText() == QStringLiteral("330° of 360°"));
  REQUIRE(widget.valueText(QStringLiteral("nonsense")).isEmpty());

  // A log without attitude columns: NaN ranges are said to be missing, not shown as numbers.
  q.pitch_min_deg = q.pitch_max_deg = std::nan("");
  widget.setQuality(q);
  REQUIRE(widget.valueText(QStringLiteral("pitch")) == QStringLiteral("not in the log"));

  // The real manoeuvre of the simulated dive, as assessFom measures it.
  const Calibrated& c = calibrated();
  const calibration::FomQuality real = calibration::assessFom(c.dive.log, c.intervals[0]);
  widget.setQuality(real);
  REQUIRE(widget.valueText(QStringLiteral("duration"))
              .startsWith(QString::number(real.duration_s, 'f', 1)));
  REQUIRE(widget.valueText(QStringLiteral("footprint"))
              .startsWith(QString::number(real.footprint_m, 'f', 1)));
  REQUIRE(widget.valueText(QStringLiteral("samples")) == QString::number(real.samples));
  REQUIRE(widget.headingRose()->histogram() == real.heading_histogram);
  const auto shots = auvmag::testing::freshOutputDir("screenshots/fom_quality");
  REQUIRE(widget.grab().save(screenshotPath(shots, "fom_quality.png")));

  widget.clear();
  REQUIRE(widget.valueText(QStringLiteral("duration")) == QStringLiteral("—"));
}

TEST_CASE(
    "level spins leave parameters undetermined: they are marked held, their warnings listed") {
  // Sentry preset (Oehler et al. 2024): level spins barely tilt the sensor, so the vertical
  // combinations are not determined by the manoeuvre.
  const auto dive = simulation::simulate(simulation::preset("sentry"), 11);
  const auto& fom = dive.truth.foms.at(0);
  const std::vector<calibration::TimeInterval> intervals = {{fom.start_s, fom.end_s}};
  const calibration::MultiFomResult r = calibrateFoms(
      {calibration::extractSamples(dive.log, intervals[0], calibration::Reference::Igrf)}, {},
      calibration::Strategy::Joint);
  int held = 0;
  for (int k = 0; k < 9; ++k) held += r.final_fit.observability.held[k] ? 1 : 0;
  INFO(r.final_fit.briefReport());
  REQUIRE(held > 0);

  CalibrationResultWidget widget;
  widget.setResult(r, intervals, calibration::Reference::Igrf);
  QTableWidget* table = widget.parametersTable();
  REQUIRE(table->columnCount() == 2);
  for (int k = 0; k < 9; ++k) {
    INFO("parameter " << calibration::Olsen9::kNames[k]);
    for (int column = 0; column < 2; ++column)
      REQUIRE(table->item(k, column)->text().endsWith(CalibrationResultWidget::heldMarker()) ==
              r.final_fit.observability.held[k]);
  }
  // "fom 1" is the final solution: its fit's warnings are listed once, under FoM 1.
  REQUIRE(r.solution == calibration::Solution::OneFom);
  REQUIRE(calibration::solutionName(r) == "fom 1");
  const auto* solution = widget.findChild<QLabel*>(QStringLiteral("solutionLabel"));
  REQUIRE(solution->text().startsWith(QStringLiteral(
      "Final solution: the fit of FoM 1 (strategy joint, reference IGRF-14): the fit converged "
      "after")));
  REQUIRE_FALSE(solution->text().contains(QStringLiteral("CONVERGENCE")));
  // The verdict the CLI prints, with its reasons: poor, for the held combinations.
  REQUIRE(r.final_fit.quality.verdict == calibration::Verdict::Poor);
  const QLabel* verdict = widget.verdictLabel();
  REQUIRE(verdict->text().startsWith(QStringLiteral("Quality: poor. ")));
  REQUIRE(verdict->text().contains(QString::fromStdString(r.final_fit.quality.reasons.front())));
  REQUIRE(verdict->styleSheet().contains(QStringLiteral("#b36b00")));
  REQUIRE_FALSE(r.final_fit.warnings.empty());
  QStringList expected;
  for (const auto& w : r.warnings) expected << QString::fromStdString(w);
  for (const auto& w : r.final_fit.warnings)
    expected << QStringLiteral("FoM 1: %1").arg(QString::fromStdString(w));
  REQUIRE(widget.warnings() == expected);
  widget.resize(900, 600);
  const auto shots = auvmag::testing::freshOutputDir("screenshots/calibration_held");
  widget.tabs()->setCurrentIndex(3);
  REQUIRE(widget.grab().save(screenshotPath(shots, "calibration_warnings.png")));
  widget.tabs()->setCurrentIndex(0);
  REQUIRE(widget.grab().save(screenshotPath(shots, "calibration_parameters_held.png")));
}

TEST_CASE("the result views name the FoMs by their numbers, not their places") {
  const Calibrated& c = calibrated();
  const calibration::MultiFomResult& r = c.result;
  REQUIRE(r.per_fom.size() == 3);
  CalibrationResultWidget widget;
  widget.resize(900, 600);
  // FoM 2 was deleted before the fit: the three fitted are FoMs 1, 3 and 4.
  widget.setResult(r, c.intervals, calibration::Reference::Igrf, {1, 3, 4});
  const QTableWidget* params = widget.parametersTable();
  CHECK(params->horizontalHeaderItem(1)->text() == QStringLiteral("FoM 1"));
  CHECK(params->horizontalHeaderItem(2)->text() == QStringLiteral("FoM 3"));
  CHECK(params->horizontalHeaderItem(3)->text() == QStringLiteral("FoM 4"));
  CHECK(widget.statisticsTable()->verticalHeaderItem(1)->text() == QStringLiteral("FoM 3"));
  CHECK(widget.crossValidationTable()->verticalHeaderItem(2)->text() ==
        QStringLiteral("fitted on FoM 4"));
  CHECK(widget.crossValidationTable()->horizontalHeaderItem(1)->text() ==
        QStringLiteral("on FoM 3"));
  // Without numbers (a result read back from params.json) they are numbered in order.
  widget.setResult(r, c.intervals, calibration::Reference::Igrf);
  CHECK(params->horizontalHeaderItem(2)->text() == QStringLiteral("FoM 2"));
}

TEST_CASE("the FoM list keeps its selection on the same FoM and never on a removed one") {
  const auto row = [](int id, double start_s, FomOrigin origin, calibration::FomKind kind) {
    FomRow r;
    r.id = id;
    r.interval = {start_s, start_s + 120};
    r.origin = origin;
    r.has_quality = true;
    r.quality.has_position = true;
    r.quality.footprint_m = 120;
    r.quality.heading_coverage_deg = 350;
    r.quality.kind = kind;
    return r;
  };
  const std::vector<FomRow> three = {
      row(1, 1000, FomOrigin::Picked, calibration::FomKind::FigureEight),
      row(2, 2000, FomOrigin::Detected, calibration::FomKind::Spins),
      row(3, 3000, FomOrigin::Lasso, calibration::FomKind::Squares)};
  FomListWidget list;
  list.setFoms(three);
  // As narrow as the list allows: still no horizontal scroll bar, every column whole.
  list.resize(list.minimumSizeHint().width(), 300);
  list.show();
  QApplication::processEvents();
  const QTableWidget* table = list.table();
  CHECK_FALSE(table->horizontalScrollBar()->isVisible());
  CHECK(table->horizontalHeader()->length() <= table->viewport()->width());
  CHECK(table->item(1, 0)->text() == QStringLiteral("FoM 2"));
  CHECK(table->item(1, 6)->text() == QStringLiteral("detected"));

  QSignalSpy changed(&list, &FomListWidget::currentFomChanged);
  list.setCurrentFom(1);
  REQUIRE(changed.count() == 1);
  CHECK(changed.last().at(0).toInt() == 1);
  CHECK(list.currentFomId() == 2);
  // A FoM added before it moves its row: the selection follows the FoM.
  std::vector<FomRow> four = three;
  four.insert(four.begin(), row(4, 500, FomOrigin::Picked, calibration::FomKind::Other));
  list.setFoms(four);
  CHECK(list.currentFom() == 2);
  CHECK(list.currentFomId() == 2);
  // FoM 2 removed: the selection moves to the FoM now in its row, FoM 3.
  list.setFoms({four[0], four[1], four[3]});
  CHECK(list.currentFomId() == 3);
  list.setFoms({});
  CHECK(list.currentFom() == -1);
  CHECK(list.currentFomId() == 0);
  CHECK(changed.count() == 1);  // refills are not the analyst's choice: no signal
}
