// The levelling settings in the real workstation (issue 14), driven as the analyst drives
// them: "constant" in the Processing dock's Levelling group turns the project's levelling on,
// processing then gives the anomaly_lev crossover table (tighter than tmi_filt's) and the
// anomaly_lev column, which the grid may then use; switching levelling off falls the grid back
// to anomaly; "drift" and a held profile reach the project and survive save and reopen. The
// texts' layout in English and French is test_cleaning_ui_layout.cpp.

#define CATCH_CONFIG_RUNNER
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QSignalSpy>
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "MainWindow.hpp"
#include "processing/LevellingSettingsBox.hpp"
#include "processing/ProcessOptionsWidget.hpp"

#define CLEANING_UI_NAME "levelling_ui"
#include "cleaning_ui_testing.hpp"

using auvmag::levelling::LevelModel;
using auvmag::workstation::MainWindow;
using namespace auvmag::testing::cleaning_ui;

int main(int argc, char** argv) {
  auvmag::testing::prepareVtkApplication();
  QApplication app(argc, argv);
  auvmag::testing::useTestSettings("auvmag-levelling-ui-test");
  return Catch::Session().run(argc, argv);
}

namespace {

bool processingCurrent(const MainWindow& window) {
  const auto steps = window.document()->currentSteps();
  return std::find(steps.begin(), steps.end(), auvmag::project::Step::Processing) != steps.end();
}

void choose(QComboBox* combo, const QString& text) {
  const int index = combo->findText(text);
  INFO("\"" << text.toStdString() << "\" among " << combo->count() << " items");
  REQUIRE(index >= 0);
  combo->setCurrentIndex(index);
  QApplication::processEvents();
}

}  // namespace

TEST_CASE("Levelling chosen in the Processing dock levels the survey and offers anomaly_lev") {
  const fs::path project =
      auvmag::testing::freshOutputDir("levelling_ui/project") / "levelled.json";
  auvmag::pipeline::LevellingSettings saved;
  {
    MainWindow window;
    openDive(window);
    auto* box = window.processOptions()->levellingBox();
    QComboBox* fields = window.processOptions()->gridFieldBox();
    CHECK_FALSE(window.document()->settings().levelling.enabled);
    CHECK(fields->findText(QStringLiteral("anomaly_lev")) < 0);
    CHECK_FALSE(box->holdBox()->isEnabled());

    choose(box->modelBox(), QStringLiteral("Constant per profile"));
    const auto& chosen = window.document()->settings().levelling;
    CHECK(chosen.enabled);
    CHECK(chosen.options.model == LevelModel::Constant);
    CHECK(chosen.options.hold_profile.empty());
    CHECK(box->holdBox()->isEnabled());
    CHECK(window.document()->isModified());

    calibrateAndProcess(window);
    const auto processed = window.document()->processed();
    REQUIRE(processed);
    CHECK(processingCurrent(window));
    const auto* filtered = processed->crossovers.find("tmi_filt");
    const auto* levelled = processed->crossovers.find("anomaly_lev");
    REQUIRE(filtered);
    REQUIRE(levelled);
    REQUIRE(levelled->summary.count > 0);
    WARN("crossover STD: tmi_filt " << filtered->summary.std_nT << " nT, anomaly_lev "
                                    << levelled->summary.std_nT << " nT over "
                                    << levelled->summary.count << " crossings");
    CHECK(levelled->summary.std_nT < filtered->summary.std_nT);
    const auto& survey = processed->processed.survey;
    const auto& lev = survey.field("anomaly_lev");
    CHECK(std::count_if(lev.begin(), lev.end(), [](double v) { return std::isfinite(v); }) >
          static_cast<long>(survey.size() / 2));

    choose(fields, QStringLiteral("anomaly_lev"));
    CHECK(window.document()->settings().grid.field == "anomaly_lev");
    choose(box->modelBox(), QStringLiteral("Off"));
    CHECK_FALSE(window.document()->settings().levelling.enabled);
    CHECK(window.document()->settings().grid.field == "anomaly");
    CHECK(fields->currentText() == QStringLiteral("anomaly"));
    CHECK(fields->findText(QStringLiteral("anomaly_lev")) < 0);

    choose(box->modelBox(), QStringLiteral("Drift per profile"));
    // The profiles of the last processing are offered to be held fixed, after the mean.
    REQUIRE(box->holdBox()->count() == static_cast<int>(survey.line_names.size()) + 1);
    const QString held = QString::fromStdString(survey.line_names.at(1));
    choose(box->holdBox(), held);
    box->microBox()->setChecked(true);
    box->acrossBox()->setValue(60);
    box->alongBox()->setValue(240);
    choose(fields, QStringLiteral("anomaly_lev"));
    saved = window.document()->settings().levelling;
    CHECK(saved.enabled);
    CHECK(saved.options.model == LevelModel::Drift);
    CHECK(saved.options.hold_profile == held.toStdString());
    CHECK(saved.micro.enabled);
    CHECK(saved.micro.cutoff_across_m == 60);
    CHECK(saved.micro.cutoff_along_m == 240);
    CHECK_FALSE(processingCurrent(window));
    REQUIRE(window.saveProject(QString::fromStdString(project.string())));
  }
  MainWindow window;
  reopenProject(window, project, &MainWindow::logLoaded, 60000);
  const auto& reopened = window.document()->settings().levelling;
  CHECK(reopened.enabled);
  CHECK(reopened.options.model == LevelModel::Drift);
  CHECK(reopened.options.hold_profile == saved.options.hold_profile);
  CHECK(reopened.micro.enabled);
  CHECK(reopened.micro.cutoff_across_m == 60);
  CHECK(reopened.micro.cutoff_along_m == 240);
  CHECK(window.document()->settings().grid.field == "anomaly_lev");
  auto* box = window.processOptions()->levellingBox();
  CHECK(box->modelBox()->currentText() == QStringLiteral("Drift per profile"));
  CHECK(box->holdBox()->currentText().toStdString() == saved.options.hold_profile);
  CHECK(window.processOptions()->gridFieldBox()->currentText() == QStringLiteral("anomaly_lev"));
  raiseDock(window, "processingDock");
  saveScreenshot(&window, QStringLiteral("levelling_reopened.png"));
}
