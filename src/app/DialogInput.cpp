#include "DialogInput.h"

#include <QFileInfo>
#include <QStringList>

namespace sharksim::app {

QSize parseSize(const QString& text) {
  const QStringList parts = text.toLower().split('x');
  const int w = parts.size() == 2 ? parts[0].trimmed().toInt() : 0;
  const int h = parts.size() == 2 ? parts[1].trimmed().toInt() : 0;
  return w > 0 && h > 0 && w <= 16384 && h <= 16384 ? QSize(w, h) : QSize();
}

QString baseName(const std::string& path) {
  return QFileInfo(QString::fromStdString(path)).completeBaseName();
}

}  // namespace sharksim::app
