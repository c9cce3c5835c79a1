#include "AtomicSave.h"

#include <QFile>
#include <exception>

#include "core/util/AtomicFile.h"

namespace sharksim::app {

bool saveBytesAtomically(const QString& path, const QByteArray& bytes, QString* error) {
  try {
    AtomicFile output(QFile::encodeName(path).toStdString());
    output.stream().write(bytes.constData(), bytes.size());
    output.commit();
    return true;
  } catch (const std::exception& e) {
    if (error != nullptr) *error = QString::fromStdString(e.what());
    return false;
  }
}

}  // namespace sharksim::app
