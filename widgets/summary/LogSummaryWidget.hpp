#pragma once
// The facts `auvmag info` prints (summarize()) plus the loader's warnings, as a side panel.

#include <QWidget>
#include <memory>

#include "io/dive_log.hpp"

class QLabel;
class QListWidget;
class QFormLayout;

namespace auvmag::widgets {

class LogSummaryWidget : public QWidget {
  Q_OBJECT

 public:
  explicit LogSummaryWidget(QWidget* parent = nullptr);

  /// Shows summarize(*log) and log->report; nullptr clears the panel.
  void setLog(std::shared_ptr<const io::DiveLog> log);

  /// The text shown for a field ("samples", "rate", "start", "end", "duration", "columns",
  /// "gaps", "latitude", "longitude", "depth", "files", "skipped"); empty if unknown.
  QString fieldText(const QString& key) const;
  /// The warnings list as shown.
  QStringList warnings() const;

 private:
  QLabel* addField(QFormLayout* form, const QString& key, const QString& label);

  QList<QPair<QString, QLabel*>> fields_;
  QListWidget* warnings_ = nullptr;
  QLabel* warnings_title_ = nullptr;
};

}  // namespace auvmag::widgets
