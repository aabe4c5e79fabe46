// The target review's parts on hand-made targets (offscreen): the table's numeric sort and
// texts, the profiles through a fitted dipole's samples (modelled = the fit's value at
// each sample, distances from the closest approach), and the review widget's selection and
// verdict actions.

#include <QAction>
#include <QApplication>
#include <QItemSelectionModel>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>

#include "gridding/utm.hpp"
#include "targets/TargetProfilePlot.hpp"
#include "targets/TargetProfiles.hpp"
#include "targets/TargetReviewWidget.hpp"
#include "targets/TargetTableModel.hpp"

using auvmag::targets::Review;
using auvmag::targets::Target;
using auvmag::targets::TargetStatus;
using auvmag::widgets::TargetReviewWidget;
using auvmag::widgets::TargetTableModel;

namespace {

Target target(int id, double depth_m, Review review = Review::Unreviewed) {
  Target t;
  t.id = id;
  t.depth_m = depth_m;
  t.review = review;
  t.status = TargetStatus::Fitted;
  return t;
}

std::vector<Target> threeTargets() {
  return {target(1, 12.5), target(2, Target::kNaN), target(3, 3.25, Review::Accepted)};
}

}  // namespace

TEST_CASE("target table: numeric sort by depth, missing values last, texts") {
  TargetTableModel model;
  model.setTargets(threeTargets());
  QSortFilterProxyModel proxy;
  proxy.setSourceModel(&model);
  proxy.setSortRole(TargetTableModel::SortRole);
  proxy.sort(TargetTableModel::Depth, Qt::AscendingOrder);
  const auto idAt = [&](int row) {
    return proxy.index(row, TargetTableModel::Id).data(TargetTableModel::IdRole).toInt();
  };
  CHECK(idAt(0) == 3);
  CHECK(idAt(1) == 1);
  CHECK(idAt(2) == 2);
  CHECK(model.index(0, TargetTableModel::Depth).data().toString() == "12.50");
  CHECK(model.index(1, TargetTableModel::Depth).data().toString() == "—");
  CHECK(model.index(2, TargetTableModel::Verdict).data().toString() == "accepted");
  CHECK(model.index(2, TargetTableModel::Verdict).data(Qt::DecorationRole).value<QColor>() ==
        TargetTableModel::reviewColour(Review::Accepted));
  CHECK(model.rowOf(2) == 1);
  CHECK(model.rowOf(7) == -1);
}

TEST_CASE("target profiles: two lines through a dipole, modelled at the samples") {
  // Two east-running lines 3 m south and 6 m north of a dipole 4 m below them, a sample every
  // 0.5 m; the survey in UTM 31N about 512 km east.
  const auvmag::gridding::UtmZone zone{31, true};
  auvmag::processing::ProcessedSurvey survey;
  survey.line_names = {"L1", "L2"};
  survey.field_names = {"anomaly"};
  survey.fields.resize(1);
  const double e0 = 512000, n0 = 4765000;
  std::vector<std::size_t> samples;
  for (int line = 0; line < 2; ++line)
    for (int i = 0; i <= 40; ++i) {
      const double e = e0 - 10 + 0.5 * i, n = n0 + (line == 0 ? -3.0 : 6.0);
      double lat = 0, lon = 0;
      auvmag::gridding::fromUtm(zone, e, n, lat, lon);
      samples.push_back(survey.time_s.size());
      survey.time_s.push_back(1.7e9 + 100 * line + 0.1 * i);
      survey.lat_deg.push_back(lat);
      survey.lon_deg.push_back(lon);
      survey.depth_m.push_back(20);
      survey.line.push_back(line);
      survey.fields[0].push_back(std::sin(i * 0.3));
    }
  Target t = target(1, 24);
  t.easting_m = e0;
  t.northing_m = n0;
  t.model.east_m = e0;
  t.model.north_m = n0;
  t.model.depth_m = 24;
  t.model.moment_ned_Am2 = Eigen::Vector3d(20, 5, 40);
  t.model.field_unit_ned = Eigen::Vector3d(0.68, 0.0, 0.73).normalized();
  t.model.background_nT = 1.5;
  // The model as the fit gave it, one value per sample, each its own.
  std::vector<double> modelled;
  for (std::size_t i : samples) modelled.push_back(0.5 * static_cast<double>(i) - 7);
  const auto profiles =
      auvmag::widgets::targetProfiles(survey, "anomaly", samples, modelled, t, zone);
  REQUIRE(profiles.size() == 2);
  CHECK(profiles[0].line == "L1");  // 3 m away, nearer than L2's 6 m
  CHECK(profiles[1].line == "L2");
  CHECK(profiles[0].closest_m == Approx(3).margin(0.01));
  for (const auto& p : profiles) {
    REQUIRE(p.samples.size() == 41);
    REQUIRE(p.modelled_nT.size() == 41);
    CHECK(p.distance_m[20] == Approx(0).margin(0.01));  // the sample at e0
    CHECK(p.distance_m[0] == Approx(-10).margin(0.01));
    CHECK(p.distance_m[40] == Approx(10).margin(0.01));
    for (std::size_t k = 0; k < p.samples.size(); ++k) {
      const std::size_t i = p.samples[k];
      CHECK(p.modelled_nT[k] == 0.5 * static_cast<double>(i) - 7);
      CHECK(p.observed_nT[k] == survey.fields[0][i]);
    }
  }

  t.status = TargetStatus::Unresolved;
  const auto unfitted = auvmag::widgets::targetProfiles(survey, "anomaly", samples, {}, t, zone, 1);
  REQUIRE(unfitted.size() == 1);
  CHECK(unfitted[0].modelled_nT.empty());
}

TEST_CASE("target review widget: selection follows ids, verdicts are asked for") {
  TargetReviewWidget w;
  w.resize(1000, 260);
  w.show();
  w.activateWindow();
  REQUIRE(QTest::qWaitForWindowActive(&w));
  w.setTargets(threeTargets(), QStringLiteral("3 targets"));
  CHECK(w.summaryText() == "3 targets");
  CHECK(w.currentTarget() == 0);
  CHECK_FALSE(w.acceptAction()->isEnabled());

  QSignalSpy current(&w, &TargetReviewWidget::currentTargetChanged);
  QSignalSpy review(&w, &TargetReviewWidget::reviewRequested);
  w.selectTarget(2);
  CHECK(w.currentTarget() == 2);
  REQUIRE(current.count() == 1);
  CHECK(current.front().front().toInt() == 2);
  CHECK(w.acceptAction()->isEnabled());

  // Sorting does not change which target is selected; a new list keeps it by id.
  w.table()->sortByColumn(TargetTableModel::Depth, Qt::DescendingOrder);
  CHECK(w.currentTarget() == 2);
  w.setTargets(threeTargets(), QStringLiteral("again"));
  CHECK(w.currentTarget() == 2);

  w.rejectAction()->trigger();
  REQUIRE(review.count() == 1);
  CHECK(review.front()[0].toInt() == 2);
  CHECK(review.front()[1].value<Review>() == Review::Rejected);
  // The keyboard: A accepts while the table has the focus.
  w.table()->setFocus();
  QTest::keyClick(w.table(), Qt::Key_A);
  REQUIRE(review.count() == 2);
  CHECK(review.back()[1].value<Review>() == Review::Accepted);

  // A list without the selected target clears the selection.
  w.setTargets({target(5, 1)}, {});
  CHECK(w.currentTarget() == 0);
  CHECK(current.back().front().toInt() == 0);
}
