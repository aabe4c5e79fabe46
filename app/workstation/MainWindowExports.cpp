#include <QFileInfo>
#include <QImage>
#include <QOpenGLWidget>
#include <QSaveFile>
#include <QStatusBar>
#include <exception>

#include "MainWindow.hpp"
#include "SurveyProducts.hpp"
#include "map/TrackMapView.hpp"
#include "map/TrackView3D.hpp"
#include "project/manifest.hpp"
#include "project/project.hpp"
#include "render/ReportPdf.hpp"
#include "report/report.hpp"

namespace auvmag::workstation {

bool MainWindow::writeProduct(const QString& title, const QString& failure, const QString& path,
                              const std::function<void()>& write) {
  try {
    write();
  } catch (const std::exception& e) {
    showError(title, failure, QString::fromUtf8(e.what()));
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
  return true;
}

bool MainWindow::exportGeoTiff(const QString& path) {
  if (!document_->grid()) return false;
  return writeProduct(tr("Export GeoTIFF"), tr("The GeoTIFF could not be written."), path,
                      [&] { products::writeGeoTiff(*document_, path.toStdString()); });
}

bool MainWindow::exportGeoPackage(const QString& path) {
  if (!document_->processed()) return false;
  return writeProduct(tr("Export GeoPackage"), tr("The GeoPackage could not be written."), path,
                      [&] { products::writeGeoPackage(*document_, path.toStdString()); });
}

bool MainWindow::exportProcessedCsv(const QString& path) {
  if (!document_->processed()) return false;
  return writeProduct(tr("Export Processed CSV"), tr("The CSV could not be written."), path,
                      [&] { products::writeProcessedCsv(*document_, path.toStdString()); });
}

bool MainWindow::exportParams(const QString& path) {
  if (!document_->calibration()) return false;
  return writeProduct(tr("Export params.json"), tr("The calibration could not be written."), path,
                      [&] { products::writeParams(*document_, path.toStdString()); });
}

bool MainWindow::writeReport(const QString& pdf_path) {
  // The report is of the project as saved (what `auvmag report` would read), so that the PDF
  // from the workstation and from the command line are the same document.
  if (document_->projectPath().isEmpty() || document_->isModified()) {
    statusBar()->showMessage(tr("Save the project first: the report is of the saved project"),
                             8000);
    return false;
  }
  std::shared_ptr<const project::Project> project;
  try {
    project = std::make_shared<const project::Project>(
        project::readProject(document_->projectPath().toStdString()));
  } catch (const std::exception& e) {
    showError(tr("Client QA Report"), tr("The project could not be read."),
              QString::fromUtf8(e.what()));
    return false;
  }
  auto report_data = std::make_shared<report::ReportData>();
  startJob(
      tr("Writing the QA report"),
      [project, report_data](const Progress& progress) {
        *report_data = report::buildReport(*project, &progress);
      },
      [this, report_data, pdf_path, manifest = project::manifestPath(*project)] {
        if (!writeProduct(tr("Client QA Report"), tr("The report could not be written."), pdf_path,
                          [&] { widgets::renderReportPdf(*report_data, pdf_path); }))
          return;
        // The chain rewrote the project's products: say which, as `auvmag report` prints them.
        report_files_.clear();
        QStringList names;
        for (const auto& f : report_data->written) {
          report_files_ << QString::fromStdString(f);
          names << QFileInfo(report_files_.back()).fileName();
        }
        report_files_ << QString::fromStdString(manifest) << pdf_path;
        names << QFileInfo(report_files_[report_files_.size() - 2]).fileName();
        statusBar()->showMessage(
            tr("Wrote %1 and, running the chain, %2 in %3")
                .arg(QFileInfo(pdf_path).fileName(), names.join(QStringLiteral(", ")),
                     QFileInfo(QString::fromStdString(manifest)).path()),
            20000);
        emit reportFinished(pdf_path);
      });
  return true;
}

bool MainWindow::exportViewImage(QWidget* view, const QString& path) {
  QImage image;
  if (auto* map = qobject_cast<widgets::TrackMapView*>(view))
    image = map->renderImage();
  else if (auto* view_3d = qobject_cast<widgets::TrackView3D*>(view))
    image = view_3d->renderImage();
  else if (auto* gl = qobject_cast<QOpenGLWidget*>(view))
    image = gl->grabFramebuffer();
  else if (view)
    image = view->grab().toImage();
  QSaveFile file(path);
  if (image.isNull() || !file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") ||
      !file.commit()) {
    showError(tr("Export Image"), tr("The image could not be written."), path);
    return false;
  }
  statusBar()->showMessage(tr("Wrote %1").arg(path), 5000);
  return true;
}

}  // namespace auvmag::workstation
