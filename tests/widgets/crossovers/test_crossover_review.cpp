// widgets/crossovers: the crossover review shows exactly the crossings and statistics of the
// core's CrossoverResult (docs/spec.md §5), on hand-made crossings whose numbers are known.

#include <QAbstractItemModel>
#include <QComboBox>
#include <QSignalSpy>
#include <QTableView>
#include <QTableWidget>
#include <catch2/catch.hpp>
#include <cmath>

#include "crossovers/CrossoverReviewWidget.hpp"
#include "crossovers/CrossoverTableModel.hpp"
#include "test_output.hpp"

using namespace auvmag;
using namespace auvmag::widgets;

namespace {

crossovers::Crossing crossing(double t_s, int a, int b, double value_a, double value_b) {
  crossovers::Crossing c;
  c.time_a_s = t_s;
  c.time_b_s = t_s + 600;
  c.line_a = a;
  c.line_b = b;
  c.lat_deg = 43.05 + (t_s - 1714555000) * 1e-6;
  c.lon_deg = 5.95;
  c.value_a = value_a;
  c.value_b = value_b;
  return c;
}

// Differences 1, −5, 3, −2 nT (docs/spec.md §5: value_a − value_b).
crossovers::CrossoverResult handMadeCrossovers(const std::string& field) {
  crossovers::CrossoverResult r;
  r.field = field;
  r.line_names = {"L1", "L2", "L3"};
  r.crossings = {crossing(1714555000, 0, 1, 101, 100), crossing(1714555100, 0, 2, 95, 100),
                 crossing(1714555200, 1, 2, 103, 100), crossing(1714555300, 0, 1, 98, 100)};
  return r;
}

}  // namespace

TEST_CASE("crossover review: sorted by |difference|, per-profile statistics, selection signal") {
  CrossoverReviewWidget widget;
  widget.resize(900, 600);
  widget.setResults({pipeline::tabulate(handMadeCrossovers("tmi_cal")),
                     pipeline::tabulate(handMadeCrossovers("anomaly"))});
  REQUIRE(widget.currentField() == QStringLiteral("tmi_cal"));
  REQUIRE(widget.findChild<QComboBox*>(QStringLiteral("fieldCombo")) != nullptr);

  QAbstractItemModel* model = widget.table()->model();
  REQUIRE(model->rowCount() == 4);
  const int abs_col = CrossoverTableModel::AbsDifference;
  const double expected_abs[] = {5, 3, 2, 1};
  for (int row = 0; row < 4; ++row)
    REQUIRE(model->data(model->index(row, abs_col), Qt::UserRole).toDouble() == expected_abs[row]);
  REQUIRE(model->data(model->index(0, abs_col)).toString() == QStringLiteral("5.00"));
  REQUIRE(model->data(model->index(0, CrossoverTableModel::Number)).toInt() == 2);
  REQUIRE(model->data(model->index(0, CrossoverTableModel::ProfileB)).toString() ==
          QStringLiteral("L3"));

  // Numeric, not textual, order: "-2.00" sorts before "-5.00" as text.
  widget.table()->sortByColumn(CrossoverTableModel::Difference, Qt::AscendingOrder);
  const double expected_diff[] = {-5, -2, 1, 3};
  for (int row = 0; row < 4; ++row)
    REQUIRE(
        model->data(model->index(row, CrossoverTableModel::Difference), Qt::UserRole).toDouble() ==
        expected_diff[row]);

  // Summary of 1, −5, 3, −2: mean −0.75, sample STD 3.5, max |diff| 5.
  REQUIRE(widget.currentSummary().count == 4);
  REQUIRE(widget.currentSummary().mean_nT == Approx(-0.75));
  REQUIRE(widget.currentSummary().std_nT == Approx(3.5));
  REQUIRE(widget.summaryText() ==
          QStringLiteral("4 crossing(s); STD 3.50 nT, mean -0.75 nT, max |diff| 5.00 nT"));

  // Per profile (value on it − value on the other): L1 sees 1, −5, −2; L2 −1, 3, 2; L3 5, −3.
  QTableWidget* profiles = widget.profileTable();
  REQUIRE(profiles->rowCount() == 3);
  struct Expected {
    const char* line;
    int n;
    double mean, std, rms;
  };
  const Expected expected[] = {{"L1", 3, -2.0, 3.0, std::sqrt(10.0)},
                               {"L2", 3, 4.0 / 3.0, std::sqrt(13.0 / 3.0), std::sqrt(14.0 / 3.0)},
                               {"L3", 2, 1.0, std::sqrt(32.0), std::sqrt(17.0)}};
  for (int row = 0; row < 3; ++row) {
    const Expected& e = expected[row];
    REQUIRE(profiles->item(row, 0)->text() == QLatin1String(e.line));
    REQUIRE(profiles->item(row, 1)->data(Qt::UserRole).toInt() == e.n);
    REQUIRE(profiles->item(row, 2)->data(Qt::UserRole).toDouble() == Approx(e.mean));
    REQUIRE(profiles->item(row, 3)->data(Qt::UserRole).toDouble() == Approx(e.std));
    REQUIRE(profiles->item(row, 4)->data(Qt::UserRole).toDouble() == Approx(e.rms));
  }
  REQUIRE(profiles->item(0, 3)->text() == QStringLiteral("3.00"));

  // Back to the default order; selecting row 2 (|−2|) emits crossing 4 of the result.
  widget.table()->sortByColumn(abs_col, Qt::DescendingOrder);
  QSignalSpy spy(&widget, &CrossoverReviewWidget::crossoverActivated);
  widget.table()->selectRow(2);
  REQUIRE(spy.count() == 1);
  const auto emitted = spy.at(0).at(0).value<crossovers::Crossing>();
  const crossovers::Crossing& fourth = handMadeCrossovers("tmi_cal").crossings[3];
  REQUIRE(emitted.time_a_s == fourth.time_a_s);
  REQUIRE(emitted.line_a == fourth.line_a);
  REQUIRE(emitted.line_b == fourth.line_b);
  REQUIRE(emitted.difference() == -2.0);
  const auto shots = auvmag::testing::freshOutputDir("screenshots/crossover_review");
  REQUIRE(widget.grab().save(QString::fromStdString((shots / "crossovers.png").string())));

  // Another field: a different result shown, the unknown field ignored.
  crossovers::CrossoverResult anomaly = handMadeCrossovers("anomaly");
  anomaly.crossings.pop_back();
  widget.setResults(
      {pipeline::tabulate(handMadeCrossovers("tmi_cal")), pipeline::tabulate(anomaly)});
  widget.setCurrentField(QStringLiteral("anomaly"));
  REQUIRE(widget.currentField() == QStringLiteral("anomaly"));
  REQUIRE(widget.table()->model()->rowCount() == 3);
  REQUIRE(widget.currentSummary().count == 3);
  widget.setCurrentField(QStringLiteral("depth"));
  REQUIRE(widget.currentField() == QStringLiteral("anomaly"));

  widget.setResults({});
  REQUIRE(widget.currentField().isEmpty());
  REQUIRE(widget.table()->model()->rowCount() == 0);
}
