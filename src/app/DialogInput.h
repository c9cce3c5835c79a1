// Small conversions of what the user types or picks in the window's dialogs.
#pragma once

#include <QSize>
#include <QString>
#include <string>

namespace sharksim::app {

// "1920x1080" -> size (1 to 16384 px a side); an empty size when it is not one.
QSize parseSize(const QString& text);
// The file name without folder and last extension, for suggested output names.
QString baseName(const std::string& path);

}  // namespace sharksim::app
