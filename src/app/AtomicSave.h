// What Qt encodes (a PNG, an SVG) written through core's AtomicFile, as every other output is:
// whole or not at all, never over an opened track, a device or a FIFO (QSaveFile and a
// hand-made temporary-and-rename did neither).
#pragma once

#include <QByteArray>
#include <QString>

namespace sharksim::app {

// False with *error set (naming the path) when the file cannot be written.
bool saveBytesAtomically(const QString& path, const QByteArray& bytes, QString* error);

}  // namespace sharksim::app
