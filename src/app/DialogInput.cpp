#include "DialogInput.h"

#include <QFileInfo>
#include <QStringList>
#include <string_view>

#include "core/util/PixelSize.h"

namespace sharksim::app {

QSize parseSize(const QString& text) {
  const QByteArray utf8 = text.toUtf8();
  const auto size = parsePixelSize(std::string_view(utf8.constData(), utf8.size()));
  return size ? QSize(size->width, size->height) : QSize();
}

QString baseName(const std::string& path) {
  return QFileInfo(QString::fromStdString(path)).completeBaseName();
}

}  // namespace sharksim::app
