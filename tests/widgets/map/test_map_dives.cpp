// A campaign's dives on the map (issue 16): each dive's track thinned to a few points per
// metre of extent with its turns and gaps kept, drawn in its colour with a legend of the
// names, the selected dive drawn over the others as they fade, and the camera framing one.

#include <QApplication>
#include <QTest>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>

#include "geodesy/local_projection.hpp"
#include "map/MapLegend.hpp"
#include "map/TrackMapView.hpp"
#include "map_testing.hpp"

using namespace auvmag::testing::map;
using auvmag::widgets::DiveTrack;
using auvmag::widgets::TrackMapView;

namespace {

// An L: `leg_m` m east then `leg_m` m north of (east0, north0), a sample every metre, the
// positions of samples [gap_from, gap_from + gap) missing.
auvmag::io::DiveLog lLog(double east0_m, double north0_m, int leg_m, int gap_from = -1,
                         int gap = 0) {
  auvmag::io::DiveLog log;
  for (int i = 0; i <= 2 * leg_m; ++i) {
    const double e = east0_m + std::min(i, leg_m), n = north0_m + std::max(0, i - leg_m);
    const auto ll = surveyFrame().toGeographic(e, n);
    const bool missing = i >= gap_from && i < gap_from + gap;
    log.time_s.push_back(1714554000.0 + i);
    log.lat_deg.push_back(missing ? std::numeric_limits<double>::quiet_NaN() : ll.lat_deg);
    log.lon_deg.push_back(missing ? std::numeric_limits<double>::quiet_NaN() : ll.lon_deg);
  }
  return log;
}

// Pixels of the map's image left of its legend (whose swatches have the dives' colours) within
// 40 of `rgb` in each channel.
int pixelsOf(TrackMapView& view, QColor rgb) {
  const QImage image = frame(view);
  const int right = static_cast<int>(view.legend().x() * image.devicePixelRatio());
  int n = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < right; ++x) {
      const QColor c = image.pixelColor(x, y);
      n += std::abs(c.red() - rgb.red()) < 40 && std::abs(c.green() - rgb.green()) < 40 &&
           std::abs(c.blue() - rgb.blue()) < 40;
    }
  return n;
}

}  // namespace

TEST_CASE("A dive's track keeps its corner and its gap at a thousandth of its extent") {
  const auvmag::io::DiveLog log = lLog(0, 0, 1000, 300, 10);
  const DiveTrack track = auvmag::widgets::diveTrackOf(log, QStringLiteral("D01"), {1, 0, 0});
  CHECK(track.samples == 2001);
  CHECK(track.positioned == 1991);
  REQUIRE(track.runs_deg.size() == 2);  // broken at the missing positions, not joined across
  // Extent √2 km: a point every 1.41 m of the 1 m samples, each run's ends and the corner.
  std::size_t points = 0;
  for (const auto& run : track.runs_deg) points += run.size();
  CHECK(points < 1000);
  CHECK(points > 650);
  const auto corner = surveyFrame().toGeographic(1000, 0);
  bool corner_kept = false;
  for (const auto& [lat, lon] : track.runs_deg[1])
    corner_kept |= lat == corner.lat_deg && lon == corner.lon_deg;
  CHECK(corner_kept);
  CHECK(track.runs_deg[0].front().first == log.lat_deg.front());
  CHECK(track.runs_deg[1].back().second == log.lon_deg.back());
}

TEST_CASE("The dives in their colours with a legend; the selected one over the faded others") {
  TrackMapView view;
  view.resize(900, 600);
  view.show();
  REQUIRE(QTest::qWaitForWindowExposed(&view));
  const QColor red(230, 40, 40), blue(40, 90, 230);
  const auto rgb = [](const QColor& c) {
    return std::array<double, 3>{c.redF(), c.greenF(), c.blueF()};
  };
  view.setDiveTracks(
      {auvmag::widgets::diveTrackOf(lLog(0, 0, 300), QStringLiteral("D01"), rgb(red)),
       auvmag::widgets::diveTrackOf(lLog(1500, 800, 300), QStringLiteral("D02"), rgb(blue))});
  REQUIRE(view.diveTracks().size() == 2);
  const auto& entries = view.legend().entries();
  REQUIRE(entries.size() == 1);
  REQUIRE(entries.front().swatches.size() == 2);
  CHECK(entries.front().swatches[0].first == QStringLiteral("D01"));
  CHECK(entries.front().swatches[1].second == blue);
  bool named = false;
  for (const auto& t : view.legend().texts()) named |= t.text == QStringLiteral("D02");
  CHECK(named);

  REQUIRE(view.legend().isVisible());
  CHECK(pixelsOf(view, red) > 200);
  CHECK(pixelsOf(view, blue) > 200);

  // Dive 1 selected: drawn in full, dive 2 faded into the background (no pixel of its colour).
  view.setSelectedDive(0);
  CHECK(view.selectedDive() == 0);
  CHECK(pixelsOf(view, red) > 200);
  CHECK(pixelsOf(view, blue) == 0);
  view.setSelectedDive(7);
  CHECK(view.selectedDive() == -1);

  // Framing dive 2: the data's centre is its L's centre, (1650, 950) from the first's start.
  view.fitDive(1);
  const auto centre = view.mapPointAt(QPointF(view.legend().x() / 2.0, view.height() / 2.0));
  const auto start = view.projection().toLocal(view.diveTracks()[0].runs_deg[0][0].first,
                                               view.diveTracks()[0].runs_deg[0][0].second);
  CHECK(centre.east_m - start.east_m == Approx(1650).margin(5));
  CHECK(centre.north_m - start.north_m == Approx(950).margin(40));

  // A log shown over them keeps them, placed again in its projection.
  auto log = std::make_shared<auvmag::io::DiveLog>(lLog(0, 0, 300));
  log->depth_m.assign(log->size(), 10.0);
  view.setLog(log);
  CHECK(view.diveTracks().size() == 2);
  CHECK(view.legend().entries().size() == 2);  // the track's scale and the dives
}
