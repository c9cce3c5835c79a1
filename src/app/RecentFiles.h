// The last files opened, most recent first, kept in QSettings between sessions.
#pragma once

#include <QString>
#include <QStringList>

namespace sharksim::app {

class RecentFiles {
 public:
  static constexpr int kMaxEntries = 8;

  QStringList list() const;
  // Moves `path` (made absolute) to the front; drops the oldest beyond kMaxEntries.
  void add(const QString& path);
  void remove(const QString& path);
  void clear();
};

}  // namespace sharksim::app
