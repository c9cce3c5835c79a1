#include "RecentFiles.h"

#include <QFileInfo>
#include <QSettings>

namespace sharksim::app {
namespace {
constexpr const char* kKey = "recentFiles";
}

QStringList RecentFiles::list() const {
  QStringList files = QSettings().value(kKey).toStringList();
  while (files.size() > kMaxEntries) files.removeLast();
  return files;
}

void RecentFiles::add(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QStringList files = list();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxEntries) files.removeLast();
  QSettings().setValue(kKey, files);
}

void RecentFiles::remove(const QString& path) {
  QStringList files = list();
  files.removeAll(QFileInfo(path).absoluteFilePath());
  QSettings().setValue(kKey, files);
}

void RecentFiles::clear() {
  QSettings().remove(kKey);
}

}  // namespace sharksim::app
