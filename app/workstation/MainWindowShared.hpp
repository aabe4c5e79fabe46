#pragma once
// What the MainWindow*.cpp files share besides the class: the folder the file dialogs start
// in, and how titles, menus and messages name a dive's files.

#include <QFileInfo>
#include <QString>
#include <QStringList>
#include <string>
#include <vector>

namespace auvmag::workstation {

inline const QString kLastDirKey = QStringLiteral("lastDirectory");

inline QString displayNames(const QStringList& paths) {
  QStringList names;
  for (const QString& p : paths) names << QFileInfo(p).fileName();
  return names.join(QStringLiteral(", "));
}

inline QStringList toQStringList(const std::vector<std::string>& v) {
  QStringList out;
  for (const auto& s : v) out << QString::fromStdString(s);
  return out;
}

}  // namespace auvmag::workstation
