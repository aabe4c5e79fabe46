// Issue 16's campaign in the window: a simulated 3-dive campaign opens with its dives listed
// (samples, calibration sources), their three tracks on the map, a selection that highlights
// and frames its dive, Run Campaign's statuses read back from the products, and a dive opened
// as the current project.

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <QLocale>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableView>
#include <QTest>
#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>

#include "MainWindow.hpp"
#include "calibration/params_json.hpp"
#include "campaign/DiveListWidget.hpp"
#include "common/time.hpp"
#include "map/MapLegend.hpp"
#include "map/TrackMapView.hpp"
#include "project/campaign.hpp"
#include "project/campaign_status.hpp"
#include "render/FitWords.hpp"
#include "test_output.hpp"
#include "workstation_testing.hpp"

namespace fs = std::filesystem;
using auvmag::widgets::DiveTableModel;
using auvmag::workstation::MainWindow;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-campaign-ui-test");
  return Catch::Session().run(argc, argv);
}

namespace {

// Three short nemosens dives a day apart, each 100 m further along the lines (azimuth 30°), so
// that one's tie lines cross the next one's lines; each written as <dir>/Dk/log.csv.
std::vector<auvmag::simulation::SimulatedDive> writeDives(const fs::path& dir) {
  std::vector<auvmag::simulation::SimulatedDive> dives;
  for (int k = 0; k < 3; ++k) {
    auto config = auvmag::simulation::preset("nemosens");
    config.survey.lines = 4 + k;
    config.survey.line_length_m = 250;
    config.survey.tie_lines = 2;
    config.origin_lat_deg += k * 0.00078;
    config.origin_lon_deg += k * 0.000614;
    config.start_s += k * 86400.0;
    dives.push_back(auvmag::simulation::simulate(config, 20 + k));
    const fs::path log = dir / ("D0" + std::to_string(k + 1)) / "log.csv";
    fs::create_directories(log.parent_path());
    std::ofstream out(log);
    auvmag::simulation::writeLogCsv(dives.back(), out);
  }
  return dives;
}

std::string fomOf(const auvmag::simulation::SimulatedDive& dive) {
  const auto& fom = dive.truth.foms.front();
  return "\"" + auvmag::formatIsoTime(fom.start_s) + "/" + auvmag::formatIsoTime(fom.end_s) + "\"";
}

// D01 and D03 on their own FoMs, D02 on D01's.
fs::path writeCampaign(const fs::path& dir,
                       const std::vector<auvmag::simulation::SimulatedDive>& dives) {
  const fs::path path = dir / "campaign.json";
  std::ofstream(path) << R"({"survey": {"name": "Toulon 2024"},
    "dives": [
      {"name": "D01", "logs": ["D01/log.csv"], "calibration": {"foms": [)"
                      << fomOf(dives[0]) << R"(]}},
      {"name": "D02", "logs": ["D02/log.csv"], "calibration": {"from_dive": "D01"}},
      {"name": "D03", "logs": ["D03/log.csv"], "calibration": {"foms": [)"
                      << fomOf(dives[2]) << R"(]}}
    ],
    "outputs": {"dir": "products"}})";
  return path;
}

QString cell(const DiveTableModel& model, int row, int column) {
  return model.data(model.index(row, column)).toString();
}

// The map point at the centre of the data's viewport (left of the legend column).
auvmag::geodesy::LocalProjection::EastNorth dataCentre(auvmag::widgets::TrackMapView& map) {
  const auto& legend = map.legend();
  const double right = legend.isVisible() ? legend.x() : map.width();
  return map.mapPointAt(QPointF(right / 2, map.height() / 2.0));
}

}  // namespace

TEST_CASE("A campaign opens with its dives listed, their tracks on the map, and runs") {
  const fs::path dir = auvmag::testing::freshOutputDir("campaign_ui");
  const auto dives = writeDives(dir);
  const fs::path campaign = writeCampaign(dir, dives);

  MainWindow window;
  window.setInteractive(false);
  window.resize(1280, 800);
  window.show();
  REQUIRE(QTest::qWaitForWindowExposed(&window));
  {
    QSignalSpy read(&window, &MainWindow::campaignTracksRead);
    // Through File ▸ Open Project's path: a campaign.json is told apart from a project.json.
    REQUIRE(window.openProject(QString::fromStdString(campaign.string())));
    REQUIRE(read.wait(120000));
  }
  REQUIRE(window.campaign());
  auto* list = window.diveList();
  REQUIRE(list);
  REQUIRE(list->isVisible());
  DiveTableModel& model = *list->model();
  REQUIRE(model.rowCount() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(cell(model, k, DiveTableModel::Name) == QStringLiteral("D0%1").arg(k + 1));
    CHECK(cell(model, k, DiveTableModel::Samples) ==
          QLocale().toString(static_cast<qulonglong>(dives[k].log.size())));
    CHECK(cell(model, k, DiveTableModel::Status) == QStringLiteral("not run"));
    CHECK(cell(model, k, DiveTableModel::FomStd).isEmpty());
  }
  // D02 flew on 2024-05-02 from 09:00 for 32 minutes.
  CHECK(cell(model, 1, DiveTableModel::TimeSpan) ==
        QStringLiteral("2024-05-02 09:00 – 09:32 (0.5 h)"));
  model.setLogInfo(1, dives[1].log.size(), dives[1].log.time_s.front(),
                   dives[1].log.time_s.front() + 16 * 3600.0);
  CHECK(cell(model, 1, DiveTableModel::TimeSpan) ==
        QStringLiteral("2024-05-02 09:00 – 05-03 01:00 (16.0 h)"));
  model.setLogInfo(1, dives[1].log.size(), dives[1].log.time_s.front(), dives[1].log.time_s.back());
  CHECK(cell(model, 0, DiveTableModel::Calibration) == QStringLiteral("own FoMs (1)"));
  CHECK(cell(model, 1, DiveTableModel::Calibration) == QStringLiteral("from dive D01"));
  CHECK(cell(model, 2, DiveTableModel::Calibration) == QStringLiteral("own FoMs (1)"));
  CHECK(list->mergeText().contains(QStringLiteral("not merged yet")));

  auto* map = window.trackView();
  const auto& tracks = map->diveTracks();
  REQUIRE(tracks.size() == 3);
  for (int k = 0; k < 3; ++k) {
    CHECK(tracks[k].name == QStringLiteral("D0%1").arg(k + 1));
    CHECK(tracks[k].samples == dives[k].log.size());
    CHECK(tracks[k].positioned == dives[k].log.size());
  }
  // A legend of the dives, one swatch each, in the dives' colours.
  const auto& entries = map->legend().entries();
  REQUIRE(entries.size() == 1);
  REQUIRE(entries.front().swatches.size() == 3);
  CHECK(entries.front().swatches[1].first == QStringLiteral("D02"));

  // Selecting row 2 selects dive 2's track and frames it.
  list->selectDive(1);
  QApplication::processEvents();
  CHECK(map->selectedDive() == 1);
  const auto centre = dataCentre(*map);
  const auto& projection = map->projection();
  double east_min = 1e18, east_max = -1e18, north_min = 1e18, north_max = -1e18;
  for (std::size_t i = 0; i < dives[1].log.size(); ++i) {
    const auto en = projection.toLocal(dives[1].log.lat_deg[i], dives[1].log.lon_deg[i]);
    east_min = std::min(east_min, en.east_m);
    east_max = std::max(east_max, en.east_m);
    north_min = std::min(north_min, en.north_m);
    north_max = std::max(north_max, en.north_m);
  }
  CHECK(centre.east_m == Approx(0.5 * (east_min + east_max)).margin(5));
  CHECK(centre.north_m > north_min);
  CHECK(centre.north_m < north_max);
  list->selectDive(-1);
  QApplication::processEvents();
  CHECK(map->selectedDive() == -1);
  window.grab().save(QString::fromStdString((dir / "campaign_open_1280x800.png").string()));

  {
    QSignalSpy ran(&window, &MainWindow::campaignRunFinished);
    REQUIRE(list->runButton()->isEnabled());
    list->runButton()->click();
    CHECK(!list->runButton()->isEnabled());  // while it runs
    REQUIRE(ran.wait(600000));
  }
  std::size_t intra_count = 0;
  for (int k = 0; k < 3; ++k) {
    INFO("dive " << k + 1);
    CHECK(cell(model, k, DiveTableModel::Status) == QStringLiteral("complete"));
    const auto params =
        auvmag::calibration::readParamsJson(window.campaign()->dives[k].project.outputs.params);
    REQUIRE(!params.foms.empty());
    REQUIRE(model.status(k).foms.size() == params.foms.size());
    double raw_nT = 0, cal_nT = 0;
    for (const auto& f : params.foms) {
      raw_nT += f.std_raw_nT / static_cast<double>(params.foms.size());
      cal_nT += f.std_cal_nT / static_cast<double>(params.foms.size());
    }
    CHECK(model.status(k).mean_fom_std_raw_nT == Approx(raw_nT).epsilon(1e-12));
    CHECK(model.status(k).mean_fom_std_cal_nT == Approx(cal_nT).epsilon(1e-12));
    CHECK(cell(model, k, DiveTableModel::FomStd) ==
          QStringLiteral("%1 → %2").arg(QLocale().toString(raw_nT, 'f', 2),
                                        QLocale().toString(cal_nT, 'f', 2)));
    REQUIRE(params.has_quality);
    CHECK(cell(model, k, DiveTableModel::Verdict) ==
          auvmag::widgets::verdictWord(params.quality.verdict));
    // The dive's own crossovers: its share of the merge's within-dive crossings.
    REQUIRE(model.status(k).crossovers);
    intra_count += model.status(k).crossovers->count;
  }
  // The merge's crossovers as crossovers_summary.json has them: the mosaic's field, apart
  // within and between dives.
  const auto tables = auvmag::project::readMergeCrossoverTables(*window.campaign());
  REQUIRE(!tables.empty());
  const auto& anomaly = tables.back();
  CHECK(anomaly.field == window.campaign()->grid.field);
  CHECK(anomaly.inter_dive.count > 0);
  CHECK(anomaly.intra_dive.count + anomaly.inter_dive.count == anomaly.all.count);
  CHECK(anomaly.intra_dive.count == intra_count);
  CHECK(list->mergeText().contains(
      QStringLiteral("between dives %n crossing(s)")
          .replace(QStringLiteral("%n"), QString::number(anomaly.inter_dive.count))));
  list->selectDive(1);
  QApplication::processEvents();
  window.grab().save(QString::fromStdString((dir / "campaign_run_1280x800.png").string()));

  // Open Dive on D02: it opens as the current project, with the campaign still listed.
  {
    QSignalSpy loaded(&window, &MainWindow::logLoaded);
    REQUIRE(list->openButton()->isEnabled());
    list->openButton()->click();
    REQUIRE(loaded.wait(120000));
  }
  REQUIRE(window.document()->dive());
  CHECK(window.log()->size() == dives[1].log.size());
  CHECK(window.document()->projectPath().isEmpty());
  CHECK(map->diveTracks().size() == 3);
  CHECK(model.rowCount() == 3);
}
