// A campaign in the window (File ▸ Open Campaign…, or campaign.json wherever a project opens):
// the Dives dock lists its dives with their calibration and products, the map shows every
// dive's track in its colour, a dive opens as the current project, and Run Campaign runs
// project::runCampaign on a worker.

#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <algorithm>
#include <atomic>
#include <exception>
#include <future>
#include <memory>
#include <thread>

#include "MainWindow.hpp"
#include "MainWindowShared.hpp"
#include "campaign/DiveListWidget.hpp"
#include "common/progress.hpp"
#include "map/TrackMapView.hpp"
#include "project/campaign.hpp"
#include "project/campaign_status.hpp"
#include "render/SeriesPalette.hpp"

namespace auvmag::workstation {
namespace {

// What the tracks job reads of one dive's logs.
struct DiveLogInfo {
  widgets::DiveTrack track;
  double start_s = 0, end_s = 0;
};

std::array<double, 3> rgbOf(const QColor& c) { return {c.redF(), c.greenF(), c.blueF()}; }

DiveLogInfo readDiveLogInfo(const project::Dive& dive, const std::array<double, 3>& colour,
                            const Progress* progress) {
  const io::DiveLog log = io::readDiveLog(dive.project.logs, dive.project.read, progress);
  DiveLogInfo info;
  info.track = widgets::diveTrackOf(log, QString::fromStdString(dive.name), colour);
  if (log.size() > 0) {
    info.start_s = log.time_s.front();
    info.end_s = log.time_s.back();
  }
  return info;
}

// The dives read on as many threads as cores (one log in memory per core); the progress,
// counted in dives, is reported by this thread alone, which reads too.
void readDives(const project::Campaign& campaign, const std::vector<std::array<double, 3>>& colours,
               std::vector<DiveLogInfo>& out, const Progress& progress) {
  const std::size_t n = campaign.dives.size();
  out.assign(n, {});
  std::atomic<std::size_t> next{0}, done{0};
  // The readers only look at the job's cancel flag.
  const Progress cancel_only(
      [&progress](double, const std::string&) { progress.checkCancelled(); });
  const auto work = [&](bool reporting) {
    for (std::size_t k; (k = next++) < n;) {
      out[k] = readDiveLogInfo(campaign.dives[k], colours[k], &cancel_only);
      ++done;
      if (reporting) progress.update(static_cast<double>(done) / n, "reading the dives' logs");
    }
  };
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::future<void>> helpers;
  for (std::size_t i = 1; i < std::min(cores, n); ++i)
    helpers.push_back(std::async(std::launch::async, work, false));
  std::exception_ptr failure;
  try {
    work(true);
  } catch (...) {
    failure = std::current_exception();
    next = n;  // the helpers take no further dive
  }
  for (auto& helper : helpers) {
    try {
      helper.get();
    } catch (...) {
      if (!failure) failure = std::current_exception();
    }
  }
  if (failure) std::rethrow_exception(failure);
}

}  // namespace

QDockWidget* MainWindow::createCampaignDock() {
  dive_list_ = new widgets::DiveListWidget(this);
  dive_list_->setObjectName(QStringLiteral("diveList"));
  dive_dock_ = new QDockWidget(tr("Dives"), this);
  dive_dock_->setObjectName(QStringLiteral("diveDock"));
  dive_dock_->setWidget(dive_list_);
  connect(dive_list_, &widgets::DiveListWidget::diveSelected, this, [this](int row) {
    map_->setSelectedDive(row);
    map_->fitDive(row);
    map_tabs_->setCurrentWidget(map_);
  });
  connect(dive_list_, &widgets::DiveListWidget::diveOpened, this, &MainWindow::openCampaignDive);
  connect(dive_list_, &widgets::DiveListWidget::runRequested, this, &MainWindow::runCampaign);
  dive_dock_->hide();  // until a campaign opens
  return dive_dock_;
}

void MainWindow::openCampaignDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open Campaign"),
                                                    QSettings().value(kLastDirKey).toString(),
                                                    tr("Campaigns (*.json);;All files (*)"));
  if (!path.isEmpty()) openCampaign(path);
}

bool MainWindow::openCampaign(const QString& path) {
  std::shared_ptr<const project::Campaign> campaign;
  try {
    campaign = std::make_shared<const project::Campaign>(
        project::readCampaign(QFileInfo(path).absoluteFilePath().toStdString()));
  } catch (const std::exception& e) {
    showError(tr("Open Campaign"), tr("The campaign could not be read."),
              QString::fromUtf8(e.what()));
    return false;
  }
  QSettings().setValue(kLastDirKey, QFileInfo(path).absolutePath());
  campaign_ = campaign;
  dive_list_->model()->setCampaign(*campaign);
  for (int k = 0; k < static_cast<int>(campaign->dives.size()); ++k)
    dive_list_->model()->setColour(k, widgets::diveColour(k));
  refreshCampaignStatus();
  dive_dock_->show();
  dive_dock_->raise();
  map_->setDiveTracks({});
  readCampaignTracks();
  return true;
}

void MainWindow::refreshCampaignStatus() {
  if (!campaign_) return;
  for (std::size_t k = 0; k < campaign_->dives.size(); ++k)
    dive_list_->model()->setStatus(static_cast<int>(k),
                                   project::readDiveProductStatus(campaign_->dives[k]));
  try {
    dive_list_->setMergeTables(project::readMergeCrossoverTables(*campaign_),
                               QString::fromStdString(campaign_->grid.field));
  } catch (const std::exception& e) {
    dive_list_->setMergeTables({}, QString());
    statusBar()->showMessage(
        tr("The campaign's crossovers could not be read: %1").arg(QString::fromUtf8(e.what())),
        8000);
  }
}

// Each dive's logs read on the worker, kept as a track thinned for the map, its sample count
// and its time span.
void MainWindow::readCampaignTracks() {
  const auto campaign = campaign_;
  std::vector<std::array<double, 3>> colours;
  for (int k = 0; k < static_cast<int>(campaign->dives.size()); ++k)
    colours.push_back(rgbOf(widgets::diveColour(k)));
  auto read = std::make_shared<std::vector<DiveLogInfo>>();
  startJob(
      tr("Reading the campaign's tracks"),
      [campaign, colours, read](const Progress& progress) {
        readDives(*campaign, colours, *read, progress);
      },
      [this, campaign, read] {
        if (campaign != campaign_) return;  // another campaign opened meanwhile
        std::vector<widgets::DiveTrack> tracks;
        for (std::size_t k = 0; k < read->size(); ++k) {
          const DiveLogInfo& info = (*read)[k];
          dive_list_->model()->setLogInfo(static_cast<int>(k), info.track.samples, info.start_s,
                                          info.end_s);
          tracks.push_back(info.track);
        }
        map_->setDiveTracks(std::move(tracks));
        map_->setSelectedDive(dive_list_->selectedDive());
        statusBar()->showMessage(
            tr("Campaign %1: %n dive(s)", nullptr, static_cast<int>(read->size()))
                .arg(QFileInfo(QString::fromStdString(campaign->path)).fileName()),
            8000);
        emit campaignTracksRead();
      });
}

bool MainWindow::openCampaignDive(int index) {
  if (!campaign_ || index < 0 || index >= static_cast<int>(campaign_->dives.size())) return false;
  if (!maybeSave()) return false;
  // Its settings are the campaign's, with no project file of its own: Save asks where to
  // write one, and its products are read from and written to its folder of the campaign.
  const project::Dive& dive = campaign_->dives[index];
  auto project = std::make_shared<project::Project>(dive.project);
  project->path.clear();
  // Another dive's FoMs lie outside this dive's logs: its calibration is that dive's.
  if (dive.calibration_source == project::CalibrationSource::FromDive) {
    project->calibration.foms.clear();
    project->fom_ids.clear();
    const QString message =
        tr("Dive %1 is calibrated on dive %2's FoMs: open %2 to review them")
            .arg(QString::fromStdString(dive.name), QString::fromStdString(dive.calibration_dive));
    connect(
        this, &MainWindow::logLoaded, this,
        [this, message] { statusBar()->showMessage(message, 10000); }, Qt::SingleShotConnection);
  }
  dive_list_->selectDive(index);
  loadDive(toQStringList(project->logs), QString::fromStdString(project->read.format), project);
  return true;
}

void MainWindow::runCampaign() {
  if (!campaign_) return;
  const auto campaign = campaign_;
  auto report = std::make_shared<project::CampaignReport>();
  startJob(
      tr("Running the campaign"),
      [campaign, report](const Progress& progress) {
        *report = project::runCampaign(*campaign, 0, &progress);
      },
      [this, campaign, report] {
        if (campaign != campaign_) return;
        statusBar()->showMessage(tr("Campaign run: %n dive(s) and the merge", nullptr,
                                    static_cast<int>(report->dives.size())),
                                 8000);
        emit campaignRunFinished();
      });
  // Failed or cancelled too: the dives that finished wrote their products.
  connect(job_.get(), &widgets::Job::finished, this, [this, campaign] {
    if (campaign == campaign_) refreshCampaignStatus();
  });
}

}  // namespace auvmag::workstation
